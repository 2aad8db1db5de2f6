// find_sources: the files of a scene's frame read again with their places kept, and the places
// of one primitive and some vertices looked up in them (mmm/scene/sources.hpp).
#include "mmm/scene/sources.hpp"

#include <algorithm>
#include <string>

#include "mmm/loaders/assimp.hpp"
#include "mmm/loaders/gltf.hpp"
#include "mmm/loaders/md2.hpp"
#include "mmm/loaders/obj.hpp"
#include "scene_internal.hpp"

namespace mmm::scene {

namespace {

/// The place of an OBJ statement: index `index` (0-based) of the list `lines`, e.g. "v 12".
void add_statement(std::vector<SourcePlace>& out, const std::string& file, const std::vector<std::uint32_t>& lines,
                   std::int32_t index, const char* keyword) {
    if (index < 0 || static_cast<std::size_t>(index) >= lines.size()) return;
    out.push_back(SourcePlace{file, lines[static_cast<std::size_t>(index)],
                              std::string(keyword) + " " + std::to_string(index + 1)});
}

/// A key whose reader keeps no places in the file (assimp's, MD3's, MDL's): the primitive's and the
/// vertices' numbers in the mesh.
void add_numbered_places(const std::filesystem::path& path, const SourceQuery& query, Sources& out) {
    const std::string file = path.lexically_normal().generic_string();
    if (query.triangle) out.primitive.push_back(SourcePlace{file, 0, "triangle " + std::to_string(*query.triangle)});
    if (query.line) out.primitive.push_back(SourcePlace{file, 0, "segment " + std::to_string(*query.line)});
    if (query.point) out.primitive.push_back(SourcePlace{file, 0, "point " + std::to_string(*query.point)});
    for (std::size_t k = 0; k < query.vertices.size(); ++k)
        out.vertices[k].push_back(SourcePlace{file, 0, "vertex " + std::to_string(query.vertices[k])});
}

/// The `f`, `l` or `p` statement that made the queried primitive.
void add_primitive_statement(const loaders::ObjSources& s, const std::string& file, const SourceQuery& query,
                             Sources& out) {
    const auto add = [&](const std::optional<std::uint32_t>& index, const std::vector<std::uint32_t>& lines,
                         const char* keyword) {
        if (index && *index < lines.size()) out.primitive.push_back(SourcePlace{file, lines[*index], keyword});
    };
    add(query.triangle, s.face_lines, "f");
    add(query.line, s.segment_lines, "l");
    add(query.point, s.point_lines, "p");
}

/// One OBJ key: the primitive's `f`, `l` or `p` and each vertex's `v`, `vt`, `vn`.
void add_obj_places(const std::filesystem::path& path, const SceneSpec& spec, const SourceQuery& query, Sources& out) {
    if (loaders::is_assimp_extension(path)) return add_numbered_places(path, query, out);
    loaders::ObjOptions options;
    options.limits = spec.limits;
    options.asset_root = spec.asset_root;
    options.load_materials = false;  // the places of the mesh only
    options.record_sources = true;
    const loaders::ObjResult result = loaders::read_obj(path, options);
    const std::string file = path.lexically_normal().generic_string();
    if (!result.ok()) {
        for (const core::Diagnostic& d : result.diagnostics)
            if (d.severity == core::Severity::error) out.diagnostics.push_back(d);
        return;
    }
    const loaders::ObjSources& s = result.sources;
    add_primitive_statement(s, file, query, out);
    for (std::size_t k = 0; k < query.vertices.size(); ++k) {
        if (query.vertices[k] >= s.vertices.size()) continue;
        const loaders::ObjSources::Corner& c = s.vertices[query.vertices[k]];
        add_statement(out.vertices[k], file, s.position_lines, c.v, "v");
        add_statement(out.vertices[k], file, s.texcoord_lines, c.vt, "vt");
        add_statement(out.vertices[k], file, s.normal_lines, c.vn, "vn");
    }
}

void add_md2_places(const SceneSpec& spec, const Md2Keyframes& md2, const SourceQuery& query, Sources& out) {
    if (const std::string extension = detail::lower_extension(md2.path); extension == ".md3" || extension == ".mdl")
        return add_numbered_places(md2.path, query, out);
    loaders::Md2Options options;
    options.limits = spec.limits;
    options.asset_root = spec.asset_root;
    if (spec.texture0.path) options.skin = spec.texture0.path->string();  // no skin search: places only
    const loaders::Md2Result result = loaders::read_md2(md2.path, options);
    if (!result.ok()) {
        for (const core::Diagnostic& d : result.diagnostics)
            if (d.severity == core::Severity::error) out.diagnostics.push_back(d);
        return;
    }
    const loaders::Md2Model& model = result.model;
    const std::string file = md2.path.lexically_normal().generic_string();
    std::size_t first = 0, count = model.frames.size();
    if (const loaders::Md2Animation* a = md2.animation.empty() ? nullptr : model.find_animation(md2.animation)) {
        first = a->first_frame;
        count = a->frame_count;
    }
    const std::size_t triangles = model.frames.empty() ? 0 : model.frames.front().mesh.triangle_count();
    if (query.triangle && *query.triangle < triangles && count > 0) {
        out.primitive.push_back(SourcePlace{file, 0, "triangle " + std::to_string(*query.triangle)});
        const FrameChoice c = choose_md2_frame(spec, md2, count);
        for (const std::size_t key : {c.from, c.to}) {
            const std::size_t f = first + key;
            const std::string what = "frame " + std::to_string(f) + " (" + model.frames[f].name + ")";
            if (key == c.from || c.to != c.from) out.primitive.push_back(SourcePlace{file, 0, what});
        }
    }
    for (std::size_t k = 0; k < query.vertices.size(); ++k) {
        const std::uint32_t v = query.vertices[k];
        if (v >= model.vertex_xyz.size()) continue;
        out.vertices[k].push_back(SourcePlace{file, 0,
                                              "vertex " + std::to_string(model.vertex_xyz[v]) + ", texcoord " +
                                                  std::to_string(model.vertex_st[v])});
    }
}

/// "nodes[2] (Arm), meshes[0].primitives[1]": a primitive as the drawn mesh met it.
std::string primitive_path(const loaders::GltfModel& model, const loaders::GltfDrawItem& item,
                           const loaders::GltfPrimitive& p) {
    const loaders::GltfNode& node = model.nodes[static_cast<std::size_t>(item.node)];
    const loaders::GltfMesh& mesh = model.meshes[static_cast<std::size_t>(item.mesh)];
    std::string s = "nodes[" + std::to_string(item.node) + "]";
    if (!node.name.empty()) s += " (" + node.name + ")";
    s += ", meshes[" + std::to_string(item.mesh) + "]";
    if (!mesh.name.empty()) s += " (" + mesh.name + ")";
    return s + ".primitives[" + std::to_string(p.file_index) + "]";
}

/// Which elements of the vertex sequence (the indices accessor, or the vertices themselves)
/// made triangle `local`: three in a row for TRIANGLES and strips, 0 and two in a row for fans.
std::string triangle_place(const loaders::GltfPrimitive& p, std::uint32_t local) {
    const std::string sequence = p.indices_accessor < 0 ? "vertices"
                                                        : "indices accessor " + std::to_string(p.indices_accessor) + ", elements";
    const std::uint64_t first = p.mode == 4 ? 3 * std::uint64_t{local} : local;
    const std::string elements = p.mode == 6 ? "0, " + std::to_string(first + 1) + " and " + std::to_string(first + 2)
                                             : std::to_string(first) + " to " + std::to_string(first + 2);
    const char* mode = p.mode == 5 ? " of the strip" : p.mode == 6 ? " of the fan" : "";
    return "triangle " + std::to_string(local) + mode + ": " + sequence + " " + elements;
}

/// Which elements made segment `local` of a LINES (1), LINE_LOOP (2) or LINE_STRIP (3) primitive,
/// or point `local` of a POINTS (0) one.
std::string line_point_place(const loaders::GltfPrimitive& p, std::uint32_t local) {
    const std::string sequence = p.indices_accessor < 0 ? "vertices"
                                                        : "indices accessor " + std::to_string(p.indices_accessor) + ", elements";
    if (p.mode == 0) return "point " + std::to_string(local) + ": " + sequence + " " + std::to_string(local);
    const std::uint64_t first = p.mode == 1 ? 2 * std::uint64_t{local} : local;
    const bool closing = p.mode == 2 && local + 1 == p.mesh.line_count();  // the loop's last segment
    const std::string second = closing ? "0" : std::to_string(first + 1);
    const char* mode = p.mode == 2 ? " of the loop" : p.mode == 3 ? " of the strip" : "";
    return "segment " + std::to_string(local) + mode + ": " + sequence + " " + std::to_string(first) + " and " + second;
}

/// The glTF file: the drawn mesh is every drawn node's primitives one after the other
/// (depth-first, in file order), so a drawn index falls in exactly one primitive.
void add_gltf_places(const SceneSpec& spec, const GltfScene& gltf, const SourceQuery& query, Sources& out) {
    loaders::GltfOptions options;
    options.limits = spec.limits;
    options.asset_root = spec.asset_root;
    const loaders::GltfResult result = loaders::read_gltf(gltf.path, options);
    if (!result.ok()) {
        for (const core::Diagnostic& d : result.diagnostics)
            if (d.severity == core::Severity::error) out.diagnostics.push_back(d);
        return;
    }
    const loaders::GltfModel& model = result.model;
    const std::string file = gltf.path.lexically_normal().generic_string();
    const int scene = gltf.scene >= 0 ? gltf.scene : model.default_scene;
    const loaders::GltfPose pose = loaders::rest_pose(model);
    std::uint64_t first_triangle = 0, first_vertex = 0, first_line = 0, first_point = 0;
    for (const loaders::GltfDrawItem& item : loaders::draw_list(model, pose, scene)) {
        for (const loaders::GltfPrimitive& p : model.meshes[static_cast<std::size_t>(item.mesh)].primitives) {
            const std::uint64_t triangles = p.mesh.triangle_count(), vertices = p.mesh.positions.size();
            const std::uint64_t lines = p.mesh.line_count(), points = p.mesh.point_count();
            const std::string path = primitive_path(model, item, p);
            if (query.triangle && *query.triangle >= first_triangle && *query.triangle < first_triangle + triangles) {
                const auto local = static_cast<std::uint32_t>(*query.triangle - first_triangle);
                out.primitive.push_back(SourcePlace{file, 0, path + ", " + triangle_place(p, local)});
            }
            if (query.line && *query.line >= first_line && *query.line < first_line + lines)
                out.primitive.push_back(SourcePlace{file, 0, path + ", " + line_point_place(p, static_cast<std::uint32_t>(*query.line - first_line))});
            if (query.point && *query.point >= first_point && *query.point < first_point + points)
                out.primitive.push_back(SourcePlace{file, 0, path + ", " + line_point_place(p, static_cast<std::uint32_t>(*query.point - first_point))});
            for (std::size_t k = 0; k < query.vertices.size(); ++k) {
                const std::uint32_t v = query.vertices[k];
                if (v < first_vertex || v >= first_vertex + vertices) continue;
                out.vertices[k].push_back(SourcePlace{file, 0,
                                                      path + ", vertex " + std::to_string(v - first_vertex) +
                                                          " (POSITION accessor " + std::to_string(p.position_accessor) +
                                                          ")"});
            }
            first_triangle += triangles;
            first_vertex += vertices;
            first_line += lines;
            first_point += points;
        }
    }
}

}  // namespace

Sources find_sources(const SceneSpec& spec, const SourceQuery& query) {
    Sources out;
    out.vertices.resize(query.vertices.size());
    if (const auto* gltf = std::get_if<GltfScene>(&spec.source)) {
        add_gltf_places(spec, *gltf, query, out);
        return out;
    }
    if (const auto* md2 = std::get_if<Md2Keyframes>(&spec.source)) {
        add_md2_places(spec, *md2, query, out);
        return out;
    }
    std::vector<std::filesystem::path> files;  // the frame's keys, each once
    for (const std::filesystem::path& key : choose_frame(spec).keys)
        if (std::find(files.begin(), files.end(), key) == files.end()) files.push_back(key);
    for (const std::filesystem::path& file : files) add_obj_places(file, spec, query, out);
    return out;
}

}  // namespace mmm::scene

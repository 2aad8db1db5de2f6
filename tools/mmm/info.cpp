// `mmm info [--json] FILE.obj`: counts and diagnostics of one OBJ file (FILE.md2: info_md2.cpp), or
// of a file read through the assimp module (FILE.3ds, FILE.dae, ...), naming assimp's importer.
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "flag_values.hpp"
#include "info_gltf.hpp"
#include "info_md2.hpp"
#include "json_output.hpp"
#include "messages.hpp"
#include "mmm/loaders/assimp.hpp"
#include "mmm/loaders/obj.hpp"
#include "mmm/scene/scene.hpp"
#include "render_flags.hpp"

namespace mmm::cli {

namespace {

/// One object with fixed keys, in a fixed order (scripts and tests compare it as text).
nlohmann::ordered_json info_json(const loaders::Mesh& mesh, const std::vector<core::Diagnostic>& diagnostics) {
    nlohmann::ordered_json j;
    j["positions"] = mesh.position_count;
    j["texcoords"] = mesh.texcoord_count;
    j["normals"] = mesh.normal_count;
    j["vertices"] = mesh.vertex_count();
    j["triangles"] = mesh.triangle_count();
    j["lines"] = mesh.line_count();
    j["points"] = mesh.point_count();
    j["materials"] = mesh.materials.size();
    j["material_list"] = nlohmann::ordered_json::array();
    for (const loaders::Material& m : mesh.materials) {
        nlohmann::ordered_json material;
        material["name"] = m.name;
        material["diffuse"] = {m.diffuse.r, m.diffuse.g, m.diffuse.b};
        material["map_Kd"] = m.map_Kd.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(m.map_Kd.path);
        material["map_Kd_exists"] = !m.map_Kd.empty() && std::filesystem::is_regular_file(m.map_Kd.path);
        j["material_list"].push_back(std::move(material));
    }
    j["groups"] = mesh.groups.size();
    j["has_colors"] = !mesh.colors.empty();
    j["warnings"] = nlohmann::ordered_json::array();
    for (const core::Diagnostic& d : diagnostics) {
        if (d.severity != core::Severity::warning) continue;
        j["warnings"].push_back({{"file", d.where.file}, {"line", d.where.line}, {"message", d.message}});
    }
    return j;
}

/// "    NAME  Kd r g b  map_Kd PATH": the texture is the one `mmm render` samples on unit 0; a
/// file that is not there is marked, because the render then warns and draws white.
void print_material(const loaders::Material& m) {
    std::printf("    %s  Kd %g %g %g", m.name.empty() ? "\"\"" : core::printable(m.name).c_str(), static_cast<double>(m.diffuse.r),
                static_cast<double>(m.diffuse.g), static_cast<double>(m.diffuse.b));
    if (!m.map_Kd.empty())
        std::printf("  map_Kd %s%s", core::printable(m.map_Kd.path).c_str(),
                    std::filesystem::is_regular_file(m.map_Kd.path) ? "" : " (missing)");
    std::printf("\n");
}

/// The counts of `mesh`, after a line naming `path` when it is not empty.
void print_text(const std::string& path, const loaders::Mesh& mesh, std::size_t warnings,
                const char* vertex_note = "one per distinct v/vt/vn") {
    if (!path.empty()) std::printf("%s\n", core::printable(path).c_str());
    std::printf("  positions  %zu\n", mesh.position_count);
    std::printf("  texcoords  %zu\n", mesh.texcoord_count);
    std::printf("  normals    %zu%s\n", mesh.normal_count, mesh.normals_generated ? " (normals generated)" : "");
    std::printf("  vertices   %zu (%s)\n", mesh.vertex_count(), vertex_note);
    std::printf("  triangles  %zu\n", mesh.triangle_count());
    // Lines (segments of `l`) and points (of `p`) only when the file has some.
    if (mesh.line_count() > 0) std::printf("  lines      %zu\n", mesh.line_count());
    if (mesh.point_count() > 0) std::printf("  points     %zu\n", mesh.point_count());
    std::printf("  materials  %zu\n", mesh.materials.size());
    for (const loaders::Material& m : mesh.materials) print_material(m);
    std::printf("  groups     %zu\n", mesh.groups.size());
    std::printf("  colors     %s\n", mesh.colors.empty() ? "no" : "yes");
    std::printf("  warnings   %zu\n", warnings);
}

/// A file of the assimp module: the OBJ report, after the importer and its counts.
int info_assimp(const std::string& path, bool as_json, const std::string& asset_root) {
    loaders::ObjOptions options;
    options.asset_root = asset_root;
    const loaders::AssimpResult result = loaders::read_assimp(path, options);
    print_diagnostics(result.diagnostics);
    if (!result.ok()) return k_exit_failed;
    if (as_json) {
        nlohmann::ordered_json j;
        j["importer"] = result.importer;
        j["meshes"] = result.mesh_count;
        j["skipped_primitives"] = result.skipped_primitives;
        j.update(info_json(result.mesh, result.diagnostics));
        j["shapes"] = nlohmann::ordered_json::array();
        for (const loaders::AssimpShape& shape : result.shapes) j["shapes"].push_back({{"name", shape.name}, {"weight", shape.weight}});
        std::printf("%s\n", dump_json(j).c_str());
        return k_exit_ok;
    }
    std::size_t warnings = 0;
    for (const core::Diagnostic& d : result.diagnostics) warnings += d.severity == core::Severity::warning;
    std::printf("%s\n", core::printable(path).c_str());
    std::printf("  importer   %s (assimp)\n", core::printable(result.importer).c_str());
    std::printf("  meshes     %zu", result.mesh_count);
    if (result.skipped_primitives > 0) std::printf(" (%zu points and lines not drawn)", result.skipped_primitives);
    std::printf("\n");
    print_text({}, result.mesh, warnings, "as the importer made them");
    // The file's own blend shapes (FBX blend-shape channels), only when it has some: each name
    // and the weight assimp reports, which a scene's blend_shapes uses when it gives none.
    if (!result.shapes.empty()) {
        std::printf("  shapes     %zu\n", result.shapes.size());
        for (const loaders::AssimpShape& shape : result.shapes)
            std::printf("    %s  weight %g\n", shape.name.empty() ? "\"\"" : core::printable(shape.name).c_str(),
                        static_cast<double>(shape.weight));
    }
    return k_exit_ok;
}

}  // namespace

int cmd_info(int argc, char** argv) {
    CLI::App app{"Counts and diagnostics of an OBJ file (and the MTL files it names), of a Quake II MD2\n"
                 "model (frames, animations, skins), a Quake III MD3 model (frames, surfaces, animations), a\n"
                 "Quake I MDL model (frames, frame groups, skins, animations),\n"
                 "of a glTF file, or of a file read through the assimp module. Diagnostics go to stderr as FILE:LINE:COL: error:\n"
                 "MESSAGE; the exit code is 1 when there are errors.",
                 "mmm info"};
    std::string path;
    bool as_json = false;
    app.add_option("FILE", path, "OBJ file, .md2, .md3 or .mdl model, glTF (.gltf, .glb), or a format of the assimp module (.3ds, .dae, .fbx, ...)")->required();
    app.add_flag("--json", as_json, "print one JSON object (positions, texcoords, normals, vertices, triangles, "
                                    "materials, material_list, groups, has_colors, warnings)");
    std::string asset_root;
    app.add_option("--asset-root", asset_root, k_asset_root_help);
    std::string threads_text;
    app.add_option("--threads", threads_text, "threads for a large OBJ's parse, 0 = all cores (the result never depends on it)");
    if (const int code = parse_arguments(app, argc, argv); code >= 0) return code;
    int threads = 0;
    try {
        if (!threads_text.empty()) threads = int_flag("--threads", threads_text, 0, 1024);
    } catch (const UsageError& e) {
        return usage_error(app, e.message);
    }
    if (is_md2_path(path)) return info_md2(path, as_json, asset_root);
    if (is_mdl_path(path)) return info_mdl(path, as_json);
    if (scene::is_keyframe_model(path)) return info_md3(path, as_json, asset_root);
    if (is_gltf_path(path)) return info_gltf(path, as_json, asset_root);
    if (loaders::is_assimp_extension(path)) return info_assimp(path, as_json, asset_root);

    if (const std::optional<core::Diagnostic> problem = scene::mesh_file_problem(path)) {
        print_diagnostics({*problem});
        return k_exit_failed;
    }
    loaders::ObjOptions options;
    options.asset_root = asset_root;
    options.threads = threads;
    const loaders::ObjResult result = loaders::read_obj(path, options);
    print_diagnostics(result.diagnostics);
    if (!result.ok()) return k_exit_failed;
    if (as_json) {
        std::printf("%s\n", dump_json(info_json(result.mesh, result.diagnostics)).c_str());
    } else {
        std::size_t warnings = 0;
        for (const core::Diagnostic& d : result.diagnostics) warnings += d.severity == core::Severity::warning;
        print_text(path, result.mesh, warnings);
    }
    return k_exit_ok;
}

}  // namespace mmm::cli

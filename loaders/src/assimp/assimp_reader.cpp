// read_assimp: a mesh file read by assimp in the reader process (assimp_process.hpp), turned into
// a Mesh (mmm/loaders/assimp.hpp).
#include "mmm/loaders/assimp.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string_view>
#include <system_error>

#include "assimp/assimp_process.hpp"
#include "io/line_cursor.hpp"
#include "mmm/core/input_file.hpp"
#include "mmm/loaders/asset_path.hpp"

namespace mmm::loaders {

namespace {

namespace fs = std::filesystem;

core::Diagnostic diagnostic(core::Severity severity, core::DiagCode code, const std::string& file, std::string message) {
    core::Diagnostic d;
    d.severity = severity;
    d.code = code;
    d.where.file = file;
    d.message = std::move(message);
    return d;
}

core::Diagnostic error(core::DiagCode code, const std::string& file, std::string message) {
    return diagnostic(core::Severity::error, code, file, std::move(message));
}

std::string lower_extension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

/// The format's name for messages: the extension in capitals, without the dot.
std::string format_name(const fs::path& path) {
    std::string ext = lower_extension(path).substr(1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return ext;
}

/// The most a file of `file_bytes` may become: as many vertices or triangles as an OBJ at the
/// file limit could hold ("v 0 0 0" is 8 bytes), and at most 2^24 plus 16 per byte of this file,
/// so a small file cannot instance one mesh into billions of vertices.
std::uint64_t output_bound(std::uint64_t file_bytes, const core::Limits& limits) {
    const std::uint64_t relative = (std::uint64_t{1} << 24) + std::min<std::uint64_t>(file_bytes, std::uint64_t{1} << 40) * 16;
    return std::min({limits.max_file_bytes / 8, relative, std::uint64_t{0x7fffffff}});
}

glm::vec3 vec3(const float* v) { return glm::vec3(v[0], v[1], v[2]); }

/// The material's texture: resolved against the model's folder inside the asset root; an
/// embedded texture ("*0") is not read (white, with a warning), a missing file renders white.
TextureMap texture_map(const std::string& stored, const fs::path& model, const fs::path& root, AssimpResult& out) {
    TextureMap map;
    if (stored.empty()) return map;
    const std::string file = model.string();
    if (stored[0] == '*') {
        out.diagnostics.push_back(diagnostic(core::Severity::warning, core::DiagCode::ignored_value, file,
                                             "embedded texture " + detail::quote(stored) + " is not read; it renders as white"));
        return map;
    }
    const fs::path folder = model.parent_path().empty() ? fs::path(".") : model.parent_path();
    const AssetPath resolved = resolve_asset_path(stored, ReferenceSyntax::path, folder, root);
    if (!resolved.ok()) {
        out.diagnostics.push_back(error(core::DiagCode::asset_refused, file, "texture " + resolved.refusal));
        return map;
    }
    map.path = resolved.path.string();
    std::error_code ec;
    if (!fs::exists(resolved.path, ec)) {
        out.diagnostics.push_back(diagnostic(core::Severity::warning, core::DiagCode::texture_missing, file,
                                             "texture " + detail::quote(stored) + " not found; it renders as white"));
    }
    return map;
}

/// The located notes of the reader's own reading (a Collada file's morph controllers).
void add_notes(const mmm_assimp_scene& s, const std::string& file, AssimpResult& out) {
    for (std::size_t i = 0; i < s.note_count; ++i) {
        const mmm_assimp_note& n = s.notes[i];
        const core::DiagCode code = n.code == MMM_ASSIMP_NOTE_IGNORED     ? core::DiagCode::ignored_value
                                    : n.code == MMM_ASSIMP_NOTE_TOO_LARGE ? core::DiagCode::too_large
                                                                          : core::DiagCode::malformed_statement;
        core::Diagnostic d = diagnostic(n.error != 0 ? core::Severity::error : core::Severity::warning, code, file, n.message);
        d.where.line = static_cast<int>(n.line);  // the wire holds them below 2^31
        d.where.column = static_cast<int>(n.column);
        out.diagnostics.push_back(std::move(d));
    }
}

void convert(const mmm_assimp_scene& s, const fs::path& path, const ObjOptions& options, AssimpResult& out) {
    Mesh& mesh = out.mesh;
    const std::size_t n = s.vertex_count;
    mesh.positions.resize(n);
    for (std::size_t i = 0; i < n; ++i) mesh.positions[i] = vec3(s.positions + 3 * i);
    if (s.normals != nullptr) {
        mesh.normals.resize(n);
        for (std::size_t i = 0; i < n; ++i) mesh.normals[i] = vec3(s.normals + 3 * i);
    }
    if (s.texcoords != nullptr) {
        mesh.texcoords.resize(n);
        for (std::size_t i = 0; i < n; ++i) mesh.texcoords[i] = glm::vec2(s.texcoords[2 * i], s.texcoords[2 * i + 1]);
    }
    if (s.colors != nullptr) {
        mesh.colors.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            mesh.colors[i] = glm::vec4(s.colors[4 * i], s.colors[4 * i + 1], s.colors[4 * i + 2], s.colors[4 * i + 3]);
    }
    mesh.indices.assign(s.indices, s.indices + 3 * s.triangle_count);
    mesh.triangle_material.assign(s.triangle_material, s.triangle_material + s.triangle_count);
    mesh.normals_generated = s.normals_generated != 0;
    mesh.position_count = n;
    mesh.texcoord_count = s.texcoords != nullptr ? n : 0;
    mesh.normal_count = s.normals != nullptr && s.normals_generated == 0 ? n : 0;
    mesh.groups.push_back(Group{"default", 0, static_cast<std::uint32_t>(s.triangle_count)});
    if (!options.load_materials) {
        std::fill(mesh.triangle_material.begin(), mesh.triangle_material.end(), -1);
        return;
    }
    const fs::path root = effective_asset_root(options.asset_root, path);
    for (std::size_t i = 0; i < s.material_count; ++i) {
        const mmm_assimp_material& m = s.materials[i];
        Material material;
        material.name = m.name;
        material.ambient = vec3(m.ambient);
        material.diffuse = vec3(m.diffuse);
        material.specular = vec3(m.specular);
        material.emission = vec3(m.emission);
        // assimp's shininess is the exponent, as MTL's Ns (its OBJ importer stores Ns there).
        material.shininess = std::clamp(m.shininess, 0.0f, 1000.0f);
        material.dissolve = std::clamp(m.opacity, 0.0f, 1.0f);
        material.map_Kd = texture_map(m.diffuse_texture, path, root, out);
        mesh.materials.push_back(std::move(material));
    }
}

/// The scene's blend shapes, checked: finite positions and normals (an error: a shape of NaN would
/// draw holes at any weight), a finite weight (else 0, with a warning).
void convert_shapes(const mmm_assimp_scene& s, const fs::path& path, AssimpResult& out) {
    const std::string file = path.string();
    const std::size_t n = s.vertex_count;
    const auto finite = [](const float* v, std::size_t count) {
        return std::all_of(v, v + count, [](float f) { return std::isfinite(f); });
    };
    for (std::size_t k = 0; k < s.shape_count; ++k) {
        const mmm_assimp_shape& in = s.shapes[k];
        AssimpShape shape;
        shape.name = in.name;
        const std::string named = "blend shape " + std::to_string(k) + (shape.name.empty() ? "" : " " + detail::quote(shape.name));
        if (!finite(in.positions, 3 * n) || (in.normals != nullptr && !finite(in.normals, 3 * n))) {
            out.diagnostics.push_back(error(core::DiagCode::malformed_statement, file, named + " has a position or normal that is not finite"));
            return;
        }
        shape.weight = in.weight;
        if (!std::isfinite(shape.weight)) {
            out.diagnostics.push_back(diagnostic(core::Severity::warning, core::DiagCode::ignored_value, file,
                                                 named + " has a weight that is not finite; it is taken as 0"));
            shape.weight = 0.0f;
        }
        shape.positions.resize(n);
        for (std::size_t i = 0; i < n; ++i) shape.positions[i] = vec3(in.positions + 3 * i);
        if (in.normals != nullptr && s.normals != nullptr) {
            shape.normals.resize(n);
            for (std::size_t i = 0; i < n; ++i) shape.normals[i] = vec3(in.normals + 3 * i);
        }
        out.shapes.push_back(std::move(shape));
    }
}

}  // namespace

const std::vector<std::string>& assimp_extensions() {
    // assimp 5.2's importers (Importer::GetExtensionList), less mmm's own formats (.md3 and .mdl
    // too: assimp's MD3 and MDL readers give the first frame only) and .xml, .raw.
    static const std::vector<std::string> list = {
        ".3d",   ".3ds",     ".3mf",   ".ac",    ".ac3d", ".acc",   ".amf",  ".ase",     ".ask",    ".assbin",
        ".b3d",  ".blend",   ".bsp",   ".bvh",   ".cob",  ".csm",   ".dae",  ".dxf",     ".enff",   ".fbx",
        ".hmp",  ".ifc",     ".ifczip", ".iqm",  ".irr",  ".irrmesh", ".lwo", ".lws",    ".lxo",
        ".md5anim", ".md5camera", ".md5mesh", ".mdc", ".mesh", ".mot", ".ms3d", ".ndo",    ".nff",
        ".off",  ".ogex",    ".pk3",   ".ply",   ".pmx",  ".prj",   ".q3o",  ".q3s",     ".scn",    ".sib",
        ".smd",  ".step",    ".stl",   ".stp",   ".ter",  ".uc",    ".vta",  ".x",       ".x3d",    ".x3db",
        ".xgl",  ".zae",     ".zgl"};
    return list;
}

bool is_assimp_extension(const fs::path& path) {
    const std::vector<std::string>& list = assimp_extensions();
    return std::binary_search(list.begin(), list.end(), lower_extension(path));
}

namespace {

std::uint64_t saturating_sum(std::initializer_list<std::uint64_t> terms) {
    std::uint64_t sum = 0;
    for (const std::uint64_t t : terms) sum = t > ~std::uint64_t{0} - sum ? ~std::uint64_t{0} : sum + t;
    return sum;
}

std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b) {
    return a != 0 && b > ~std::uint64_t{0} / a ? ~std::uint64_t{0} : a * b;
}

}  // namespace

AssimpCaps assimp_caps(std::uint64_t file_bytes, const core::Limits& limits) {
    using L = core::Limits;
    AssimpCaps caps;
    rlimit own{};
    if (limits.max_assimp_memory_bytes != 0) {
        caps.memory_bytes = limits.max_assimp_memory_bytes;
    } else if (::getrlimit(RLIMIT_AS, &own) == 0 && own.rlim_cur != RLIM_INFINITY) {
        caps.memory_bytes = own.rlim_cur;
        caps.memory_from_process = true;
    } else {
        caps.memory_bytes = saturating_sum({L::k_assimp_memory_base,
                                            saturating_product(L::k_assimp_memory_per_vertex, output_bound(file_bytes, limits)),
                                            saturating_product(L::k_assimp_memory_per_file_byte, file_bytes)});
    }
    const std::uint64_t mib = (file_bytes + (std::uint64_t{1} << 20) - 1) >> 20;
    caps.cpu_seconds = limits.max_assimp_cpu_seconds != 0
                           ? limits.max_assimp_cpu_seconds
                           : saturating_sum({L::k_assimp_cpu_seconds_base, saturating_product(L::k_assimp_cpu_seconds_per_mib, mib)});
    caps.cpu_seconds = std::min<std::uint64_t>(caps.cpu_seconds, std::uint64_t{1} << 30);  // a count of seconds rlimit and chrono both hold
    caps.wall_seconds = 4 * caps.cpu_seconds;
    return caps;
}

AssimpResult read_assimp(const fs::path& path, const ObjOptions& options) {
    return detail::read_assimp_with(path, options, detail::run_assimp_reader);
}

AssimpResult detail::read_assimp_with(const fs::path& path, const ObjOptions& options, AssimpReadFunction read) {
    AssimpResult out;
    const std::string file = path.string();
    std::uint64_t file_bytes = 0;
    {
        // The size is checked (and the file shown to be readable) before assimp opens it.
        core::InputFile input;
        std::string why;
        const core::InputStatus status = input.open(path, options.limits.max_file_bytes, "ObjOptions::limits.max_file_bytes", why);
        if (status != core::InputStatus::ok) {
            out.diagnostics.push_back(error(status == core::InputStatus::too_large ? core::DiagCode::too_large
                                                                                   : core::DiagCode::file_unreadable,
                                            file, why));
            return out;
        }
        file_bytes = input.text().size();
    }
    const std::string root = effective_asset_root(options.asset_root, path).string();
    const std::uint64_t bound = output_bound(file_bytes, options.limits);
    const mmm_assimp_limits limits{options.limits.max_file_bytes, bound, bound, options.limits.max_materials, root.c_str()};
    assimp_wire::Reply reply;
    detail::ReaderFailure failure;
    if (!read(file, limits, assimp_caps(file_bytes, options.limits), reply, failure)) {
        out.importer = reply.importer;
        if (failure.code == core::DiagCode::format_unavailable)
            failure.message = "reading " + format_name(path) + " files needs mmm's assimp reader (" + failure.message + ")";
        out.diagnostics.push_back(error(failure.code, file, failure.message));
        return out;
    }
    const mmm_assimp_scene* scene = &reply.scene;
    out.importer = scene->importer;
    add_notes(*scene, file, out);
    if (scene->status == 3) {
        // mmm's own reading in the reader refused the file: its error notes say where.
        if (out.ok()) out.diagnostics.push_back(error(core::DiagCode::malformed_statement, file, "mmm-assimp-read refused the file"));
        return out;
    }
    if (scene->status != 0) {
        // Status 2 is one of mmm's limits (or memory), said in mmm's words; 1 is assimp's own text.
        if (scene->status == 2) {
            out.diagnostics.push_back(error(core::DiagCode::too_large, file, scene->error));
        } else {
            const std::string by = out.importer.empty() ? "assimp" : "assimp (" + out.importer + ")";
            out.diagnostics.push_back(error(core::DiagCode::malformed_statement, file, by + ": " + scene->error));
        }
        return out;
    }
    out.mesh_count = scene->mesh_count;
    out.skipped_primitives = scene->skipped_primitives;
    convert(*scene, path, options, out);
    convert_shapes(*scene, path, out);
    if (!out.ok()) {
        out.mesh = Mesh{};
        out.shapes.clear();
    }
    return out;
}

ObjResult read_mesh_file(const fs::path& path, const ObjOptions& options) {
    if (!is_assimp_extension(path)) return read_obj(path, options);
    AssimpResult read = read_assimp(path, options);
    ObjResult out;
    out.mesh = std::move(read.mesh);
    out.diagnostics = std::move(read.diagnostics);
    return out;
}

}  // namespace mmm::loaders

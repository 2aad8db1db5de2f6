// `mmm info` for glTF files: meshes, primitives, vertices, triangles, morph targets (named from
// extras.targetNames when the file has them), animations (name, channels, duration), nodes,
// scenes, cameras, materials and images.
#include "info_gltf.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "json_output.hpp"
#include "messages.hpp"
#include "mmm/loaders/gltf.hpp"

namespace mmm::cli {

namespace {

struct MeshCounts {
    std::size_t vertices = 0, triangles = 0, lines = 0, points = 0;
};

MeshCounts counts(const loaders::GltfMesh& mesh) {
    MeshCounts c;
    for (const loaders::GltfPrimitive& p : mesh.primitives) {
        c.vertices += p.mesh.vertex_count();
        c.triangles += p.mesh.triangle_count();
        c.lines += p.mesh.line_count();  // modes 1 to 3, as segments
        c.points += p.mesh.point_count();
    }
    return c;
}

std::string display_name(const std::string& name) { return name.empty() ? "\"\"" : core::printable(name); }

nlohmann::ordered_json info_json(const loaders::GltfModel& m, std::size_t warnings) {
    nlohmann::ordered_json j;
    j["meshes"] = nlohmann::ordered_json::array();
    for (const loaders::GltfMesh& mesh : m.meshes) {
        const MeshCounts c = counts(mesh);
        j["meshes"].push_back({{"name", mesh.name}, {"primitives", mesh.primitives.size()}, {"vertices", c.vertices},
                               {"triangles", c.triangles}, {"lines", c.lines}, {"points", c.points},
                               {"targets", mesh.target_count()},
                               {"target_names", mesh.target_names}});
    }
    j["animations"] = nlohmann::ordered_json::array();
    for (const loaders::GltfAnimation& a : m.animations)
        j["animations"].push_back({{"name", a.name}, {"channels", a.channels.size()}, {"duration", a.end}});
    j["nodes"] = m.nodes.size();
    j["scenes"] = m.scenes.size();
    j["default_scene"] = m.default_scene;
    j["cameras"] = m.cameras.size();
    j["materials"] = m.materials.size();
    j["images"] = m.images.size();
    j["warnings"] = warnings;
    return j;
}

void print_mesh(const loaders::GltfMesh& mesh) {
    const MeshCounts c = counts(mesh);
    std::printf("    %s  primitives %zu  vertices %zu  triangles %zu", display_name(mesh.name).c_str(),
                mesh.primitives.size(), c.vertices, c.triangles);
    if (c.lines > 0) std::printf("  lines %zu", c.lines);
    if (c.points > 0) std::printf("  points %zu", c.points);
    std::printf("  targets %zu", mesh.target_count());
    for (std::size_t k = 0; k < mesh.target_names.size(); ++k)
        std::printf("%s%s", k == 0 ? " (" : ", ", core::printable(mesh.target_names[k]).c_str());
    std::printf("%s\n", mesh.target_names.empty() ? "" : ")");
}

void print_text(const std::string& path, const loaders::GltfModel& m, std::size_t warnings) {
    std::printf("%s\n", core::printable(path).c_str());
    std::printf("  meshes     %zu\n", m.meshes.size());
    for (const loaders::GltfMesh& mesh : m.meshes) print_mesh(mesh);
    std::printf("  animations %zu\n", m.animations.size());
    for (const loaders::GltfAnimation& a : m.animations)
        std::printf("    %s  channels %zu  duration %g s\n", display_name(a.name).c_str(), a.channels.size(),
                    static_cast<double>(a.end));
    std::printf("  nodes      %zu\n", m.nodes.size());
    std::printf("  scenes     %zu (default %d)\n", m.scenes.size(), m.default_scene);
    std::printf("  cameras    %zu\n", m.cameras.size());
    std::printf("  materials  %zu\n", m.materials.size());
    std::printf("  images     %zu\n", m.images.size());
    std::printf("  warnings   %zu\n", warnings);
}

}  // namespace

bool is_gltf_path(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".gltf" || ext == ".glb";
}

int info_gltf(const std::string& path, bool as_json, const std::string& asset_root) {
    loaders::GltfOptions options;
    options.asset_root = asset_root;
    const loaders::GltfResult result = loaders::read_gltf(path, options);
    print_diagnostics(result.diagnostics);
    if (!result.ok()) return k_exit_failed;
    std::size_t warnings = 0;
    for (const core::Diagnostic& d : result.diagnostics) warnings += d.severity == core::Severity::warning;
    if (as_json) std::printf("%s\n", dump_json(info_json(result.model, warnings)).c_str());
    else print_text(path, result.model, warnings);
    return k_exit_ok;
}

}  // namespace mmm::cli

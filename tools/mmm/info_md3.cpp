// `mmm info FILE.md3`: frames, surfaces (with their first shader), vertices, triangles, animations.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "exit_codes.hpp"
#include "info_md2.hpp"
#include "json_output.hpp"
#include "messages.hpp"
#include "mmm/loaders/md3.hpp"

namespace mmm::cli {

namespace {

/// One object with fixed keys, in a fixed order (scripts and tests compare it as text).
nlohmann::ordered_json md3_json(const loaders::Md3Model& m) {
    const loaders::Mesh& mesh = m.frames.front().mesh;
    nlohmann::ordered_json j;
    j["frames"] = m.frames.size();
    j["vertices"] = mesh.vertex_count();
    j["triangles"] = mesh.triangle_count();
    j["surfaces"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < m.surfaces.size(); ++i) j["surfaces"].push_back({{"name", m.surfaces[i]}, {"shader", m.shaders[i]}});
    j["animations"] = nlohmann::ordered_json::array();
    for (const loaders::Md2Animation& a : m.animations)
        j["animations"].push_back({{"name", a.name}, {"first_frame", a.first_frame}, {"frame_count", a.frame_count}});
    return j;
}

void print_md3_text(const std::string& path, const loaders::Md3Model& m) {
    const loaders::Mesh& mesh = m.frames.front().mesh;
    std::printf("%s\n", core::printable(path).c_str());
    std::printf("  frames      %zu\n", m.frames.size());
    std::printf("  vertices    %zu per frame\n", mesh.vertex_count());
    std::printf("  triangles   %zu\n", mesh.triangle_count());
    std::printf("  surfaces    %zu\n", m.surfaces.size());
    for (std::size_t i = 0; i < m.surfaces.size(); ++i)
        std::printf("    %-10s shader %s\n", core::printable(m.surfaces[i]).c_str(),
                    m.shaders[i].empty() ? "none" : core::printable(m.shaders[i]).c_str());
    std::printf("  animations  %zu\n", m.animations.size());
    for (const loaders::Md2Animation& a : m.animations)
        std::printf("    %-10s frames %zu-%zu (%zu)\n", core::printable(a.name).c_str(), a.first_frame,
                    a.first_frame + a.frame_count - 1, a.frame_count);
}

}  // namespace

int info_md3(const std::string& path, bool as_json, const std::string& asset_root) {
    loaders::Md3Options options;
    options.asset_root = asset_root;
    const loaders::Md3Result result = loaders::read_md3(path, options);
    print_diagnostics(result.diagnostics);
    if (!result.ok()) return k_exit_failed;
    if (as_json) std::printf("%s\n", dump_json(md3_json(result.model)).c_str());
    else print_md3_text(path, result.model);
    return k_exit_ok;
}

}  // namespace mmm::cli

// `mmm info FILE.mdl`: frames (groups expanded into poses), vertices with the seam's copies,
// triangles, skins, frame groups with their intervals, the header's values, animations.
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "exit_codes.hpp"
#include "info_md2.hpp"
#include "json_output.hpp"
#include "messages.hpp"
#include "mmm/loaders/mdl.hpp"

namespace mmm::cli {

namespace {

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

std::string numbers(const std::vector<float>& values) {
    std::string out;
    for (const float v : values) {
        if (!out.empty()) out += ' ';
        out += number(v);
    }
    return out;
}

std::string vec3_text(const glm::vec3& v) { return numbers({v.x, v.y, v.z}); }

std::size_t frame_groups(const loaders::MdlModel& m) {
    std::size_t n = 0;
    for (const loaders::MdlFrameEntry& e : m.frame_entries) n += e.group;
    return n;
}

/// One object with fixed keys, in a fixed order (scripts and tests compare it as text).
nlohmann::ordered_json mdl_json(const loaders::MdlModel& m) {
    const loaders::Mesh& mesh = m.frames.front().mesh;
    nlohmann::ordered_json j;
    j["frames"] = m.frames.size();
    j["file_frames"] = m.frame_entries.size();
    j["vertices"] = mesh.vertex_count();
    j["file_vertices"] = m.mdl_vertex_count;
    j["triangles"] = mesh.triangle_count();
    j["skin_width"] = m.skin_width;
    j["skin_height"] = m.skin_height;
    j["skins"] = nlohmann::ordered_json::array();
    for (const loaders::MdlSkin& s : m.skins)
        j["skins"].push_back({{"pictures", s.pictures.size()}, {"intervals", s.intervals}});
    j["frame_groups"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < m.frame_entries.size(); ++i) {
        const loaders::MdlFrameEntry& e = m.frame_entries[i];
        if (e.group)
            j["frame_groups"].push_back(
                {{"entry", i}, {"first_frame", e.first_pose}, {"frame_count", e.pose_count}, {"intervals", e.intervals}});
    }
    j["scale"] = {m.scale.x, m.scale.y, m.scale.z};
    j["translate"] = {m.translate.x, m.translate.y, m.translate.z};
    j["bounding_radius"] = m.bounding_radius;
    j["eye_position"] = {m.eye_position.x, m.eye_position.y, m.eye_position.z};
    j["synctype"] = m.synctype;
    j["flags"] = m.flags;
    j["size"] = m.size;
    j["skin"] = m.skin.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(m.skin);
    j["animations"] = nlohmann::ordered_json::array();
    for (const loaders::Md2Animation& a : m.animations)
        j["animations"].push_back({{"name", a.name}, {"first_frame", a.first_frame}, {"frame_count", a.frame_count}});
    return j;
}

void print_mdl_text(const std::string& path, const loaders::MdlModel& m) {
    const loaders::Mesh& mesh = m.frames.front().mesh;
    std::printf("%s\n", core::printable(path).c_str());
    std::printf("  frames      %zu (the file's %zu, frame groups expanded)\n", m.frames.size(), m.frame_entries.size());
    std::size_t back = 0;
    for (const std::uint8_t b : m.vertex_back) back += b;
    std::printf("  vertices    %zu per frame (%zu in the file; %zu on the seam's back side)\n", mesh.vertex_count(),
                m.mdl_vertex_count, back);
    std::printf("  triangles   %zu\n", mesh.triangle_count());
    std::printf("  skins       %zu of %d x %d palette indices", m.skins.size(), m.skin_width, m.skin_height);
    if (!m.skin.empty()) std::printf("; drawn with %s", core::printable(m.skin).c_str());
    std::printf("\n");
    for (std::size_t i = 0; i < m.skins.size(); ++i) {
        const loaders::MdlSkin& s = m.skins[i];
        if (s.group) std::printf("    %-10zu group of %zu, intervals %s\n", i, s.pictures.size(), numbers(s.intervals).c_str());
        else std::printf("    %-10zu single\n", i);
    }
    std::printf("  groups      %zu\n", frame_groups(m));
    for (std::size_t i = 0; i < m.frame_entries.size(); ++i) {
        const loaders::MdlFrameEntry& e = m.frame_entries[i];
        if (!e.group) continue;
        std::printf("    entry %-4zu frames %zu-%zu (%zu), intervals %s\n", i, e.first_pose,
                    e.first_pose + e.pose_count - 1, e.pose_count, numbers(e.intervals).c_str());
    }
    std::printf("  header      scale %s, translate %s\n", vec3_text(m.scale).c_str(), vec3_text(m.translate).c_str());
    std::printf("              radius %s, eye %s, synctype %d, flags %d, size %s\n", number(m.bounding_radius).c_str(),
                vec3_text(m.eye_position).c_str(), m.synctype, m.flags, number(m.size).c_str());
    std::printf("  animations  %zu\n", m.animations.size());
    for (const loaders::Md2Animation& a : m.animations)
        std::printf("    %-10s frames %zu-%zu (%zu)\n", core::printable(a.name).c_str(), a.first_frame,
                    a.first_frame + a.frame_count - 1, a.frame_count);
}

}  // namespace

bool is_mdl_path(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return ext == ".mdl";
}

int info_mdl(const std::string& path, bool as_json) {
    const loaders::MdlResult result = loaders::read_mdl(path);
    print_diagnostics(result.diagnostics);
    if (!result.ok()) return k_exit_failed;
    if (as_json) std::printf("%s\n", dump_json(mdl_json(result.model)).c_str());
    else print_mdl_text(path, result.model);
    return k_exit_ok;
}

}  // namespace mmm::cli

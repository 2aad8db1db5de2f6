// SceneSpec's animation source, read and written in one place (see view_animation.hpp).
#include "view_animation.hpp"

#include <algorithm>
#include <cctype>
#include <variant>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "mmm/scene/scene.hpp"

namespace mmm::view {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};

const char* end_name(morph::EndMode end) { return end == morph::EndMode::loop ? "loop" : "clamp"; }

bool plays_its_own_frames(const scene::SceneSpec& spec) {
    return std::holds_alternative<scene::Keyframes>(spec.source) ||
           std::holds_alternative<scene::Md2Keyframes>(spec.source) ||
           std::holds_alternative<scene::GltfScene>(spec.source);
}

bool is_gltf(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".gltf" || extension == ".glb";
}

}  // namespace

void set_command_line_meshes(scene::SceneSpec& spec, const std::vector<std::string>& meshes,
                             const std::string& source_fps, const std::string& display_fps, bool loop) {
    const bool keyframes = !source_fps.empty() || !display_fps.empty();
    if (!keyframes) {
        if (loop) throw cli::UsageError{"--loop: needs keyframes (--source-fps and --display-fps)"};
        if (meshes.empty()) return;
        if (plays_its_own_frames(spec)) {
            throw cli::UsageError{"the scene has keyframes: its meshes are keyframes.meshes, give no A.obj or B.obj"};
        }
        if (meshes.size() == 1 && is_gltf(meshes[0])) {
            scene::GltfScene gltf;
            gltf.path = meshes[0];
            spec.source = std::move(gltf);
            return;
        }
        if (meshes.size() > 2) {
            throw cli::UsageError{"more than two meshes: give --source-fps and --display-fps to play keyframes"};
        }
        scene::set_mesh_a(spec.source, meshes[0]);
        if (meshes.size() == 2) scene::set_mesh_b(spec.source, meshes[1]);
        return;
    }
    if (source_fps.empty() || display_fps.empty()) throw cli::UsageError{"keyframes need both --source-fps and --display-fps"};
    if (meshes.size() < 2) throw cli::UsageError{"keyframes need at least two meshes"};
    if (plays_its_own_frames(spec) || has_blend_shapes(spec)) {
        throw cli::UsageError{"the --scene already says what is drawn; give no meshes with it"};
    }
    scene::Keyframes k;
    k.meshes.assign(meshes.begin(), meshes.end());
    k.source_fps = cli::float_flag("--source-fps", source_fps, 0.001f, 10000.0f);
    k.display_fps = cli::float_flag("--display-fps", display_fps, 0.001f, 10000.0f);
    k.end = loop ? morph::EndMode::loop : morph::EndMode::clamp;
    spec.source = std::move(k);
}

void drop_mesh(scene::SceneSpec& spec, const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".md2") {
        scene::Md2Keyframes md2;
        md2.path = file;
        spec.source = std::move(md2);
        return;
    }
    if (is_gltf(file)) {
        scene::GltfScene gltf;
        gltf.path = file;
        spec.source = std::move(gltf);
        return;
    }
    if (const auto* single = std::get_if<scene::SingleMesh>(&spec.source); single != nullptr && !single->path.empty()) {
        spec.source = scene::MorphPair{single->path, file, single->t};
        return;
    }
    spec.source = scene::SingleMesh{file};
}

std::string missing_mesh(const scene::SceneSpec& spec) {
    if (scene::first_mesh(spec.source).empty()) return "no mesh given (A.obj, or mesh_a or keyframes in --scene)";
    return {};
}

bool has_keyframes(const scene::SceneSpec& spec) { return std::holds_alternative<scene::Keyframes>(spec.source); }
bool has_blend_shapes(const scene::SceneSpec& spec) { return std::holds_alternative<scene::BlendShapes>(spec.source); }
bool has_morph_target(const scene::SceneSpec& spec) { return std::holds_alternative<scene::MorphPair>(spec.source); }

float morph_t(const scene::SceneSpec& spec) { return scene::source_t(spec.source); }

void set_morph_t(scene::SceneSpec& spec, float t) {
    if (!has_keyframes(spec)) scene::set_t(spec.source, t);
}

float shown_blend(const scene::SceneSpec& spec) { return spec.blend.value_or(morph_t(spec)); }

std::optional<KeyframeView> keyframe_view(const scene::SceneSpec& spec) {
    const auto* keys = std::get_if<scene::Keyframes>(&spec.source);
    if (keys == nullptr) return std::nullopt;
    const morph::KeySample sample = scene::keyframe_sample(*keys);
    KeyframeView v;
    v.frame = keys->frame;
    v.key = sample.key;
    v.next = sample.next;
    v.t = sample.t;
    v.count = keys->meshes.size();
    v.frames_per_key = keys->display_fps / keys->source_fps;
    v.display_fps = keys->display_fps;
    return v;
}

void set_display_frame(scene::SceneSpec& spec, std::int64_t frame) {
    if (auto* keys = std::get_if<scene::Keyframes>(&spec.source)) {
        keys->frame = std::clamp<std::int64_t>(frame, -1000000000, 1000000000);
    }
}

std::vector<std::filesystem::path> meshes_drawn(const scene::SceneSpec& spec) { return scene::choose_frame(spec).keys; }

std::vector<std::filesystem::path> keyframe_meshes(const scene::SceneSpec& spec) {
    const auto* keys = std::get_if<scene::Keyframes>(&spec.source);
    return keys != nullptr ? keys->meshes : std::vector<std::filesystem::path>{};
}

scene::FrameChoice keyframe_choice(const scene::SceneSpec& spec) {
    scene::FrameChoice c = scene::choose_frame(spec);
    if (const auto* keys = std::get_if<scene::Keyframes>(&spec.source)) {
        const morph::KeySample sample = scene::keyframe_sample(*keys);  // the one choose_frame took
        c.from = sample.key;
        c.to = sample.next;
    }
    return c;
}

void write_animation(nlohmann::json& root, const scene::SceneSpec& spec,
                     const std::function<std::string(const std::filesystem::path&)>& relative) {
    std::visit(Overloaded{
                   [&](const scene::SingleMesh& s) {
                       root["mesh_a"] = relative(s.path);
                       root["t"] = s.t;
                   },
                   [&](const scene::MorphPair& p) {
                       root["mesh_a"] = relative(p.a);
                       root["mesh_b"] = relative(p.b);
                       root["t"] = p.t;
                   },
                   [&](const scene::Keyframes& k) {
                       nlohmann::json j;
                       j["meshes"] = nlohmann::json::array();
                       for (const auto& m : k.meshes) j["meshes"].push_back(relative(m));
                       j["source_fps"] = k.source_fps;
                       j["display_fps"] = k.display_fps;
                       j["frame"] = k.frame;
                       j["end"] = end_name(k.end);
                       root["keyframes"] = j;
                   },
                   [&](const scene::BlendShapes& b) {
                       root["mesh_a"] = relative(b.base);
                       nlohmann::json j;
                       j["targets"] = nlohmann::json::array();
                       for (const auto& p : b.targets) j["targets"].push_back(relative(p));
                       j["weights"] = b.weights;
                       root["blend_shapes"] = j;
                       root["t"] = b.t;
                   },
                   [&](const scene::Md2Keyframes& m) {
                       nlohmann::json j;
                       j["file"] = relative(m.path);
                       if (!m.animation.empty()) j["animation"] = m.animation;
                       j["source_fps"] = m.source_fps;
                       j["display_fps"] = m.display_fps;
                       j["frame"] = m.frame;
                       j["end"] = end_name(m.end);
                       j["normals"] = m.normals == loaders::Md2Normals::table ? "table" : "area_weighted";
                       root["md2"] = j;
                   },
                   [&](const scene::GltfScene& g) {
                       nlohmann::json j;
                       j["file"] = relative(g.path);
                       if (g.scene >= 0) j["scene"] = g.scene;
                       if (!g.animation.empty()) j["animation"] = g.animation;
                       if (g.time) {
                           j["time"] = *g.time;
                       } else {
                           j["frame"] = g.frame;
                       }
                       j["display_fps"] = g.display_fps;
                       if (!g.weights.empty()) j["weights"] = g.weights;
                       j["camera"] = g.use_camera;
                       root["gltf"] = j;
                   },
               },
               spec.source);
}

}  // namespace mmm::view

// SceneSpec's animation source as the viewer plays it (see view_animation.hpp).
#include "view_animation.hpp"

#include <algorithm>
#include <cctype>
#include <variant>

#include "flag_values.hpp"
#include "mmm/loaders/gltf.hpp"
#include "mmm/scene/scene.hpp"
#include "mmm/scene/timeline.hpp"

namespace mmm::view {

namespace {

bool plays_its_own_frames(const scene::SceneSpec& spec) {
    return std::holds_alternative<scene::Keyframes>(spec.source) ||
           std::holds_alternative<scene::Md2Keyframes>(spec.source) ||
           std::holds_alternative<scene::GltfScene>(spec.source);
}

std::string lower_extension(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

bool is_gltf(const std::filesystem::path& file) {
    const std::string extension = lower_extension(file);
    return extension == ".gltf" || extension == ".glb";
}

/// An MD2 or glTF source (given as the one model, or by the --scene) takes the rates and
/// --loop as its own; false for any other source.
bool set_model_rates(scene::SceneSpec& spec, const std::string& source_fps, const std::string& display_fps, bool loop) {
    if (auto* md2 = std::get_if<scene::Md2Keyframes>(&spec.source)) {
        if (!source_fps.empty()) md2->source_fps = cli::float_flag("--source-fps", source_fps, 0.001f, 10000.0f);
        if (!display_fps.empty()) md2->display_fps = cli::float_flag("--display-fps", display_fps, 0.001f, 10000.0f);
        if (loop) md2->end = morph::EndMode::loop;
        return true;
    }
    if (auto* gltf = std::get_if<scene::GltfScene>(&spec.source)) {
        if (!source_fps.empty()) throw cli::UsageError{"--source-fps: a glTF animation has its own key times"};
        if (loop) throw cli::UsageError{"--loop: needs keyframes or an MD2 model"};
        if (!display_fps.empty()) gltf->display_fps = cli::float_flag("--display-fps", display_fps, 0.001f, 10000.0f);
        return true;
    }
    return false;
}

}  // namespace

void set_command_line_meshes(scene::SceneSpec& spec, const std::vector<std::string>& meshes,
                             const std::string& source_fps, const std::string& display_fps, bool loop) {
    if (meshes.empty() && set_model_rates(spec, source_fps, display_fps, loop)) return;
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
    if (scene::is_keyframe_model(file)) {
        scene::Md2Keyframes md2;
        md2.path = file;
        // An MDL dropped over an MDL keeps its palette: the palette is the game's, not the model's.
        const auto* previous = std::get_if<scene::Md2Keyframes>(&spec.source);
        if (previous && !previous->palette.empty() && scene::is_mdl_model(file)) md2.palette = previous->palette;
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

namespace {

/// The slider's end: the last frame of one pass (scene::Timeline), -1 with no keys.
std::int64_t last_key_frame(std::size_t count, double source_fps, double display_fps, morph::EndMode end) {
    if (count == 0) return -1;
    return std::min<std::int64_t>(scene::Timeline::keys(count, source_fps, display_fps, end).last_frame(), 1000000000);
}

AnimationView keyframes_view(const scene::Keyframes& keys) {
    const morph::KeySample sample = scene::keyframe_sample(keys);
    AnimationView v;
    v.frame = keys.frame;
    v.key = sample.key;
    v.next = sample.next;
    v.t = sample.t;
    v.count = keys.meshes.size();
    v.frames_per_key = keys.display_fps / keys.source_fps;
    v.display_fps = keys.display_fps;
    v.last_frame = last_key_frame(v.count, keys.source_fps, keys.display_fps, keys.end);
    return v;
}

/// The key pair comes from choose_md2_frame once the file's frames are counted.
AnimationView md2_view(const scene::SceneSpec& spec, const scene::Md2Keyframes& md2, std::size_t keys) {
    AnimationView v;
    v.kind = AnimationView::Kind::md2;
    v.frame = md2.frame;
    v.frames_per_key = md2.display_fps / md2.source_fps;
    v.display_fps = md2.display_fps;
    v.animation = md2.animation;
    v.count = keys;
    if (keys > 0) {
        const scene::FrameChoice c = scene::choose_md2_frame(spec, md2, keys);
        v.key = c.from;
        v.next = c.to;
        v.t = c.t;
        v.last_frame = last_key_frame(keys, md2.source_fps, md2.display_fps, md2.end);
    }
    return v;
}

/// Frames count from 0 to the animation's end as the scene library checks them (scene::Timeline);
/// the rest pose has frame 0 only.
AnimationView gltf_view(const scene::GltfScene& gltf, const AnimationLength& length) {
    AnimationView v;
    v.kind = AnimationView::Kind::gltf;
    v.display_fps = gltf.display_fps;
    v.seconds = scene::gltf_seconds(gltf);
    v.frame = gltf.time ? scene::Timeline::gltf(0.0, gltf.display_fps).frame_at(*gltf.time) : gltf.frame;
    v.animation = gltf.animation;
    if (gltf.animation.empty()) {
        v.last_frame = 0;
    } else if (length.gltf_known) {
        v.last_frame = std::min<std::int64_t>(scene::Timeline::gltf(length.gltf_end, gltf.display_fps).last_frame(), 1000000000);
    }
    return v;
}

}  // namespace

std::optional<AnimationView> animation_view(const scene::SceneSpec& spec, const AnimationLength& length) {
    if (const auto* keys = std::get_if<scene::Keyframes>(&spec.source)) return keyframes_view(*keys);
    if (const auto* md2 = std::get_if<scene::Md2Keyframes>(&spec.source)) return md2_view(spec, *md2, length.md2_keys);
    if (const auto* gltf = std::get_if<scene::GltfScene>(&spec.source)) return gltf_view(*gltf, length);
    return std::nullopt;
}

void set_display_frame(scene::SceneSpec& spec, std::int64_t frame, const AnimationLength& length) {
    frame = std::clamp<std::int64_t>(frame, -1000000000, 1000000000);
    if (auto* keys = std::get_if<scene::Keyframes>(&spec.source)) keys->frame = frame;
    if (auto* md2 = std::get_if<scene::Md2Keyframes>(&spec.source)) md2->frame = frame;
    if (auto* gltf = std::get_if<scene::GltfScene>(&spec.source)) {
        // Before 0 or past the end is an error of the scene library: the viewer stays inside.
        const std::int64_t last = gltf_view(*gltf, length).last_frame;
        gltf->frame = std::clamp<std::int64_t>(frame, 0, last >= 0 ? last : 1000000000);
        gltf->time.reset();
    }
}

bool is_model_file(const std::filesystem::path& file) { return scene::is_keyframe_model(file) || is_gltf(file); }

std::string pick_first_animation(scene::SceneSpec& spec) {
    auto* gltf = std::get_if<scene::GltfScene>(&spec.source);
    if (gltf == nullptr || !gltf->animation.empty()) return {};
    loaders::GltfOptions options;
    options.limits = spec.limits;
    options.asset_root = spec.asset_root;
    const loaders::GltfResult read = loaders::read_gltf(gltf->path, options);
    if (!read.ok() || read.model.animations.empty()) return {};  // the load says what is wrong
    const std::string& name = read.model.animations.front().name;
    gltf->animation = name.empty() ? "#0" : name;
    return "playing the file's first animation, " + (name.empty() ? gltf->animation : "'" + name + "'") +
           " (--animation picks another)";
}

std::vector<std::filesystem::path> source_files(const scene::SceneSpec& spec) {
    if (const auto* keys = std::get_if<scene::Keyframes>(&spec.source)) return keys->meshes;
    return scene::choose_frame(spec).keys;
}

}  // namespace mmm::view

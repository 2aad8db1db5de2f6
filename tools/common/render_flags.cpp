// The render flags (render_flags.hpp): registered on a CLI11 app, then applied over a spec.
#include "render_flags.hpp"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <system_error>
#include <utility>
#include <variant>

#include <glm/vec4.hpp>

#include "arguments.hpp"
#include "exit_codes.hpp"
#include "flag_values.hpp"
#include "memory_limit.hpp"
#include "messages.hpp"
#include "mmm/scene/names.hpp"
#include "mmm/scene/scene.hpp"

namespace mmm::cli {

void add_force_flag(CLI::App& app, bool& force) {
    app.add_flag("--force", force, "replace an output file even if it is read-only");
}

namespace {

/// "nearest, bilinear (default), trilinear": the help's list of names, from the scene format's
/// table, so the help never lists a name the flag would refuse.
template <typename Enum>
std::string names_marking_default(Enum default_value) {
    std::string list;
    for (const scene::EnumName<Enum>& entry : scene::Names<Enum>::table) {
        list += (list.empty() ? "" : ", ") + std::string(entry.name);
        if (entry.value == default_value) list += " (default)";
    }
    return list;
}

}  // namespace

void RenderFlags::add_to(CLI::App& app, bool with_t, bool with_scene) {
    if (with_scene) app.add_option("--scene", scene_path, "scene file (JSON, see scene/SCENE.md); flags override its keys");
    if (with_t) app.add_option("--t", t_, "morph factor: 0 = A, 1 = B (default 0)");
    if (with_t && with_scene) {
        app.add_option("--frame", frame_, "display frame of the --scene's keyframes (or of A.md2, A.gltf)");
        app.add_option("--animation", animation_,
                       "A.md2: the animation played (default: every frame); A.gltf: its name or index (default: the rest pose)");
        app.add_option("--palette", palette_, k_palette_help);
        app.add_option("--time", time_, "A.gltf: seconds into the --animation (instead of --frame)");
        add_switch(app, file_camera_, "--file-camera,!--no-file-camera", "A.gltf: look through the file's camera (default off)");
    }
    app.add_option("--blend", blend_, "texture dissolve: 0 = texture0, 1 = texture1 (default: follows t)");
    app.add_option("--size", size_, "image size WxH (default 512x512)");
    app.add_option("--eye", eye_, "camera position x,y,z (default: frame A's bounding sphere)");
    app.add_option("--target", target_, "point looked at x,y,z (default: the bounding sphere's centre)");
    app.add_option("--up", up_, "up vector x,y,z (default 0,1,0)");
    app.add_option("--frame-from", frame_from_, "without --eye: direction to look from (default 0,0,1)");
    app.add_option("--fovy", fovy_, "vertical field of view in degrees (default 45)");
    app.add_option("--near", near_, "near plane distance");
    app.add_option("--far", far_, "far plane distance");
    app.add_option("--light", lights_, "white directional light towards x,y,z, world space (repeatable)")
        ->allow_extra_args(false);
    app.add_option("--texture0", texture0_, "texture for unit 0 (default: A's map_Kd)");
    app.add_option("--texture1", texture1_, "texture for unit 1 (default: B's map_Kd)");
    app.add_option("--filter", filter_, "texture filter: " + names_marking_default(raster::Sampler{}.filter));
    app.add_option("--wrap", wrap_, "texture wrap: " + names_marking_default(raster::Sampler{}.wrap_s));
    app.add_option("--background", background_, "background r,g,b[,a], 0..1 (default 0,0,0,1)");
    app.add_option("--threads", threads_, "threads, 0 = all cores (the pixels never depend on it)");
    app.add_option("--debug-view", debug_view_, scene::name_list<raster::DebugView>());
    app.add_option("--pixel-type", pixel_type_,
                   scene::name_list<core::PixelType>(" or ") + " (default: float for EXR, else uint8)");
    add_force_flag(app, force);
    app.add_option("--max-memory", max_memory,
                   "cap the address space of the run (RLIMIT_AS), e.g. 4G; beyond it: an error, exit 1 (default: no cap)");
    app.add_option("--max-file-bytes", max_file_bytes_,
                   "largest OBJ file read, e.g. 8G (default 2G); a larger one: an error, exit 1");
    app.add_option("--asset-root", asset_root_, k_asset_root_help);
    app.add_option("--max-texture-pixels", max_texture_pixels_,
                   "largest texture, width x height (default 67108864 = 8192 x 8192); a larger one: an error, exit 1");
    add_switch(app, depth_, "--depth,!--no-depth", "also write depth as a Z channel (default: EXR only)");
    app.add_option("--png-compression", png_compression_, k_png_compression_help);
    add_switch(app, cull_, "--cull,!--no-cull", "cull back faces (default off)");
    add_switch(app, material_sides_, "--material-sides,!--no-material-sides",
               "follow each glTF material's doubleSided: cull single-sided back faces, light double-sided ones two-sided (default off)");
    add_switch(app, two_sided_, "--two-sided,!--no-two-sided", "two-sided lighting (GL_LIGHT_MODEL_TWO_SIDE, default off)");
    add_switch(app, local_viewer_, "--local-viewer,!--no-local-viewer", "GL_LIGHT_MODEL_LOCAL_VIEWER (default off)");
    add_switch(app, separate_specular_, "--separate-specular,!--no-separate-specular",
               "GL_SEPARATE_SPECULAR_COLOR; --no-: GL_SINGLE_COLOR (the default)");
    add_switch(app, color_material_, "--color-material,!--no-color-material",
               "vertex colors replace ambient and diffuse (default off)");
    add_switch(app, lighting_, "--lighting,!--no-lighting", "lighting (default on); --no-: vertex colors (or white) unlit");
    add_switch(app, morph_texcoords_, "--morph-texcoords,!--no-morph-texcoords",
               "morph texcoords (default on); --no-: keep A's (pure texture dissolve)");
}

void RenderFlags::add_display_fps_to(CLI::App& app) {
    app.add_option("--display-fps", display_fps_, "A.gltf: the rate --frame counts at (default 60)");
}

void RenderFlags::add_switch(CLI::App& app, Switch& s, const std::string& names, const std::string& help) {
    // CLI11 sets a bool flag to false for the "!" name; with both given the last one wins.
    s.option = app.add_flag(names, s.on, help)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void RenderFlags::apply_limits(core::Limits& limits) const {
    std::uint64_t value = 0;
    std::string error;
    if (!max_file_bytes_.empty()) {
        if (!parse_memory_size(max_file_bytes_, value, error)) throw UsageError{"--max-file-bytes: " + error};
        limits.max_file_bytes = value;
    }
    if (!max_texture_pixels_.empty()) {
        const char* end = max_texture_pixels_.data() + max_texture_pixels_.size();
        const auto [p, ec] = std::from_chars(max_texture_pixels_.data(), end, value);
        if (ec != std::errc() || p != end || value == 0 || value > (std::uint64_t{1} << 40))
            throw UsageError{"--max-texture-pixels: expected a pixel count 1..2^40, got '" + max_texture_pixels_ + "'"};
        limits.max_texture_pixels = value;
    }
}

/// The glTF flags: --t has no meaning (the animation moves the model), --frame and --time pick
/// the moment (one or the other).
void RenderFlags::apply_gltf(scene::GltfScene& gltf) const {
    if (!t_.empty()) throw UsageError{"--t: a glTF model plays its animation; pick the moment with --frame or --time"};
    if (!frame_.empty() && !time_.empty()) throw UsageError{"--time: give either --frame or --time, not both"};
    if (!animation_.empty()) gltf.animation = animation_;
    if (!frame_.empty()) {
        gltf.frame = int_flag("--frame", frame_, 0, 1000000000);
        gltf.time.reset();
    }
    if (!time_.empty()) gltf.time = float_flag("--time", time_, 0.0f, 1e6f);
    if (!display_fps_.empty()) gltf.display_fps = float_flag("--display-fps", display_fps_, 0.001f, 10000.0f);
    if (file_camera_.given()) gltf.use_camera = file_camera_.on;
}

void RenderFlags::apply(scene::SceneSpec& spec) const {
    // The order is the order the checks report in: the first bad flag of this list is named.
    apply_limits(spec.limits);
    if (!asset_root_.empty()) spec.asset_root = asset_root_;
    apply_source(spec.source);
    if (!blend_.empty()) spec.blend = float_flag("--blend", blend_, 0.0f, 1.0f);
    if (!size_.empty()) {
        std::string error;
        if (!parse_size(size_, spec.width, spec.height, error)) throw UsageError{"--size: " + error};
    }
    apply_camera(spec.camera);
    apply_lights(spec.lights);
    apply_textures(spec);
    if (!background_.empty()) {
        glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
        std::string error;
        if (!parse_floats(background_, 4, &c.x, error) && !parse_floats(background_, 3, &c.x, error)) {
            throw UsageError{"--background: expected r,g,b or r,g,b,a, got '" + background_ + "'"};
        }
        spec.background = c;
    }
    if (!threads_.empty()) spec.threads = int_flag("--threads", threads_, 0, 1024);
    if (!debug_view_.empty()) spec.debug_view = enum_flag<raster::DebugView>("--debug-view", debug_view_);
    apply_output(spec.output);
    apply_switches(spec);
    check_camera(spec.camera);
}

void RenderFlags::apply_source(scene::AnimationSource& source) const {
    scene::Keyframes* keyframes = std::get_if<scene::Keyframes>(&source);
    scene::Md2Keyframes* md2 = std::get_if<scene::Md2Keyframes>(&source);
    scene::GltfScene* gltf = std::get_if<scene::GltfScene>(&source);
    if ((keyframes || md2) && !t_.empty()) throw UsageError{"--t: the scene has keyframes; pick the frame with --frame"};
    if (!keyframes && !md2 && !gltf && !frame_.empty())
        throw UsageError{"--frame: needs keyframes (a --scene with keyframes), an MD2 or a glTF model"};
    if (!md2 && !gltf && !animation_.empty())
        throw UsageError{"--animation: needs an MD2 or glTF model (A.md2, A.gltf, A.glb, or md2 or gltf in --scene)"};
    if (gltf) {
        apply_gltf(*gltf);
    } else {
        if (!time_.empty()) throw UsageError{"--time: needs a glTF model (A.gltf, A.glb, or gltf in --scene)"};
        if (!display_fps_.empty()) throw UsageError{"--display-fps: needs a glTF model (A.gltf, A.glb, or gltf in --scene)"};
        if (file_camera_.given()) throw UsageError{"--file-camera: needs a glTF model (A.gltf, A.glb, or gltf in --scene)"};
    }
    if (!t_.empty()) scene::set_t(source, float_flag("--t", t_, -1e6f, 1e6f));
    if (!frame_.empty()) {
        const int frame = int_flag("--frame", frame_, -1000000000, 1000000000);
        if (keyframes) keyframes->frame = frame;
        if (md2) md2->frame = frame;
    }
    if (!animation_.empty() && md2) md2->animation = animation_;
    if (!palette_.empty()) {
        if (!md2 || !scene::is_mdl_model(md2->path))
            throw UsageError{"--palette: needs a Quake I MDL model (A.mdl, or an .mdl md2 file in --scene)"};
        md2->palette = palette_;
    }
}

void RenderFlags::apply_camera(scene::CameraSpec& camera) const {
    if (!eye_.empty()) camera.eye = vec3_flag("--eye", eye_);
    if (!target_.empty()) camera.target = vec3_flag("--target", target_);
    if (!up_.empty()) camera.up = vec3_flag("--up", up_);
    if (!frame_from_.empty()) camera.frame_from = vec3_flag("--frame-from", frame_from_);
    if (!fovy_.empty()) camera.fovy_degrees = float_flag("--fovy", fovy_, 0.001f, 179.0f);
    if (!near_.empty()) camera.z_near = float_flag("--near", near_, 1e-30f, 1e30f);
    if (!far_.empty()) camera.z_far = float_flag("--far", far_, 1e-30f, 1e30f);
    if (camera.z_near && camera.z_far && !(*camera.z_near < *camera.z_far)) {
        throw UsageError{"--far must be greater than --near"};
    }
}

void RenderFlags::apply_lights(std::vector<raster::Light>& lights) const {
    if (lights_.empty()) return;
    lights.clear();
    for (const std::string& text : lights_) {
        raster::Light light;  // white; w = 0: a direction towards the light, world space
        light.position = glm::vec4(vec3_flag("--light", text), 0.0f);
        if (glm::vec3(light.position) == glm::vec3(0.0f)) {
            throw UsageError{"--light " + text + " is the zero vector (the direction towards the light)"};
        }
        light.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        light.diffuse = light.specular = glm::vec4(1.0f);
        lights.push_back(light);
    }
}

/// --filter and --wrap set both units (and --wrap both axes): the scene file can say more.
void RenderFlags::apply_textures(scene::SceneSpec& spec) const {
    if (!texture0_.empty()) spec.texture0.path = texture0_;
    if (!texture1_.empty()) spec.texture1.path = texture1_;
    if (!filter_.empty()) {
        spec.texture0.sampler.filter = spec.texture1.sampler.filter = enum_flag<raster::Filter>("--filter", filter_);
        spec.texture0.filter_given = spec.texture1.filter_given = true;
    }
    if (!wrap_.empty()) {
        const raster::Wrap wrap = enum_flag<raster::Wrap>("--wrap", wrap_);
        spec.texture0.sampler.wrap_s = spec.texture0.sampler.wrap_t = wrap;
        spec.texture1.sampler.wrap_s = spec.texture1.sampler.wrap_t = wrap;
        spec.texture0.wrap_given = spec.texture1.wrap_given = true;
    }
}

void RenderFlags::apply_output(scene::OutputSpec& output) const {
    if (!pixel_type_.empty()) output.pixel_type = enum_flag<core::PixelType>("--pixel-type", pixel_type_);
    if (depth_.given()) output.depth = depth_.on;
    output.force = force;
    if (!png_compression_.empty()) output.png_compression = int_flag("--png-compression", png_compression_, 0, 9);
}

void RenderFlags::apply_switches(scene::SceneSpec& spec) const {
    if (cull_.given()) spec.cull_back_faces = cull_.on;
    if (material_sides_.given()) spec.material_sides = material_sides_.on;
    if (two_sided_.given()) spec.two_sided = two_sided_.on;
    if (local_viewer_.given()) spec.local_viewer = local_viewer_.on;
    if (separate_specular_.given()) {
        spec.color_control = separate_specular_.on ? raster::ColorControl::separate_specular : raster::ColorControl::single_color;
    }
    if (color_material_.given()) spec.color_material = color_material_.on;
    if (lighting_.given()) spec.lighting = lighting_.on;
    if (morph_texcoords_.given()) spec.morph_texcoords = morph_texcoords_.on;
}

namespace {

std::string vec3_text(glm::vec3 v) {
    char text[96];
    std::snprintf(text, sizeof text, "%g,%g,%g", static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z));
    return text;
}

/// How a message names a camera vector: the flag and the text given, else the scene key (with
/// a --scene) or the default.
std::string named(const std::string& flag, const std::string& given, const char* key, glm::vec3 value, bool scene) {
    if (!given.empty()) return flag + " " + given;
    return (scene ? std::string("camera.") + key : "the default " + flag) + " " + vec3_text(value);
}

}  // namespace

void RenderFlags::check_camera(const scene::CameraSpec& camera) const {
    // Only combinations a flag took part in: the scene reader checked the file's own.
    const std::string up = named("--up", up_, "up", camera.up, !scene_path.empty());
    if (!up_.empty() && camera.up == glm::vec3(0.0f)) throw UsageError{up + " is the zero vector"};
    if (!frame_from_.empty() && camera.frame_from == glm::vec3(0.0f)) {
        throw UsageError{"--frame-from " + frame_from_ + " is the zero vector"};
    }
    glm::vec3 view(0.0f);
    std::string from;
    bool flag_involved = !up_.empty();
    if (camera.eye && camera.target) {
        const std::string eye = named("--eye", eye_, "eye", *camera.eye, !scene_path.empty());
        const std::string target = named("--target", target_, "target", *camera.target, !scene_path.empty());
        flag_involved = flag_involved || !eye_.empty() || !target_.empty();
        if (*camera.eye == *camera.target && (!eye_.empty() || !target_.empty())) {
            throw UsageError{eye + " equals " + target + ": the camera has no view direction"};
        }
        view = *camera.target - *camera.eye;
        from = eye + " → " + target;
    } else if (!camera.eye) {
        flag_involved = flag_involved || !frame_from_.empty();
        view = -camera.frame_from;
        from = "from " + named("--frame-from", frame_from_, "frame_from", camera.frame_from, !scene_path.empty());
    } else {
        return;  // the target is the mesh's centre: load_assets checks once it is known
    }
    if (flag_involved && view != glm::vec3(0.0f) && scene::vectors_parallel(camera.up, view)) {
        if (up_.empty()) {
            throw UsageError{"the up vector " + vec3_text(camera.up) + " is parallel to the view direction (" + from +
                             "); give --up"};
        }
        throw UsageError{up + " is parallel to the view direction (" + from + ")"};
    }
}

int apply_max_memory(const CLI::App& app, const RenderFlags& flags) {
    if (flags.max_memory.empty()) return -1;
    std::uint64_t bytes = 0;
    std::string error;
    if (!parse_memory_size(flags.max_memory, bytes, error) || !apply_memory_limit(bytes, error)) {
        return usage_error(app, "--max-memory: " + error);
    }
    return -1;
}

bool build_spec(const CLI::App& app, const RenderFlags& flags, scene::SceneSpec& spec, int& exit_code) {
    if (const int code = apply_max_memory(app, flags); code >= 0) {
        exit_code = code;
        return false;
    }
    if (!flags.scene_path.empty()) {
        scene::SceneSpecResult scene = scene::load_scene_json(flags.scene_path, spec);
        print_diagnostics(scene.diagnostics);
        if (!scene.ok()) {
            exit_code = k_exit_failed;
            return false;
        }
        spec = std::move(scene.spec);
    }
    try {
        flags.apply(spec);
    } catch (const UsageError& e) {
        exit_code = usage_error(app, e.message);
        return false;
    }
    return true;
}

}  // namespace mmm::cli

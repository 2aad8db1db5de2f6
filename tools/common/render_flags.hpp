#pragma once
// The flags of a render, shared by `mmm render`, `mmm sequence`, `mmm demo` and mmm-view: each
// one a SceneSpec field (scene/SCENE.md names the key it overrides), parsed into the spec over
// a --scene file. Throws nothing but UsageError, prints only through build_spec.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mmm/core/limits.hpp"
#include "mmm/scene/spec.hpp"

namespace mmm::cli {

/// The help of every --asset-root flag.
inline constexpr const char* k_asset_root_help =
    "folder the models' references (mtllib, texture maps, glTF buffers and images, MD2 skins) may lie in "
    "(default: each model's own folder; loaders/README.md, \"Paths\")";

/// The help of every --palette flag.
inline constexpr const char* k_palette_help =
    "A.mdl: Quake's palette for its skins (palette.lmp, 768 bytes, or an image of 256 pixels; default: none, untextured)";

/// The help of every --png-compression flag.
inline constexpr const char* k_png_compression_help =
    "PNG zlib level 0 (fastest) .. 9 (smallest); same pixels at every level (default: a fast level)";

/// Adds --force (replace a read-only output file) to a command that writes files.
void add_force_flag(CLI::App& app, bool& force);

/// The flags shared by `render`, `sequence`, `demo` and the viewer: every SceneSpec field.
/// Registered on an app; after parsing, apply() writes the given ones (and only those) over a
/// spec, which is how flags override a --scene file.
class RenderFlags {
public:
    void add_to(CLI::App& app, bool with_t = true, bool with_scene = true);
    /// --display-fps for a glTF model's --frame: only `mmm render` (the viewer and `mmm sequence`
    /// have their own --display-fps, for keyframes).
    void add_display_fps_to(CLI::App& app);
    /// Throws UsageError for a malformed value.
    void apply(scene::SceneSpec& spec) const;
    std::string scene_path;  ///< --scene
    bool force = false;      ///< --force (also applied to the spec's output)
    std::string max_memory;  ///< --max-memory, applied by build_spec

private:
    /// --t, --frame, --animation and the glTF flags over the source, each refused where the
    /// source has no such thing.
    void apply_source(scene::AnimationSource& source) const;
    /// --animation, --frame, --time, --display-fps and --file-camera over a glTF source.
    void apply_gltf(scene::GltfScene& gltf) const;
    void apply_camera(scene::CameraSpec& camera) const;
    void apply_lights(std::vector<raster::Light>& lights) const;
    void apply_textures(scene::SceneSpec& spec) const;
    void apply_output(scene::OutputSpec& output) const;
    /// The boolean flags and their --no- forms.
    void apply_switches(scene::SceneSpec& spec) const;
    /// Throws UsageError for a camera a flag made degenerate (zero or parallel up vector, eye on
    /// the target, zero --frame-from), naming the flags.
    void check_camera(const scene::CameraSpec& camera) const;
    /// --max-file-bytes and --max-texture-pixels over `limits`; throws UsageError when malformed.
    void apply_limits(core::Limits& limits) const;
    std::string t_, frame_, animation_, palette_, time_, display_fps_, size_, eye_, target_, up_, fovy_, near_, far_, frame_from_;
    std::string max_file_bytes_, max_texture_pixels_, asset_root_;
    std::vector<std::string> lights_;
    std::string texture0_, texture1_, blend_, background_, threads_, filter_, wrap_, debug_view_, pixel_type_,
        png_compression_;
    /// A boolean flag and its negation ("--cull,!--no-cull"): when either is given, `on` says
    /// which came last, and it overrides the scene key in both directions.
    struct Switch {
        bool on = false;
        CLI::Option* option = nullptr;
        bool given() const { return option != nullptr && option->count() > 0; }
    };
    Switch cull_, material_sides_, two_sided_, local_viewer_, separate_specular_, color_material_, lighting_, morph_texcoords_, depth_,
        file_camera_;
    static void add_switch(CLI::App& app, Switch& s, const std::string& names, const std::string& help);
};

/// Applies --max-memory (apply_memory_limit). Returns -1 to go on, else the exit code after a
/// usage error. build_spec calls it first.
int apply_max_memory(const CLI::App& app, const RenderFlags& flags);

/// Builds the spec of a render: `spec` as given (the command's defaults), then --scene (if
/// given), then the flags. Returns false after printing the problems (exit code in
/// `exit_code`: 1 for a bad scene file, 2 for a bad flag).
bool build_spec(const CLI::App& app, const RenderFlags& flags, scene::SceneSpec& spec, int& exit_code);

}  // namespace mmm::cli

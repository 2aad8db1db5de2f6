// `mmm view`: the morph in a window, with the arguments of `mmm render` (view_window.hpp).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "exit_codes.hpp"
#include "flag_values.hpp"
#include "messages.hpp"
#include "render_flags.hpp"
#include "view_animation.hpp"
#include "view_command.hpp"
#include "view_state.hpp"
#include "view_window.hpp"

namespace mmm::view {

namespace {

/// False when there is no display to open a window on (neither DISPLAY nor WAYLAND_DISPLAY).
bool display_available() {
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
        const char* value = std::getenv(name);
        if (value != nullptr && *value != '\0') return true;
    }
    return false;
}

}  // namespace

int run_viewer(int argc, char** argv) {
    CLI::App app{"Show A.obj morphing towards B.obj (or keyframes, or a --scene) in a window: a slider for t,\n"
                 "the camera on the mouse, the render switches as widgets, the loaders' messages in a panel.\n"
                 "S saves the frame as PNG and a scene file that `mmm render --scene` draws the same.\n"
                 "I turns on inspect mode: a click on the picture traces that pixel (as mmm trace does) and\n"
                 "shows the trace beside the picture, its triangle outlined on it.",
                 "mmm view"};
    std::vector<std::string> meshes;
    std::string source_fps, display_fps, script_path;
    bool loop = false;
    WindowOptions options;
    cli::RenderFlags flags;
    app.add_option("meshes", meshes, "A.obj [B.obj], or keyframe meshes K0.obj K1.obj ... (may come from --scene)");
    app.add_option("--source-fps", source_fps, "keyframes (or A.md2): the rate the keys were authored at (e.g. 10)");
    app.add_option("--display-fps", display_fps, "keyframes (or A.md2, A.gltf): the rate frames are shown at (e.g. 60)");
    app.add_flag("--loop", loop, "keyframes (or A.md2): wrap from the last key back to the first (default: clamp)");
    app.add_option("--save-as", options.save_as, "S writes SAVE_AS-0001.png and SAVE_AS-0001.json, then -0002, ... (default mmm-view)");
    app.add_option("--script", script_path, "commands to run as if typed (see docs/viewer.md, Scripts)");
    flags.add_to(app);
    if (const int code = cli::parse_arguments(app, argc, argv); code >= 0) return code;

    scene::SceneSpec spec;
    // One MD2 or glTF model plays its own frames: its source is set before the scene and the
    // flags, as mmm render sets it, so --frame and --animation apply to it.
    const bool model = meshes.size() == 1 && is_model_file(meshes[0]);
    if (model) {
        drop_mesh(spec, meshes[0]);
        meshes.clear();
    }
    int exit_code = cli::k_exit_ok;
    if (!cli::build_spec(app, flags, spec, exit_code)) return exit_code;
    try {
        if (app.count("--t") > 0 && (!source_fps.empty() || !display_fps.empty())) {
            throw cli::UsageError{"--t: keyframes are shown frame by frame (step them in the window, or `set frame N`)"};
        }
        set_command_line_meshes(spec, meshes, source_fps, display_fps, loop);
    } catch (const cli::UsageError& e) {
        return cli::usage_error(app, e.message);
    }
    if (const std::string missing = missing_mesh(spec); !missing.empty()) return cli::usage_error(app, missing);
    Script script;
    if (!script_path.empty()) {
        // The lights drawn are the spec's, or GL_LIGHT0 alone when it has none (scene::fill_lights).
        const ScriptContext context{std::max<std::size_t>(spec.lights.size(), 1), spec.width, spec.height};
        script = read_script(script_path, context);
        for (const std::string& e : script.errors) std::fprintf(stderr, "%s\n", e.c_str());
        // A bad script is bad input, as a bad scene file is: exit 1 (2 is for the command line).
        if (!script.errors.empty()) return cli::k_exit_failed;
    }
    // Checked before SDL is started: SDL's own message for this is about its video drivers.
    if (!display_available()) {
        cli::print_error("mmm view", core::DiagCode::viewer_unavailable, "no display (set DISPLAY, or use mmm render)");
        return cli::k_exit_failed;
    }
    ViewState state;
    state.spec = spec;
    if (model) state.animation_note = pick_first_animation(state.spec);
    return run_window(state, script, options);
}

}  // namespace mmm::view

#pragma once
// What `mmm view` shows, as one plain struct the UI and the --script edit through the same
// functions, and the script reader. Nothing here opens a window; view_window.cpp does.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mmm/core/diagnostics.hpp"
#include "mmm/raster/raster.hpp"
#include "mmm/scene/spec.hpp"
#include "view_animation.hpp"

namespace mmm::view {

/// A pixel of the picture: column, and row with 0 at the top (as `mmm trace --pixel X,Y`).
struct PixelPin {
    int x = 0, y = 0;
    bool operator==(const PixelPin&) const = default;
};

/// The viewer's whole state. `spec` is what mmm draws, except for the camera and the lights,
/// which live in `camera` and `lights` (load_assets gives their first values).
struct ViewState {
    scene::SceneSpec spec;
    raster::Camera camera;
    bool camera_moved = false;       ///< false: the camera is the scene's (re-framed on resize)
    std::vector<raster::Light> lights;
    std::vector<bool> light_on;       ///< one per light
    bool lights_known = false;        ///< lights filled from the first load
    /// An MD2's frame count, a glTF animation's length: filled by each load (ViewSession).
    AnimationLength length;
    std::string animation_note;       ///< the panel's line on the animation chosen, when not given
    bool playing = false;             ///< display frames advance at display_fps; a morph sweeps t
    /// Inspect mode (the I key): a click on the picture pins the pixel under it, whose trace the
    /// panel shows, kept in step with the frame shown (view_inspect.hpp).
    bool inspecting = false;
    std::optional<PixelPin> pinned;   ///< only while inspecting
    bool quit = false;
    bool save_requested = false;      ///< the S key: write the frame and its scene
    bool dirty = true;                ///< something drawn changed since the last frame
};

// ---- changes (each sets `dirty` when it changes what is drawn) -------------------------------

void set_t(ViewState& s, float t);
/// nullopt: the blend follows t.
void set_blend(ViewState& s, std::optional<float> blend);
/// Keyframes, an MD2 or a glTF animation: shows display frame `frame` (set_display_frame). No
/// effect without display frames.
void set_frame(ViewState& s, std::int64_t frame);
/// Display frames: `delta` frames on; a morph: t by delta / 100.
void step(ViewState& s, int delta);
void set_debug_view(ViewState& s, raster::DebugView view);
void set_filter(ViewState& s, raster::Filter filter);
void set_wrap(ViewState& s, raster::Wrap wrap);
void set_cull(ViewState& s, bool on);
void set_two_sided(ViewState& s, bool on);
/// Follow each material's sidedness (glTF doubleSided): SceneSpec::material_sides.
void set_material_sides(ViewState& s, bool on);
void set_separate_specular(ViewState& s, bool on);
void set_lighting(ViewState& s, bool on);
/// Light `index` (0-based) on or off; false when there is no such light.
bool set_light(ViewState& s, std::size_t index, bool on);
/// Framebuffer size (the window's image area), each side clamped to 16..8192.
void set_size(ViewState& s, int width, int height);
/// Inspect mode on or off; off forgets the pinned pixel.
void set_inspecting(ViewState& s, bool on);
/// Pins `pixel` (inspect mode on), as a click on it does. Draws nothing anew: the trace is of
/// the frame shown.
void pin_pixel(ViewState& s, PixelPin pixel);

/// Turns the eye about the target: `yaw` degrees about the up vector, `pitch` degrees about
/// the camera's right axis (kept 1 degree short of the poles, so up never meets the view).
void orbit(ViewState& s, float yaw, float pitch);
/// Moves eye and target across the view: dx, dy in units of the distance to the target.
void pan(ViewState& s, float dx, float dy);
/// Distance to the target times `factor` (> 0; < 1 comes closer).
void zoom(ViewState& s, float factor);

/// What a key does, by SDL's key name: "S" save, "Space" play/pause, "Left"/"Right" step,
/// "I" inspect mode on/off, "Q"/"Escape" quit. False for a key with no action.
bool press_key(ViewState& s, const std::string& key);
/// True for the keys press_key has an action for.
bool has_key_action(const std::string& key);
/// A file dropped onto the window: view_animation.hpp's drop_mesh, framed anew.
void drop_file(ViewState& s, const std::filesystem::path& file);

/// The lights drawn: the ones switched on, or one black light when every one is off (the scene
/// file's reader, like GL_LIGHT0, turns an empty list into a white light).
std::vector<raster::Light> drawn_lights(const ViewState& s);

/// The spec of the picture on screen, the one a saved scene file holds: `spec` with the
/// camera written out (eye, target, up, fovy, near, far) and the drawn lights.
scene::SceneSpec shown_spec(const ViewState& s);

// ---- the --script ---------------------------------------------------------------------------

/// One line of a script, checked when read.
struct ScriptCommand {
    int line = 0;
    std::vector<std::string> words;  ///< words[0] is the command; quotes removed
    std::vector<int> columns;        ///< the 1-based byte column where each word starts
};

struct Script {
    std::filesystem::path file;  ///< the script, as given: its messages name it
    std::vector<ScriptCommand> commands;
    std::vector<std::string> errors;  ///< "FILE:LINE:COL: error: ... [code]" lines
};

/// What a script is checked against when read, before the window opens.
struct ScriptContext {
    std::size_t lights = 1;  ///< the scene's lights: `set light I` takes I in 0 .. lights-1
    /// The picture's size when the window opens: `inspect X Y` takes a pixel inside it, or inside
    /// the size of the `set size` before it.
    int width = 0, height = 0;
};

/// Reads a script: one command a line, `#` starts a comment outside quotes, a word in double
/// quotes may hold spaces and `#` (`\"` and `\\` inside stand for `"` and `\`). Unknown
/// commands, wrong arguments (a key with no action, a light the scene does not have) and files
/// that cannot be written (`ready`, `dump-messages`: a missing folder, a directory, a read-only
/// file) or waited for (`wait-file` in a missing folder), and pixels outside the picture
/// (`inspect X Y`) are errors naming the place, with the code invalid-script or
/// output-unwritable (nothing runs when there is one). The commands:
///   set t X | set blend X|follow | set frame N | set filter F | set wrap W
///   set cull|two-sided|separate-specular|lighting on|off | set light I on|off | set size WxH
///   debug VIEW | orbit YAW PITCH | pan DX DY | zoom F | play | pause | step N | key NAME
///   drop FILE | wait-frames N | ready FILE | wait-file FILE | dump-messages FILE | bench N | quit
///   inspect X Y [FILE] | inspect off | dump-trace FILE
Script read_script(const std::filesystem::path& path, ScriptContext context = {});

/// "inspect X Y: outside the WxH picture" when `pixel` is not one of a width x height picture's,
/// else "".
std::string pixel_outside(PixelPin pixel, int width, int height);

/// "SCRIPT:LINE:COL: error: MESSAGE [code]" for the word `word` of `command`.
std::string script_error(const Script& script, const ScriptCommand& command, std::size_t word,
                         core::DiagCode code, const std::string& message);

/// Applies a state command (everything but the wait/ready/dump/bench commands, which the
/// window runs; of `inspect X Y FILE`, the pin). Returns false for one it does not handle.
bool apply_command(ViewState& s, const ScriptCommand& c);

}  // namespace mmm::view

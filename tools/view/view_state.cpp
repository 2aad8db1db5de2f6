// The viewer's state changes and the --script reader (view_state.hpp).
#include "view_state.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "flag_values.hpp"
#include "mmm/core/output.hpp"
#include "mmm/scene/names.hpp"
#include "view_animation.hpp"

namespace mmm::view {

namespace {

template <typename T>
void change(ViewState& s, T& field, const T& value) {
    if (field == value) return;
    field = value;
    s.dirty = true;
}

}  // namespace

void set_t(ViewState& s, float t) {
    if (has_keyframes(s.spec) || morph_t(s.spec) == t) return;
    set_morph_t(s.spec, t);
    s.dirty = true;
}

void set_blend(ViewState& s, std::optional<float> blend) { change(s, s.spec.blend, blend); }

void set_frame(ViewState& s, std::int64_t frame) {
    const auto v = animation_view(s.spec, s.length);
    if (!v) return;
    set_display_frame(s.spec, frame, s.length);
    const auto shown = animation_view(s.spec, s.length);
    if (shown->frame != v->frame || shown->seconds != v->seconds) s.dirty = true;
}

void step(ViewState& s, int delta) {
    if (const auto v = animation_view(s.spec, s.length)) {
        set_frame(s, v->frame + delta);
    } else {
        set_t(s, std::clamp(std::round((morph_t(s.spec) + static_cast<float>(delta) / 100.0f) * 100.0f) / 100.0f,
                            0.0f, 1.0f));
    }
}

void set_debug_view(ViewState& s, raster::DebugView view) { change(s, s.spec.debug_view, view); }

void set_filter(ViewState& s, raster::Filter filter) {
    change(s, s.spec.texture0.sampler.filter, filter);
    change(s, s.spec.texture1.sampler.filter, filter);
    // Chosen here, it wins over a glTF texture's own sampler, as --filter does.
    change(s, s.spec.texture0.filter_given, true);
    change(s, s.spec.texture1.filter_given, true);
}

void set_wrap(ViewState& s, raster::Wrap wrap) {
    for (raster::Sampler* sampler : {&s.spec.texture0.sampler, &s.spec.texture1.sampler}) {
        change(s, sampler->wrap_s, wrap);
        change(s, sampler->wrap_t, wrap);
    }
    change(s, s.spec.texture0.wrap_given, true);
    change(s, s.spec.texture1.wrap_given, true);
}

void set_cull(ViewState& s, bool on) { change(s, s.spec.cull_back_faces, on); }
void set_two_sided(ViewState& s, bool on) { change(s, s.spec.two_sided, on); }
void set_material_sides(ViewState& s, bool on) { change(s, s.spec.material_sides, on); }
void set_separate_specular(ViewState& s, bool on) {
    change(s, s.spec.color_control, on ? raster::ColorControl::separate_specular : raster::ColorControl::single_color);
}
void set_lighting(ViewState& s, bool on) { change(s, s.spec.lighting, on); }

bool set_light(ViewState& s, std::size_t index, bool on) {
    if (index >= s.light_on.size()) return false;
    if (s.light_on[index] != on) {
        s.light_on[index] = on;
        s.dirty = true;
    }
    return true;
}

void set_size(ViewState& s, int width, int height) {
    change(s, s.spec.width, std::clamp(width, 16, 8192));
    change(s, s.spec.height, std::clamp(height, 16, 8192));
}

void set_inspecting(ViewState& s, bool on) {
    s.inspecting = on;
    if (!on) s.pinned.reset();
}

void pin_pixel(ViewState& s, PixelPin pixel) {
    s.inspecting = true;
    s.pinned = pixel;
}

std::string pixel_outside(PixelPin pixel, int width, int height) {
    if (pixel.x >= 0 && pixel.y >= 0 && pixel.x < width && pixel.y < height) return {};
    return "inspect " + std::to_string(pixel.x) + " " + std::to_string(pixel.y) + ": outside the " + std::to_string(width) +
           "x" + std::to_string(height) + " picture";
}

void orbit(ViewState& s, float yaw, float pitch) {
    raster::Camera& c = s.camera;
    const glm::vec3 up = glm::normalize(c.up);
    glm::vec3 offset = c.eye - c.target;
    // Yaw about up, then pitch about the right axis, stopping 1 degree short of either pole.
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(yaw), up) * glm::vec4(offset, 0.0f));
    const float length = glm::length(offset);
    const float polar = glm::degrees(std::acos(std::clamp(glm::dot(offset / length, up), -1.0f, 1.0f)));
    const float new_polar = std::clamp(polar - pitch, 1.0f, 179.0f);
    // Turning about offset × up by a positive angle brings the eye towards up.
    const glm::vec3 axis = glm::normalize(glm::cross(offset, up));
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(polar - new_polar), axis) * glm::vec4(offset, 0.0f));
    c.eye = c.target + offset;
    s.camera_moved = true;
    s.dirty = true;
}

void pan(ViewState& s, float dx, float dy) {
    raster::Camera& c = s.camera;
    const glm::vec3 view = c.target - c.eye;
    const float distance = glm::length(view);
    const glm::vec3 right = glm::normalize(glm::cross(view, c.up));
    const glm::vec3 up = glm::normalize(glm::cross(right, view));
    const glm::vec3 move = (right * dx + up * dy) * distance;
    c.eye += move;
    c.target += move;
    s.camera_moved = true;
    s.dirty = true;
}

void zoom(ViewState& s, float factor) {
    if (!(factor > 0.0f)) return;
    raster::Camera& c = s.camera;
    c.eye = c.target + (c.eye - c.target) * factor;
    // Keep the planes around the mesh: they scale with the distance.
    c.z_near *= factor;
    c.z_far *= factor;
    s.camera_moved = true;
    s.dirty = true;
}

void drop_file(ViewState& s, const std::filesystem::path& file) {
    drop_mesh(s.spec, file);
    s.length = {};
    s.animation_note = pick_first_animation(s.spec);
    s.camera_moved = false;  // a new mesh is framed by its own bounding sphere
    s.dirty = true;
}

bool press_key(ViewState& s, const std::string& key) {
    if (key == "S" || key == "s") {
        s.save_requested = true;
    } else if (key == "Space") {
        s.playing = !s.playing;
    } else if (key == "Left") {
        step(s, -1);
    } else if (key == "Right") {
        step(s, 1);
    } else if (key == "I" || key == "i") {
        set_inspecting(s, !s.inspecting);
    } else if (key == "Q" || key == "q" || key == "Escape") {
        s.quit = true;
    } else {
        return false;
    }
    return true;
}

std::vector<raster::Light> drawn_lights(const ViewState& s) {
    std::vector<raster::Light> lights;
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        if (i < s.light_on.size() && s.light_on[i]) lights.push_back(s.lights[i]);
    }
    if (lights.empty()) {
        raster::Light black;
        black.ambient = black.diffuse = black.specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        lights.push_back(black);
    }
    return lights;
}

scene::SceneSpec shown_spec(const ViewState& s) {
    scene::SceneSpec spec = s.spec;
    spec.camera.eye = s.camera.eye;
    spec.camera.target = s.camera.target;
    spec.camera.up = s.camera.up;
    spec.camera.fovy_degrees = s.camera.fovy_degrees;
    spec.camera.z_near = s.camera.z_near;
    spec.camera.z_far = s.camera.z_far;
    spec.lights = drawn_lights(s);
    return spec;
}

// ---- the script -------------------------------------------------------------------------------

namespace {

/// True when `text` names a value of Enum (mmm/scene/names.hpp, the scene file's spelling).
template <typename Enum>
bool is_name_of(const std::string& text) {
    return scene::value_of<Enum>(text).has_value();
}

/// The value a checked script word names (check_command let only names through).
template <typename Enum>
Enum named(const std::string& text) {
    return *scene::value_of<Enum>(text);
}

bool parse_float(const std::string& text, float& out) {
    std::string error;
    return cli::parse_floats(text, 1, &out, error);
}

bool parse_int(const std::string& text, long long& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size();
}

bool on_off(const std::string& text, bool& out) {
    if (text == "on") return out = true, true;
    if (text == "off") return out = false, true;
    return false;
}

/// A problem found in a command: which word is at fault, why, and its code.
struct Problem {
    std::size_t word = 0;
    std::string message;
    core::DiagCode code = core::DiagCode::invalid_script;
};

/// Why the script cannot write `file` (`ready`, `dump-messages`), "" when it can: checked now,
/// so that a harness waiting for the ready file learns at once that it never comes.
std::string unwritable(const std::string& file) { return core::check_output_target(file); }

/// Why `wait-file FILE` could never end, "" when it can: the folder it appears in must exist.
std::string never_appears(const std::string& file) {
    const std::filesystem::path folder = std::filesystem::path(file).parent_path();
    std::error_code ec;
    if (folder.empty() || std::filesystem::is_directory(folder, ec)) return {};
    return "wait-file " + file + ": the folder " + folder.string() + " does not exist";
}

/// What keeps the file of `command` (word `word`) from being written, or (wait-file) from ever
/// appearing; no message when nothing.
Problem file_problem(const std::string& command, const std::string& file, std::size_t word) {
    const bool waits = command == "wait-file";
    const std::string why = waits ? never_appears(file) : unwritable(file);
    if (why.empty()) return {};
    // check_output_target names the file only in "cannot write FILE: ..."; say which always.
    const bool named = why.find(file) != std::string::npos;
    return Problem{word, named ? why : command + " " + file + ": " + why,
                   waits ? core::DiagCode::invalid_script : core::DiagCode::output_unwritable};
}

/// `inspect off`, or `inspect X Y [FILE]` with a pixel of the picture the window will show then
/// (when its size is known) and a file that can be written.
Problem check_inspect(const std::vector<std::string>& w, const ScriptContext& context) {
    const std::size_t n = w.size() - 1;
    if (n == 1 && w[1] == "off") return {};
    long long x = 0, y = 0;
    if ((n != 2 && n != 3) || !parse_int(w[1], x) || !parse_int(w[2], y) || x < 0 || y < 0 || x > 1000000 || y > 1000000) {
        return Problem{0, "expected 'inspect X Y [FILE]' (a pixel: column, row from the top) or 'inspect off'"};
    }
    const PixelPin pixel{static_cast<int>(x), static_cast<int>(y)};
    if (context.width > 0) {
        if (std::string outside = pixel_outside(pixel, context.width, context.height); !outside.empty()) return Problem{1, outside};
    }
    return n == 3 ? file_problem("inspect", w[3], 3) : Problem{};
}

/// What is wrong with a command's arguments; no message when nothing.
Problem check_command(const std::vector<std::string>& w, const ScriptContext& context) {
    const std::string& c = w[0];
    const std::size_t n = w.size() - 1;
    float f = 0.0f;
    long long i = 0;
    bool b = false;
    auto fault = [](std::size_t word, std::string message) { return Problem{word, std::move(message)}; };
    auto need = [&](std::size_t count, const std::string& usage) -> Problem {
        return n == count ? Problem{} : fault(0, "expected '" + usage + "'");
    };
    if (c == "quit" || c == "play" || c == "pause") return need(0, c);
    if (c == "debug") {
        if (n != 1 || !is_name_of<raster::DebugView>(w[1])) {
            return fault(0, "expected 'debug VIEW' with VIEW one of " + scene::name_list<raster::DebugView>());
        }
        return {};
    }
    if (c == "orbit" || c == "pan") {
        if (n != 2 || !parse_float(w[1], f) || !parse_float(w[2], f)) return fault(0, "expected '" + c + " X Y' (numbers)");
        return {};
    }
    if (c == "zoom") return n == 1 && parse_float(w[1], f) && f > 0.0f ? Problem{} : fault(0, "expected 'zoom F' (a number > 0)");
    if (c == "step") return n == 1 && parse_int(w[1], i) && i >= -100000 && i <= 100000 ? Problem{} : fault(0, "expected 'step N' (a whole number)");
    if (c == "wait-frames" || c == "bench") {
        return n == 1 && parse_int(w[1], i) && i >= 1 && i <= 100000 ? Problem{} : fault(0, "expected '" + c + " N' (1..100000)");
    }
    if (c == "key") {
        if (n != 1) return need(1, "key NAME");
        return has_key_action(w[1]) ? Problem{} : fault(1, "key " + w[1] + ": no such key (S, Space, Left, Right, I, Q, Escape)");
    }
    if (c == "drop") return need(1, "drop FILE");
    if (c == "ready" || c == "wait-file" || c == "dump-messages" || c == "dump-trace") {
        if (n != 1) return need(1, c + " FILE");
        return file_problem(c, w[1], 1);
    }
    if (c == "inspect") return check_inspect(w, context);
    if (c != "set") return fault(0, "unknown command '" + c + "'");
    if (n < 2) return fault(0, "expected 'set WHAT VALUE'");
    const std::string& what = w[1];
    const std::string& v = w[2];
    if (what == "light") {
        if (n != 3 || !parse_int(w[2], i) || i < 0 || !on_off(w[3], b)) return fault(0, "expected 'set light I on|off'");
        if (static_cast<unsigned long long>(i) >= context.lights) {
            return fault(2, "set light " + w[2] + ": the scene has " + std::to_string(context.lights) + " light" +
                                (context.lights == 1 ? "" : "s") + " (0 to " + std::to_string(context.lights - 1) + ")");
        }
        return {};
    }
    if (n != 2) return fault(0, "expected 'set " + what + " VALUE'");
    auto value = [&](bool ok, const std::string& message) { return ok ? Problem{} : fault(2, message); };
    if (what == "t") return value(parse_float(v, f) && std::fabs(f) <= 1e6f, "set t: expected a number");
    if (what == "blend") return value(v == "follow" || (parse_float(v, f) && f >= 0.0f && f <= 1.0f), "set blend: expected 0..1 or follow");
    if (what == "frame") return value(parse_int(v, i) && std::llabs(i) <= 1000000000, "set frame: expected a whole number");
    if (what == "filter") return value(is_name_of<raster::Filter>(v), "set filter: expected " + scene::name_list<raster::Filter>(" or "));
    if (what == "wrap") return value(is_name_of<raster::Wrap>(v), "set wrap: expected " + scene::name_list<raster::Wrap>(" or "));
    if (what == "cull" || what == "material-sides" || what == "two-sided" || what == "separate-specular" || what == "lighting") {
        return value(on_off(v, b), "set " + what + ": expected on or off");
    }
    if (what == "size") {
        int width = 0, height = 0;
        std::string error;
        const bool ok = cli::parse_size(v, width, height, error);  // before the message is built
        return value(ok, "set size: " + error);
    }
    return fault(1, "set: unknown setting '" + what + "'");
}

/// Splits a line into words (see read_script for quotes and comments); false and `error` (with
/// its column) when a quote is not closed.
bool split_words(const std::string& text, ScriptCommand& command, std::string& error, int& error_column) {
    std::size_t at = 0;
    while (true) {
        at = text.find_first_not_of(" \t\r", at);
        if (at == std::string::npos || text[at] == '#') return true;
        command.columns.push_back(static_cast<int>(at) + 1);
        std::string word;
        if (text[at] == '"') {
            const std::size_t open = at++;
            for (; at < text.size() && text[at] != '"'; ++at) {
                if (text[at] == '\\' && at + 1 < text.size() && (text[at + 1] == '"' || text[at + 1] == '\\')) ++at;
                word += text[at];
            }
            if (at >= text.size()) {
                error = "a quote that is not closed";
                error_column = static_cast<int>(open) + 1;
                return false;
            }
            ++at;  // the closing quote
        } else {
            const std::size_t stop = text.find_first_of(" \t\r#", at);
            word = text.substr(at, stop == std::string::npos ? std::string::npos : stop - at);
            at = stop == std::string::npos ? text.size() : stop;
        }
        command.words.push_back(std::move(word));
    }
}

std::string located_error(const std::filesystem::path& file, int line, int column, core::DiagCode code,
                          const std::string& message) {
    core::Diagnostic d;
    d.code = code;
    d.where = {file.string(), line, column};
    d.message = message;
    return core::format_diagnostic(d);
}

/// The picture's size after a checked command: `set size` changes it as set_size does.
void follow_size(const std::vector<std::string>& w, ScriptContext& context) {
    if (w.size() != 3 || w[0] != "set" || w[1] != "size" || context.width <= 0) return;
    ViewState sized;
    std::string error;
    int width = 0, height = 0;
    cli::parse_size(w[2], width, height, error);
    set_size(sized, width, height);
    context.width = sized.spec.width;
    context.height = sized.spec.height;
}

}  // namespace

bool has_key_action(const std::string& key) {
    for (const char* name : {"S", "s", "Space", "Left", "Right", "I", "i", "Q", "q", "Escape"}) {
        if (key == name) return true;
    }
    return false;
}

std::string script_error(const Script& script, const ScriptCommand& command, std::size_t word,
                         core::DiagCode code, const std::string& message) {
    const int column = word < command.columns.size() ? command.columns[word] : 0;
    return located_error(script.file, command.line, column, code, message);
}

Script read_script(const std::filesystem::path& path, ScriptContext context) {
    Script script;
    script.file = path;
    std::ifstream in(path);
    if (!in) {
        script.errors.push_back(core::format_error(path.string(), core::DiagCode::file_unreadable, "cannot read the script"));
        return script;
    }
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        ScriptCommand command;
        command.line = line;
        std::string error;
        int column = 0;
        if (!split_words(text, command, error, column)) {
            script.errors.push_back(located_error(path, line, column, core::DiagCode::invalid_script, error));
            continue;
        }
        if (command.words.empty()) continue;
        if (const Problem problem = check_command(command.words, context); !problem.message.empty()) {
            script.errors.push_back(script_error(script, command, problem.word, problem.code, problem.message));
            continue;
        }
        follow_size(command.words, context);
        script.commands.push_back(std::move(command));
    }
    if (in.bad()) script.errors.push_back(core::format_error(path.string(), core::DiagCode::file_unreadable, "cannot read the script"));
    return script;
}

bool apply_command(ViewState& s, const ScriptCommand& c) {
    const auto& w = c.words;
    float x = 0.0f, y = 0.0f;
    long long i = 0;
    bool b = false;
    if (w[0] == "quit") return s.quit = true, true;
    if (w[0] == "play") return s.playing = true, true;
    if (w[0] == "pause") return s.playing = false, true;
    if (w[0] == "key") return press_key(s, w[1]), true;
    if (w[0] == "drop") return drop_file(s, w[1]), true;
    if (w[0] == "debug") return set_debug_view(s, named<raster::DebugView>(w[1])), true;
    if (w[0] == "orbit" || w[0] == "pan") {
        parse_float(w[1], x);
        parse_float(w[2], y);
        w[0] == "orbit" ? orbit(s, x, y) : pan(s, x, y);
        return true;
    }
    if (w[0] == "zoom") return parse_float(w[1], x), zoom(s, x), true;
    if (w[0] == "step") return parse_int(w[1], i), step(s, static_cast<int>(i)), true;
    if (w[0] == "inspect") {
        if (w[1] == "off") return set_inspecting(s, false), true;
        long long row = 0;
        parse_int(w[1], i);
        parse_int(w[2], row);
        return pin_pixel(s, {static_cast<int>(i), static_cast<int>(row)}), true;
    }
    if (w[0] != "set") return false;
    const std::string& what = w[1];
    const std::string& v = w[2];
    if (what == "t") return parse_float(v, x), set_t(s, x), true;
    if (what == "blend") {
        if (v == "follow") return set_blend(s, std::nullopt), true;
        return parse_float(v, x), set_blend(s, x), true;
    }
    if (what == "frame") return parse_int(v, i), set_frame(s, i), true;
    if (what == "filter") return set_filter(s, named<raster::Filter>(v)), true;
    if (what == "wrap") return set_wrap(s, named<raster::Wrap>(v)), true;
    if (what == "light") return parse_int(w[2], i), on_off(w[3], b), set_light(s, static_cast<std::size_t>(i), b), true;
    on_off(v, b);
    if (what == "cull") return set_cull(s, b), true;
    if (what == "two-sided") return set_two_sided(s, b), true;
    if (what == "material-sides") return set_material_sides(s, b), true;
    if (what == "separate-specular") return set_separate_specular(s, b), true;
    if (what == "lighting") return set_lighting(s, b), true;
    if (what == "size") {
        int width = 0, height = 0;
        std::string error;
        cli::parse_size(v, width, height, error);
        return set_size(s, width, height), true;
    }
    return false;
}

}  // namespace mmm::view

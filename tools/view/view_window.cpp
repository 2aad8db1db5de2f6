// The SDL2 + Dear ImGui window of `mmm view` (view_window.hpp). mmm draws the picture on the
// CPU (ViewSession); SDL only shows it, as a texture copied 1:1, and draws the widgets.
#include "view_window.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <SDL.h>
#include <imgui.h>
#include <imgui_impl_sdl.h>

#include "imgui_sdl_renderer.hpp"
#include "mmm/core/output.hpp"
#include "mmm/scene/names.hpp"
#include "view_animation.hpp"
#include "view_inspect.hpp"
#include "view_inspect_panel.hpp"
#include "view_session.hpp"

namespace mmm::view {

namespace {

using Clock = std::chrono::steady_clock;

int window_height(int image_height) { return std::max(image_height, k_min_window_height); }

/// The column right of the picture that shows the pinned pixel's trace, in inspect mode.
int trace_column_width(const ViewState& state) { return state.inspecting ? k_trace_column_width : 0; }

/// The window's width for the picture's: the panel, the picture, the trace column.
int window_width(const ViewState& state) { return k_panel_width + state.spec.width + trace_column_width(state); }

Uint8 channel(float c) { return static_cast<Uint8>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f); }

/// A menu of the enum's names as scene files and the script spell them (mmm/scene/names.hpp);
/// true when another was picked, which is then in `value`.
template <typename Enum>
bool name_combo(const char* label, Enum& value) {
    const auto& table = scene::Names<Enum>::table;
    std::array<const char*, scene::Names<Enum>::table.size()> items{};
    for (std::size_t i = 0; i < table.size(); ++i) items[i] = table[i].name;
    int chosen = static_cast<int>(scene::index_of(value));
    if (!ImGui::Combo(label, &chosen, items.data(), static_cast<int>(items.size()))) return false;
    value = table[static_cast<std::size_t>(chosen)].value;
    return true;
}

/// The window and what it draws with; the SDL objects are released in reverse order.
class Viewer {
public:
    Viewer(ViewState& state, const Script& script, const WindowOptions& options)
        : state_(state), script_(script), options_(options) {}
    ~Viewer();
    /// Returns "" or why the window could not be opened.
    std::string open();
    void run();
    /// True when a script command failed (its error printed): the run's exit code is 1.
    bool failed() const { return failed_; }

private:
    void handle(const SDL_Event& e);
    void mouse_drag(const SDL_MouseMotionEvent& m);
    /// Where the picture is in the renderer's pixels, and their number per window unit.
    ImagePlace image_place() const;
    /// Inspect mode: pins the pixel under the window point, when it is on the picture.
    void pin_at(int window_x, int window_y);
    /// Runs script commands until one has to wait for frames or a file.
    void run_script();
    bool run_window_command(const ScriptCommand& c);
    void save();
    void play(Clock::time_point now);
    void sync_window_size();
    Uint32 image_format(ByteOrder& order) const;
    void upload();
    void draw_panel();
    void draw_morph_controls();
    void draw_animation_controls(const AnimationView& v);
    void draw_scene_controls();
    void draw_inspector();
    /// Inspect mode: the pinned pixel's trace in the column right of the picture.
    void draw_trace_column();
    void draw_messages();
    /// Inspect mode: the pinned pixel marked and the visible triangle outlined over the picture.
    void draw_inspect_overlay();
    void present();
    void write_ready(const ScriptCommand& c);
    void dump_messages(const ScriptCommand& c);
    /// `inspect X Y [FILE]` and `dump-trace FILE`: pins, and writes the trace of the frame shown.
    void run_inspect(const ScriptCommand& c);
    /// Writes a file a script command names (its word `word`); a failure is the script's error:
    /// printed, exit 1.
    void write_script_file(const ScriptCommand& c, const std::string& text, std::size_t word = 1);
    /// A script command that cannot be run: its error printed, the viewer ends with exit 1.
    void fail_script(const ScriptCommand& c, std::size_t word, core::DiagCode code, const std::string& message);
    void bench(int frames);

    ViewState& state_;
    const Script& script_;
    WindowOptions options_;
    ViewSession session_;
    Inspector inspector_;
    SDL_Window* window_ = nullptr;
    SDL_Renderer* renderer_ = nullptr;
    SDL_Texture* image_ = nullptr;
    int image_width_ = 0, image_height_ = 0;
    ByteOrder byte_order_ = ByteOrder::rgba;  ///< of image_'s pixels
    std::uint64_t uploaded_ = ~std::uint64_t{0};
    ImGuiSdlRenderer* ui_ = nullptr;
    ImVec4 panel_colour_{0.0f, 0.0f, 0.0f, 1.0f};  ///< the style's window background, opaque
    bool imgui_ = false;
    bool failed_ = false;
    int window_w_ = 0, window_h_ = 0;
    int ui_frames_ = 2;               ///< ImGui frames still to draw after an input
    std::uint64_t presented_ = 0;
    std::size_t next_command_ = 0;
    std::uint64_t wait_until_ = 0;    ///< a wait-frames or ready in progress: the frame it waits for
    bool waiting_frames_ = false;
    Clock::time_point play_start_;
    std::int64_t play_from_frame_ = 0;
    float play_from_t_ = 0.0f;
    bool was_playing_ = false;
    bool printed_messages_ = false;
    bool exposed_ = false;            ///< the window is on screen (SDL_WINDOWEVENT_EXPOSED came)
    std::uint64_t exposed_frame_ = 0; ///< presented_ when it last came
};

Viewer::~Viewer() {
    delete ui_;
    if (imgui_) {
        ImGui_ImplSDL2_Shutdown();
        ImGui::DestroyContext();
    }
    if (image_ != nullptr) SDL_DestroyTexture(image_);
    if (renderer_ != nullptr) SDL_DestroyRenderer(renderer_);
    if (window_ != nullptr) SDL_DestroyWindow(window_);
    SDL_Quit();
}

std::string Viewer::open() {
    // The display named by the environment, or an error: SDL would otherwise fall back to
    // another video driver (KMS/DRM, offscreen) and run with no window anyone can see.
    // SDL_VIDEODRIVER, when set, still wins.
    const char* display = std::getenv("DISPLAY");
    SDL_SetHint(SDL_HINT_VIDEODRIVER, display != nullptr && *display != '\0' ? "x11" : "wayland");
    // With the software renderer, the window's pixels go to the X server as they are (XShm):
    // SDL's default passes them through an OpenGL texture instead, which without a GPU (Xvfb)
    // is Mesa's software GL, a second pass over the window every frame. The environment's
    // SDL_FRAMEBUFFER_ACCELERATION still wins.
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    if (SDL_Init(SDL_INIT_VIDEO) != 0) return SDL_GetError();
    window_w_ = window_width(state_);
    window_h_ = window_height(state_.spec.height);
    window_ = SDL_CreateWindow("mmm view", SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, window_w_, window_h_,
                               SDL_WINDOW_RESIZABLE);
    if (window_ == nullptr) return SDL_GetError();
    renderer_ = SDL_CreateRenderer(window_, -1, 0);
    if (renderer_ == nullptr) return SDL_GetError();
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    imgui_ = true;
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working folder
    ImGui::StyleColorsDark();
    // The panel's background is filled by present() as one opaque rectangle: drawn by ImGui it
    // is a textured, blended triangle pair that the software renderer shades pixel by pixel.
    ImVec4& background = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    panel_colour_ = background;
    panel_colour_.w = 1.0f;
    background.w = 0.0f;  // ImGui draws no rectangle with alpha 0
    ImGui_ImplSDL2_InitForSDLRenderer(window_);
    ui_ = new ImGuiSdlRenderer(renderer_);
    if (!ui_->ok()) return SDL_GetError();
    return {};
}

void Viewer::run() {
    // Loaded before any script command, so the camera commands start from the scene's camera.
    session_.update(state_);
    present();
    while (!state_.quit) {
        const bool script_waits_on_file =
            next_command_ < script_.commands.size() && script_.commands[next_command_].words[0] == "wait-file";
        const bool busy = state_.dirty || ui_frames_ > 0 || state_.playing || waiting_frames_ ||
                          (next_command_ < script_.commands.size() && !script_waits_on_file);
        SDL_Event e;
        // Nothing changing: sleep until an event comes (a waited-for file is polled).
        if (!busy && SDL_WaitEventTimeout(&e, script_waits_on_file ? 20 : 500)) handle(e);
        while (SDL_PollEvent(&e)) handle(e);
        run_script();
        play(Clock::now());
        if (state_.save_requested) save();
        if (state_.quit) break;
        sync_window_size();
        if (session_.update(state_) || ui_frames_ > 0 || waiting_frames_) present();
    }
}

void Viewer::handle(const SDL_Event& e) {
    ImGui_ImplSDL2_ProcessEvent(&e);
    ui_frames_ = 2;  // ImGui settles a change over two frames (hover, then the widget)
    const ImGuiIO& io = ImGui::GetIO();
    switch (e.type) {
    case SDL_QUIT: state_.quit = true; break;
    case SDL_WINDOWEVENT:
        if (e.window.event == SDL_WINDOWEVENT_EXPOSED) {
            exposed_ = true;
            exposed_frame_ = presented_;
        }
        if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED && (e.window.data1 != window_w_ || e.window.data2 != window_h_)) {
            window_w_ = e.window.data1;
            window_h_ = e.window.data2;
            set_size(state_, window_w_ - k_panel_width - trace_column_width(state_), window_h_);
        }
        break;
    case SDL_KEYDOWN:
        if (!io.WantCaptureKeyboard && e.key.repeat == 0) press_key(state_, SDL_GetKeyName(e.key.keysym.sym));
        break;
    case SDL_MOUSEMOTION:
        if (!io.WantCaptureMouse) mouse_drag(e.motion);
        break;
    case SDL_MOUSEBUTTONDOWN:
        // No ImGui window lies over the picture, so a click on it is the inspector's unless a
        // menu is open. io.WantCaptureMouse is not asked: it is of the last frame, and says yes
        // while the panel was under the pointer before it moved onto the picture.
        if (e.button.button == SDL_BUTTON_LEFT && state_.inspecting && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
            pin_at(e.button.x, e.button.y);
        }
        break;
    case SDL_DROPFILE:
        if (e.drop.file != nullptr) {
            drop_file(state_, e.drop.file);
            SDL_free(e.drop.file);
        }
        break;
    case SDL_MOUSEWHEEL:
        if (!io.WantCaptureMouse && e.wheel.y != 0) zoom(state_, std::pow(0.9f, static_cast<float>(e.wheel.y)));
        break;
    default: break;
    }
}

void Viewer::mouse_drag(const SDL_MouseMotionEvent& m) {
    const bool shift = (SDL_GetModState() & KMOD_SHIFT) != 0;
    const float height = static_cast<float>(std::max(state_.spec.height, 1));
    if ((m.state & SDL_BUTTON_RMASK) || (m.state & SDL_BUTTON_MMASK) || ((m.state & SDL_BUTTON_LMASK) && shift)) {
        pan(state_, -static_cast<float>(m.xrel) / height, static_cast<float>(m.yrel) / height);
    } else if ((m.state & SDL_BUTTON_LMASK) && state_.inspecting) {
        pin_at(m.x, m.y);  // inspect mode: dragging moves the pin, as a colour picker does
    } else if (m.state & SDL_BUTTON_LMASK) {
        orbit(state_, -0.4f * static_cast<float>(m.xrel), 0.4f * static_cast<float>(m.yrel));
    }
}

ImagePlace Viewer::image_place() const {
    ImagePlace place{k_panel_width, 0, image_width_, image_height_};
    int window_w = 0, window_h = 0, output_w = 0, output_h = 0;
    SDL_GetWindowSize(window_, &window_w, &window_h);
    if (SDL_GetRendererOutputSize(renderer_, &output_w, &output_h) == 0 && window_w > 0 && window_h > 0) {
        place.scale_x = static_cast<float>(output_w) / static_cast<float>(window_w);
        place.scale_y = static_cast<float>(output_h) / static_cast<float>(window_h);
    }
    return place;
}

void Viewer::pin_at(int window_x, int window_y) {
    if (!session_.has_frame()) return;
    if (const auto pixel = pixel_at(image_place(), static_cast<float>(window_x), static_cast<float>(window_y))) {
        pin_pixel(state_, *pixel);
    }
}

void Viewer::run_script() {
    while (next_command_ < script_.commands.size() && !state_.quit) {
        const ScriptCommand& c = script_.commands[next_command_];
        if (!run_window_command(c)) return;  // waits; tried again next time round
        ++next_command_;
        if (state_.save_requested) save();
    }
}

/// The commands that involve the window or the session; false while one is waiting.
bool Viewer::run_window_command(const ScriptCommand& c) {
    const std::string& name = c.words[0];
    if (name == "wait-frames" || name == "ready") {
        if (!waiting_frames_) {
            // ready: the state drawn and shown twice, so the X server surely has the pixels.
            wait_until_ = presented_ + (name == "ready" ? 2 : static_cast<std::uint64_t>(std::stoll(c.words[1])));
            waiting_frames_ = true;
            ui_frames_ = std::max(ui_frames_, 1);
        }
        // ready also waits for the window to be mapped: frames presented before that are lost.
        const bool shown = name != "ready" || (exposed_ && presented_ >= exposed_frame_ + 2);
        if (presented_ < wait_until_ || state_.dirty || !shown) {
            ui_frames_ = std::max(ui_frames_, 1);
            return false;
        }
        waiting_frames_ = false;
        if (name == "ready") write_ready(c);
        return true;
    }
    if (name == "wait-file") {
        std::error_code ec;
        return std::filesystem::exists(c.words[1], ec);
    }
    if (name == "dump-messages") {
        session_.update(state_);
        dump_messages(c);
        return true;
    }
    if (name == "bench") {
        bench(std::stoi(c.words[1]));
        return true;
    }
    if (name == "dump-trace" || (name == "inspect" && c.words[1] != "off")) {
        run_inspect(c);
        return true;
    }
    apply_command(state_, c);
    ui_frames_ = std::max(ui_frames_, 1);  // the panel shows what the command changed
    return true;
}

void Viewer::save() {
    state_.save_requested = false;
    session_.update(state_);  // the saved frame is the state's, drawn now if it changed
    const std::filesystem::path png = next_save_path(options_.save_as);
    if (const std::string error = session_.save(state_, png); !error.empty()) {
        const std::string message = core::format_error(png.string(), core::DiagCode::output_unwritable, error);
        session_.note(Message::Level::error, message);
        std::fprintf(stderr, "%s\n", message.c_str());
        return;
    }
    std::filesystem::path json = png;
    json.replace_extension(".json");
    session_.note(Message::Level::note, "saved " + png.string() + " and " + json.string());
    std::printf("mmm view: saved %s and %s\n", png.string().c_str(), json.string().c_str());
    std::fflush(stdout);
    ui_frames_ = std::max(ui_frames_, 1);
}

void Viewer::play(Clock::time_point now) {
    if (state_.playing && !was_playing_) {
        play_start_ = now;
        const auto v = animation_view(state_.spec, state_.length);
        play_from_frame_ = v ? v->frame : 0;
        play_from_t_ = morph_t(state_.spec);
    }
    was_playing_ = state_.playing;
    if (!state_.playing) return;
    const double seconds = std::chrono::duration<double>(now - play_start_).count();
    if (const auto v = animation_view(state_.spec, state_.length)) {
        std::int64_t frame = play_from_frame_ + static_cast<std::int64_t>(std::floor(seconds * v->display_fps));
        // A glTF animation has no frames past its end: playing it starts it over.
        if (v->kind == AnimationView::Kind::gltf && v->last_frame >= 0) frame %= v->last_frame + 1;
        set_frame(state_, frame);
    } else {
        // A morph sweeps t from where it was to 1 and back to 0 every two seconds.
        const double phase = std::fmod(static_cast<double>(play_from_t_) + seconds * 0.5, 2.0);
        set_t(state_, static_cast<float>(phase <= 1.0 ? phase : 2.0 - phase));
    }
}

void Viewer::sync_window_size() {
    const int w = window_width(state_);
    const int h = window_height(state_.spec.height);
    if (w == window_w_ && (h == window_h_ || state_.spec.height == window_h_)) return;
    window_w_ = w;
    window_h_ = h;
    SDL_SetWindowSize(window_, w, h);
}

/// The texture's pixel format: the window's own when write_rgba8 can write it, so the software
/// renderer's copy to the window is a plain copy of rows, else RGBA bytes (SDL converts).
/// The alpha byte is written either way; the texture is copied without blending.
Uint32 Viewer::image_format(ByteOrder& order) const {
    const Uint32 window = SDL_GetWindowPixelFormat(window_);
    const bool bgra_bytes = SDL_BYTEORDER == SDL_LIL_ENDIAN && (window == SDL_PIXELFORMAT_RGB888 || window == SDL_PIXELFORMAT_ARGB8888);
    order = bgra_bytes ? ByteOrder::bgra : ByteOrder::rgba;
    return bgra_bytes ? window : static_cast<Uint32>(SDL_PIXELFORMAT_RGBA32);
}

void Viewer::upload() {
    if (uploaded_ == session_.generation()) return;
    uploaded_ = session_.generation();
    const raster::Framebuffer& fb = session_.frame();
    if (!session_.has_frame()) return;
    if (image_ == nullptr || image_width_ != fb.width || image_height_ != fb.height) {
        if (image_ != nullptr) SDL_DestroyTexture(image_);
        image_ = SDL_CreateTexture(renderer_, image_format(byte_order_), SDL_TEXTUREACCESS_STREAMING, fb.width, fb.height);
        if (image_ == nullptr) return;
        SDL_SetTextureBlendMode(image_, SDL_BLENDMODE_NONE);  // the alpha channel is data, not coverage
        image_width_ = fb.width;
        image_height_ = fb.height;
    }
    // The 8-bit pixels are written straight into the texture's memory: no copy in between.
    void* pixels = nullptr;
    int pitch = 0;
    if (SDL_LockTexture(image_, nullptr, &pixels, &pitch) != 0) return;
    write_rgba8(fb, static_cast<std::uint8_t*>(pixels), static_cast<std::size_t>(pitch), byte_order_);
    SDL_UnlockTexture(image_);
}

void Viewer::present() {
    if (!printed_messages_) {
        printed_messages_ = true;
        for (const Message& m : session_.messages()) std::fprintf(stderr, "%s\n", m.text.c_str());
    }
    upload();
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    draw_panel();
    ImGui::Render();
    SDL_SetRenderDrawColor(renderer_, 40, 40, 46, 255);
    SDL_RenderClear(renderer_);
    SDL_SetRenderDrawColor(renderer_, channel(panel_colour_.x), channel(panel_colour_.y), channel(panel_colour_.z), 255);
    const SDL_Rect panel{0, 0, k_panel_width, window_h_};
    SDL_RenderFillRect(renderer_, &panel);
    const SDL_Rect column{window_w_ - trace_column_width(state_), 0, trace_column_width(state_), window_h_};
    if (column.w > 0) SDL_RenderFillRect(renderer_, &column);
    if (image_ != nullptr && session_.has_frame()) {
        const SDL_Rect where{k_panel_width, 0, image_width_, image_height_};
        SDL_RenderCopy(renderer_, image_, nullptr, &where);
        draw_inspect_overlay();
    }
    ui_->render(ImGui::GetDrawData());
    SDL_RenderPresent(renderer_);
    ++presented_;
    if (ui_frames_ > 0) --ui_frames_;
}

void Viewer::draw_panel() {
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(k_panel_width), static_cast<float>(window_h_)));
    ImGui::Begin("mmm view", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    const double ms = session_.frame_ms();
    ImGui::Text("mmm frame: %.1f ms (%.0f fps)", ms, ms > 0.0 ? 1000.0 / ms : 0.0);
    ImGui::Text("%dx%d, %llu triangles, load %.0f ms", state_.spec.width, state_.spec.height,
                static_cast<unsigned long long>(session_.triangles()), session_.load_ms());
    draw_morph_controls();
    draw_scene_controls();
    if (ImGui::Button("Save frame + scene (S)")) state_.save_requested = true;
    draw_inspector();
    draw_messages();
    ImGui::End();
    draw_trace_column();
}

void Viewer::draw_morph_controls() {
    if (const auto v = animation_view(state_.spec, state_.length)) {
        ImGui::Separator();
        draw_animation_controls(*v);
    } else if (has_morph_target(state_.spec) || has_blend_shapes(state_.spec)) {
        ImGui::Separator();
        float t = morph_t(state_.spec);
        if (ImGui::SliderFloat("t", &t, 0.0f, 1.0f, "%.3f")) set_t(state_, t);
        if (ImGui::Button(state_.playing ? "Pause (Space)" : "Play (Space)")) state_.playing = !state_.playing;
    }
    bool follow = !state_.spec.blend.has_value();
    if (ImGui::Checkbox("blend follows t", &follow)) set_blend(state_, follow ? std::nullopt : std::optional<float>(shown_blend(state_.spec)));
    if (!follow) {
        float blend = *state_.spec.blend;
        if (ImGui::SliderFloat("blend", &blend, 0.0f, 1.0f, "%.3f")) set_blend(state_, blend);
    }
}

void Viewer::draw_animation_controls(const AnimationView& v) {
    if (!state_.animation_note.empty()) ImGui::TextWrapped("%s", state_.animation_note.c_str());
    if (v.kind == AnimationView::Kind::gltf) {
        ImGui::Text("animation %s", v.animation.empty() ? "none: the rest pose" : v.animation.c_str());
        ImGui::Text("frame %lld: %.4f s at %.2f FPS", static_cast<long long>(v.frame), v.seconds, v.display_fps);
    } else {
        if (v.kind == AnimationView::Kind::md2) ImGui::Text("animation %s", v.animation.empty() ? "(every frame)" : v.animation.c_str());
        if (v.count > 0) {
            ImGui::Text("frame %lld: key %zu -> %zu of %zu", static_cast<long long>(v.frame), v.key, v.next, v.count);
            ImGui::Text("in-between t = %.4f (%.2f frames a key)", static_cast<double>(v.t), v.frames_per_key);
        } else {
            ImGui::Text("frame %lld", static_cast<long long>(v.frame));
        }
    }
    if (ImGui::Button(state_.playing ? "Pause (Space)" : "Play (Space)")) state_.playing = !state_.playing;
    ImGui::SameLine();
    if (ImGui::Button("< step")) step(state_, -1);
    ImGui::SameLine();
    if (ImGui::Button("step >")) step(state_, 1);
    // The slider spans the frames known (ImGui's int slider: up to 2^31 - 1); the box takes any.
    int frame = static_cast<int>(std::clamp<std::int64_t>(v.frame, -1000000000, 1000000000));
    if (v.last_frame > 0) {
        if (ImGui::SliderInt("frame##slider", &frame, 0, static_cast<int>(std::min<std::int64_t>(v.last_frame, 1000000000)))) set_frame(state_, frame);
    }
    if (ImGui::InputInt("frame", &frame)) set_frame(state_, frame);
}

void Viewer::draw_scene_controls() {
    ImGui::Separator();
    ImGui::TextUnformatted("drag: orbit, right/shift-drag: pan, wheel: zoom");
    bool on = state_.spec.lighting;
    if (ImGui::Checkbox("lighting", &on)) set_lighting(state_, on);
    for (std::size_t i = 0; i < state_.light_on.size(); ++i) {
        bool light = state_.light_on[i];
        ImGui::SameLine();
        char label[32];
        std::snprintf(label, sizeof label, "L%zu", i);
        if (ImGui::Checkbox(label, &light)) set_light(state_, i, light);
    }
    if (on = state_.spec.two_sided; ImGui::Checkbox("two-sided", &on)) set_two_sided(state_, on);
    if (on = state_.spec.material_sides; ImGui::Checkbox("material sides", &on)) set_material_sides(state_, on);
    ImGui::SameLine();
    if (on = state_.spec.cull_back_faces; ImGui::Checkbox("cull", &on)) set_cull(state_, on);
    ImGui::SameLine();
    if (on = state_.spec.color_control == raster::ColorControl::separate_specular; ImGui::Checkbox("sep. specular", &on)) {
        set_separate_specular(state_, on);
    }
    if (auto filter = state_.spec.texture0.sampler.filter; name_combo("filter", filter)) set_filter(state_, filter);
    if (auto wrap = state_.spec.texture0.sampler.wrap_s; name_combo("wrap", wrap)) set_wrap(state_, wrap);
    if (auto view = state_.spec.debug_view; name_combo("debug view", view)) set_debug_view(state_, view);
}

void Viewer::draw_inspector() {
    ImGui::Separator();
    bool on = state_.inspecting;
    if (ImGui::Checkbox("inspect (I): click a pixel to trace it", &on)) set_inspecting(state_, on);
}

void Viewer::draw_trace_column() {
    const int width = trace_column_width(state_);
    if (width == 0) return;
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(window_w_ - width), 0.0f));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(width), static_cast<float>(window_h_)));
    ImGui::Begin("pixel trace", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_HorizontalScrollbar);
    if (const raster::PixelTrace* trace = inspector_.trace(state_, session_)) {
        ImGui::TextDisabled("traced in %.1f ms; inspect X Y FILE writes it exactly", inspector_.trace_ms());
        draw_trace(*trace, inspector_.sources(shown_spec(state_)));
    } else {
        ImGui::TextWrapped("%s", state_.pinned ? "The pinned pixel is not in the picture shown."
                                               : "Click a pixel of the picture to trace it (drag to move the pin).");
    }
    ImGui::End();
}

void Viewer::draw_inspect_overlay() {
    const raster::PixelTrace* trace = inspector_.trace(state_, session_);
    if (trace == nullptr) return;
    const ImagePlace place = image_place();
    const SDL_Rect picture{place.x, place.y, place.width, place.height};
    SDL_RenderSetClipRect(renderer_, &picture);  // a clipped corner may lie far off the picture
    if (const auto corners = winner_outline(*trace, place)) {
        const OverlayColour& o = k_outline_colour;
        SDL_SetRenderDrawColor(renderer_, o.r, o.g, o.b, 255);
        const std::array<SDL_Point, 4> loop{{{(*corners)[0].x, (*corners)[0].y}, {(*corners)[1].x, (*corners)[1].y},
                                             {(*corners)[2].x, (*corners)[2].y}, {(*corners)[0].x, (*corners)[0].y}}};
        SDL_RenderDrawLines(renderer_, loop.data(), static_cast<int>(loop.size()));
    }
    // A square two pixels around the pinned one, so the pixel and its neighbours stay visible.
    const OverlayColour& m = k_marker_colour;
    SDL_SetRenderDrawColor(renderer_, m.r, m.g, m.b, 255);
    const SDL_Rect marker{place.x + trace->x - 2, place.y + trace->y - 2, 5, 5};
    SDL_RenderDrawRect(renderer_, &marker);
    SDL_RenderSetClipRect(renderer_, nullptr);
}

void Viewer::draw_messages() {
    ImGui::Separator();
    const std::vector<Message> messages = session_.messages();
    ImGui::Text("messages (%zu)", messages.size());
    ImGui::BeginChild("messages", ImVec2(0.0f, 0.0f), true, ImGuiWindowFlags_HorizontalScrollbar);
    for (const Message& m : messages) {
        const ImVec4 colour = m.level == Message::Level::error     ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
                              : m.level == Message::Level::warning ? ImVec4(1.0f, 0.85f, 0.35f, 1.0f)
                                                                         : ImVec4(0.75f, 0.85f, 1.0f, 1.0f);
        ImGui::PushStyleColor(ImGuiCol_Text, colour);
        ImGui::TextWrapped("%s", m.text.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::EndChild();
}

void Viewer::write_ready(const ScriptCommand& c) {
    int x = 0, y = 0;
    SDL_GetWindowPosition(window_, &x, &y);
    write_script_file(c, "image " + std::to_string(x + k_panel_width) + ' ' + std::to_string(y) + ' ' +
                             std::to_string(image_width_) + ' ' + std::to_string(image_height_) + '\n');
}

void Viewer::dump_messages(const ScriptCommand& c) {
    std::string text;
    for (const Message& m : session_.messages()) text.append(m.text).append("\n");
    write_script_file(c, text);
}

void Viewer::run_inspect(const ScriptCommand& c) {
    session_.update(state_);  // the trace is of the state the commands before made, drawn now
    if (c.words[0] == "inspect") {
        PixelPin pixel{std::stoi(c.words[1]), std::stoi(c.words[2])};
        if (!session_.has_frame()) {
            return fail_script(c, 0, core::DiagCode::invalid_script, "inspect: there is no picture (see the messages)");
        }
        // Checked when read against the size the script sets; the window may have been resized.
        const raster::Framebuffer& frame = session_.frame();
        if (std::string outside = pixel_outside(pixel, frame.width, frame.height); !outside.empty()) {
            return fail_script(c, 1, core::DiagCode::invalid_script, outside);
        }
        pin_pixel(state_, pixel);
        ui_frames_ = std::max(ui_frames_, 1);  // the outline and the trace shown
        if (c.words.size() < 4) return;
    }
    const raster::PixelTrace* trace = inspector_.trace(state_, session_);
    if (trace == nullptr) {
        const char* why = state_.pinned ? ": the pinned pixel is not in the picture shown"
                                        : ": no pixel is pinned (inspect X Y, or a click in inspect mode)";
        return fail_script(c, 0, core::DiagCode::invalid_script, c.words[0] + why);
    }
    write_script_file(c, trace_json_text(*trace, inspector_.sources(shown_spec(state_))), c.words[0] == "inspect" ? 3 : 1);
}

void Viewer::write_script_file(const ScriptCommand& c, const std::string& text, std::size_t word) {
    // Written whole and renamed into place, so a harness polling for the file never reads half.
    const std::string error = core::write_file_atomically(c.words[word], text);
    if (!error.empty()) fail_script(c, word, core::DiagCode::output_unwritable, error);
}

void Viewer::fail_script(const ScriptCommand& c, std::size_t word, core::DiagCode code, const std::string& message) {
    std::fprintf(stderr, "%s\n", script_error(script_, c, word, code, message).c_str());
    failed_ = true;
    state_.quit = true;
}

/// Draws `frames` frames, each orbited by 1 degree and shown, and prints the mean time of
/// mmm's drawing and of the whole frame (drawn, converted into the texture, widgets, presented).
void Viewer::bench(int frames) {
    double mmm_ms = 0.0, shown_ms = 0.0;
    for (int i = 0; i < frames; ++i) {
        const Clock::time_point start = Clock::now();
        orbit(state_, 1.0f, 0.0f);
        session_.update(state_);
        present();
        shown_ms += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        mmm_ms += session_.frame_ms();
    }
    mmm_ms /= frames;
    shown_ms /= frames;
    std::printf("mmm view: bench: %d frames of %dx%d, %.2f ms a frame (%.1f fps), shown %.2f ms a frame (%.1f fps), threads %d\n",
                frames, state_.spec.width, state_.spec.height, mmm_ms, 1000.0 / mmm_ms, shown_ms, 1000.0 / shown_ms,
                state_.spec.threads);
    std::fflush(stdout);
}

}  // namespace

int run_window(ViewState& state, const Script& script, const WindowOptions& options) {
    Viewer viewer(state, script, options);
    if (const std::string error = viewer.open(); !error.empty()) {
        const std::string message =
            core::format_error("mmm view", core::DiagCode::viewer_unavailable, "cannot open a window: " + error);
        std::fprintf(stderr, "%s\n", message.c_str());
        return 1;
    }
    viewer.run();
    return viewer.failed() ? 1 : 0;
}

}  // namespace mmm::view

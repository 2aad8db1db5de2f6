// `mmm sequence`: an animation as numbered frames, optionally an animated GIF and a contact sheet.
//   mmm sequence A.obj B.obj --frames N -o DIR                  the morph A→B, t = k / (N - 1)
//   mmm sequence K0.obj K1.obj ... --source-fps 10 --display-fps 60 -o DIR
//                                                               keyframes played through in-betweens
//   mmm sequence A.md2 --source-fps 10 --display-fps 60 -o DIR  an MD2 model's frames as the keys
//   mmm sequence --scene S.json -o DIR                          the scene's md2 model, at its rates
#include "sequence.hpp"

#include <algorithm>
#include <charconv>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <new>
#include <optional>
#include <string>
#include <system_error>
#include <variant>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "flag_values.hpp"
#include "gif_writer.hpp"
#include "info_gltf.hpp"
#include "info_md2.hpp"
#include "memory_limit.hpp"
#include "messages.hpp"
#include "mmm/imageio/imageio.hpp"
#include "mmm/scene/scene.hpp"
#include "progress.hpp"
#include "render_flags.hpp"
#include "render_output.hpp"

namespace mmm::cli {

std::string frame_name(int k, const std::string& extension) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%04d.%s", k, extension.c_str());
    return name;
}

std::vector<std::filesystem::path> stale_frames(const std::filesystem::path& dir, int frames, const std::string& extension) {
    std::vector<std::filesystem::path> stale;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        constexpr std::string_view prefix = "frame_";
        if (name.compare(0, prefix.size(), prefix) != 0 || entry.is_directory(ec)) continue;
        int k = -1;
        const char* digits = name.data() + prefix.size();
        const auto [end, error] = std::from_chars(digits, name.data() + name.size(), k);
        // Round trip through frame_name: exactly the names a run writes, nothing that only looks alike.
        if (error != std::errc() || end == digits || k < frames || frame_name(k, extension) != name) continue;
        stale.push_back(entry.path());
    }
    std::sort(stale.begin(), stale.end());
    return stale;
}

namespace {

std::size_t at(int x, int y, int width) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
}

void print_errors(const std::vector<core::Diagnostic>& diagnostics) {
    std::vector<core::Diagnostic> errors;
    std::copy_if(diagnostics.begin(), diagnostics.end(), std::back_inserter(errors),
                 [](const core::Diagnostic& d) { return d.severity == core::Severity::error; });
    print_diagnostics(errors);
}

/// The size of one thumbnail: the frame shrunk by the whole factor that fits `thumb_width`.
struct ThumbSize {
    int factor = 1, width = 0, height = 0;
};
ThumbSize thumb_size(int frame_width, int frame_height, int thumb_width) {
    ThumbSize t;
    t.factor = std::max(1, (frame_width + thumb_width - 1) / thumb_width);
    t.width = (frame_width + t.factor - 1) / t.factor;
    t.height = (frame_height + t.factor - 1) / t.factor;
    return t;
}

/// The contact sheet, 8 bits per channel, filled as the frames come: thumbnails in rows of
/// `columns`, left to right, top to bottom, on the background colour. Each thumbnail pixel
/// averages a factor × factor block (edge blocks average what is inside the image), summed in a
/// fixed order, so the same bits everywhere; it is rounded to 8 bits as write_image rounds.
class ContactSheet {
public:
    ContactSheet(ThumbSize thumb, int columns, int rows, glm::vec4 background)
        : thumb_(thumb), columns_(columns), width_(thumb.width * columns), height_(thumb.height * rows) {
        const std::array<std::uint8_t, 4> fill{unorm8(background.r), unorm8(background.g), unorm8(background.b),
                                               unorm8(background.a)};
        rgba_.resize(at(0, height_, width_) * 4);
        for (std::size_t i = 0; i < rgba_.size(); i += 4) std::copy(fill.begin(), fill.end(), &rgba_[i]);
    }

    void paste(const raster::Framebuffer& fb, int k) {
        const int x0 = k % columns_ * thumb_.width, y0 = k / columns_ * thumb_.height;
        const int f = thumb_.factor;
        for (int ty = 0; ty < thumb_.height; ++ty) {
            for (int tx = 0; tx < thumb_.width; ++tx) {
                glm::vec4 sum(0.0f);
                int n = 0;
                for (int y = ty * f; y < std::min(fb.height, (ty + 1) * f); ++y) {
                    for (int x = tx * f; x < std::min(fb.width, (tx + 1) * f); ++x, ++n) sum += fb.color[at(x, y, fb.width)];
                }
                const glm::vec4 mean = sum / static_cast<float>(n);
                std::uint8_t* out = &rgba_[at(x0 + tx, y0 + ty, width_) * 4];
                for (int c = 0; c < 4; ++c) out[c] = unorm8(mean[c]);
            }
        }
    }

    int width() const { return width_; }
    int height() const { return height_; }

    /// The float image write_image takes (v / 255, which it rounds back to the same bytes);
    /// the 8-bit sheet is released, so it does not add to the writer's peak.
    core::Image take_image() {
        core::Image image;
        image.width = width_;
        image.height = height_;
        image.rgba.resize(rgba_.size());
        std::transform(rgba_.begin(), rgba_.end(), image.rgba.begin(),
                       [](std::uint8_t v) { return static_cast<float>(v) / 255.0f; });
        std::vector<std::uint8_t>().swap(rgba_);
        return image;
    }

private:
    ThumbSize thumb_;
    int columns_, width_, height_;
    std::vector<std::uint8_t> rgba_;

    /// imageio::write_image's 8-bit conversion: clamp to 0..1, round(v * 255).
    static std::uint8_t unorm8(float v) {
        const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
        return static_cast<std::uint8_t>(std::floor(clamped * 255.0f + 0.5f));
    }
};

struct SheetLayout {
    ThumbSize thumb;
    int columns = 1, rows = 1;
};

SheetLayout sheet_layout(const SequenceOutputs& out, int frames, int width, int height) {
    SheetLayout layout;
    layout.thumb = thumb_size(width, height, out.thumb_width);
    const int columns = out.columns > 0 ? out.columns : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(frames))));
    layout.columns = std::min(columns, frames);
    layout.rows = (frames + layout.columns - 1) / layout.columns;
    return layout;
}

/// Renders every frame and writes it; the GIF and the contact sheet are built as frames come.
class SequenceRenderer {
public:
    /// `prepare` gives frame k's scene.
    SequenceRenderer(const scene::SceneSpec& spec, std::function<scene::PreparedScene(int)> prepare, int frames,
                     const SequenceOutputs& outputs)
        : spec_(spec), prepare_(std::move(prepare)), frames_(frames), out_(outputs) {}

    int run() {
        std::error_code ec;
        std::filesystem::create_directories(out_.dir, ec);
        if (ec) {
            print_file_error(out_.dir.string(), "cannot create the folder: " + ec.message());
            return k_exit_failed;
        }
        if (!handle_stale_temporaries(out_.dir, out_.clean, out_.quiet)) return k_exit_failed;
        Progress progress(frames_);
        for (int k = 0; k < frames_; ++k) {
            const scene::PreparedScene prepared = prepare_(k);
            if (!prepared.ok()) {
                if (!out_.quiet) progress.finish();
                print_errors(prepared.diagnostics);  // the warnings were printed with the assets
                return k_exit_failed;
            }
            const std::filesystem::path path = out_.dir / frame_name(k, out_.extension);
            if (const std::string error = draw_and_write(prepared, k, path); !error.empty()) {
                if (!out_.quiet) progress.finish();
                print_file_error(path.string(), error);
                return k_exit_failed;
            }
            if (!out_.quiet) progress.update(k + 1, path.string());
        }
        if (!out_.quiet) progress.finish();
        if (const int code = write_extras(); code != k_exit_ok) return code;
        return handle_stale_frames();
    }

private:
    const scene::SceneSpec& spec_;
    std::function<scene::PreparedScene(int)> prepare_;
    int frames_;
    const SequenceOutputs& out_;
    std::optional<GifEncoder> gif_;
    std::optional<ContactSheet> sheet_;

    /// Frame k to `path`; the GIF and the contact sheet need the whole frame, else it streams
    /// to the file (scene::render_to_file).
    std::string draw_and_write(const scene::PreparedScene& prepared, int k, const std::filesystem::path& path) {
        if (out_.gif.empty() && out_.contact_sheet.empty()) {
            raster::DrawOptions options;
            options.threads = spec_.threads;
            return scene::render_to_file(prepared, options, path, spec_.output);
        }
        raster::Framebuffer fb = scene::render_scene(prepared, spec_.threads);
        keep(fb, k);
        return scene::write_framebuffer(path, std::move(fb), spec_.output);
    }

    void keep(const raster::Framebuffer& fb, int k) {
        if (!out_.gif.empty()) {
            if (!gif_) gif_.emplace(fb.width, fb.height, out_.gif_fps);
            gif_->add(fb.to_rgba8().data());
        }
        if (!out_.contact_sheet.empty()) {
            if (!sheet_) {
                const SheetLayout layout = sheet_layout(out_, frames_, fb.width, fb.height);
                sheet_.emplace(layout.thumb, layout.columns, layout.rows, spec_.background);
            }
            sheet_->paste(fb, k);
        }
    }

    int write_extras() {
        if (gif_) {
            const int frames = gif_->frames();
            const std::string bytes = gif_->finish();
            core::OutputOptions options;
            options.force = spec_.output.force;
            if (const std::string error = core::write_file_atomically(out_.gif, bytes, options); !error.empty()) {
                print_file_error(out_.gif.string(), error);
                return k_exit_failed;
            }
            if (!out_.quiet) std::printf("wrote %s (%d frames)\n", out_.gif.string().c_str(), frames);
        }
        if (sheet_) {
            imageio::WriteImageOptions options;
            options.output.force = spec_.output.force;
            options.png_compression = spec_.output.png_compression.value_or(-1);
            if (const std::string error = imageio::write_image(out_.contact_sheet, sheet_->take_image(), options);
                !error.empty()) {
                print_file_error(out_.contact_sheet.string(), error);
                return k_exit_failed;
            }
            if (!out_.quiet) {
                std::printf("wrote %s (%dx%d)\n", out_.contact_sheet.string().c_str(), sheet_->width(), sheet_->height());
            }
        }
        return k_exit_ok;
    }

    /// Only after every file of this run is written: a failed run removes nothing.
    int handle_stale_frames() const {
        const std::vector<std::filesystem::path> stale = stale_frames(out_.dir, frames_, out_.extension);
        if (stale.empty()) return k_exit_ok;
        if (!out_.clean) {
            print_warning(out_.dir.string(), core::DiagCode::stale_output,
                          std::to_string(stale.size()) + " stale frames from an earlier run remain (" +
                              stale.front().filename().string() + " to " + stale.back().filename().string() +
                              "); --clean removes them");
            return k_exit_ok;
        }
        for (const std::filesystem::path& path : stale) {
            if (std::error_code ec; !std::filesystem::remove(path, ec) && ec) {
                print_file_error(path.string(), "cannot remove the stale frame: " + ec.message());
                return k_exit_failed;
            }
        }
        if (!out_.quiet) std::printf("removed %zu stale frames from %s\n", stale.size(), out_.dir.string().c_str());
        return k_exit_ok;
    }
};

/// The command line of `mmm sequence`, as text until checked by command_line_source/make_outputs.
struct SequenceArgs {
    std::vector<std::string> meshes;
    std::string animation, palette;
    std::string output_dir, frames, source_fps, display_fps, gif_fps, columns, thumb_width;
    std::string format = "png";
    std::string gif_path, sheet_path;
    bool loop = false;
    bool quiet = false;
    bool clean = false;
};

bool is_md2_sequence(const SequenceArgs& args) { return args.meshes.size() == 1 && scene::is_keyframe_model(args.meshes[0]); }
bool is_gltf_sequence(const SequenceArgs& args) { return args.meshes.size() == 1 && is_gltf_path(args.meshes[0]); }

constexpr int k_max_sequence_frames = 100000;

std::optional<int> frames_flag(const SequenceArgs& args) {
    if (args.frames.empty()) return std::nullopt;
    return int_flag("--frames", args.frames, 1, k_max_sequence_frames);
}

double rate_flag(const char* flag, const std::string& text) { return float_flag(flag, text, 0.001f, 10000.0f); }

/// A glTF animation has its own key times: only the display rate is given; the frame count
/// (one pass, last key included) is known once the file is read. Throws UsageError.
scene::GltfScene gltf_source(const SequenceArgs& args) {
    if (!args.source_fps.empty()) throw UsageError{"--source-fps: a glTF animation has its own key times; give --display-fps"};
    if (args.display_fps.empty()) throw UsageError{"a glTF sequence needs --display-fps (e.g. 60)"};
    if (args.loop) throw UsageError{"--loop: a glTF sequence plays its animation once"};
    if (args.animation.empty()) throw UsageError{"a glTF sequence needs --animation (a name or index)"};
    scene::GltfScene model;
    model.path = args.meshes[0];
    model.animation = args.animation;
    model.display_fps = rate_flag("--display-fps", args.display_fps);
    return model;
}

/// --palette, for an MDL model only (`model`: its file). Throws UsageError.
std::string palette_of(const SequenceArgs& args, const std::string& model) {
    if (!args.palette.empty() && !is_mdl_path(model))
        throw UsageError{"--palette: needs a Quake I MDL model (A.mdl, or an .mdl md2 file in --scene)"};
    return args.palette;
}

/// The source the meshes on the command line play: the morph A → B, keyframes K0 K1 ..., an MD2
/// model's frames at the given rates, or a glTF animation. Throws UsageError.
scene::AnimationSource command_line_source(const SequenceArgs& args) {
    if (is_gltf_sequence(args)) return gltf_source(args);
    const bool keyframes = !args.source_fps.empty() || !args.display_fps.empty();
    if (!args.animation.empty() && !is_md2_sequence(args)) throw UsageError{"--animation: needs an MD2 or glTF model (A.md2, A.gltf)"};
    if (!is_md2_sequence(args)) palette_of(args, "");
    if (!keyframes) {
        if (args.meshes.size() != 2) {
            throw UsageError{"a morph sequence takes two meshes (A.obj B.obj); give --source-fps and "
                             "--display-fps to play keyframes"};
        }
        return scene::MorphPair{args.meshes[0], args.meshes[1], 0.0f};
    }
    if (args.source_fps.empty() || args.display_fps.empty()) throw UsageError{"keyframes need both --source-fps and --display-fps"};
    if (args.meshes.size() < 2 && !is_md2_sequence(args)) throw UsageError{"keyframes need at least two meshes"};
    const double source_fps = rate_flag("--source-fps", args.source_fps);
    const double display_fps = rate_flag("--display-fps", args.display_fps);
    const morph::EndMode end = args.loop ? morph::EndMode::loop : morph::EndMode::clamp;
    if (is_md2_sequence(args)) {
        scene::Md2Keyframes model;
        model.path = args.meshes[0];
        model.animation = args.animation;
        model.source_fps = source_fps;
        model.display_fps = display_fps;
        model.end = end;
        model.palette = palette_of(args, model.path.string());
        return model;
    }
    return scene::Keyframes{{args.meshes.begin(), args.meshes.end()}, source_fps, display_fps, 0, end};
}

/// The frames rendered: --frames, else one pass of the timeline. Throws UsageError.
int sequence_frames(std::optional<int> frames, const scene::Timeline& timeline) {
    if (frames) return *frames;
    if (timeline.frame_count() > k_max_sequence_frames) {
        throw UsageError{"one pass through the animation would be " + std::to_string(timeline.frame_count()) +
                         " frames; give --frames"};
    }
    return static_cast<int>(timeline.frame_count());
}

/// The display rate of a source that has one (the GIF's default rate), else 0.
double display_fps_of(const scene::AnimationSource& source) {
    if (const auto* k = std::get_if<scene::Keyframes>(&source)) return k->display_fps;
    if (const auto* m = std::get_if<scene::Md2Keyframes>(&source)) return m->display_fps;
    if (const auto* g = std::get_if<scene::GltfScene>(&source)) return g->display_fps;
    return 0.0;
}

/// Throws UsageError.
SequenceOutputs make_outputs(const SequenceArgs& args, const scene::AnimationSource& source) {
    SequenceOutputs out;
    out.dir = args.output_dir;
    out.extension = args.format;
    if (out.extension.empty() || out.extension.find_first_of("/\\.") != std::string::npos) {
        throw UsageError{"--format: expected an extension such as png or exr, got '" + args.format + "'"};
    }
    out.gif = args.gif_path;
    const double display_fps = display_fps_of(source);
    out.gif_fps = display_fps > 0.0 ? display_fps : 25.0;
    if (!args.gif_fps.empty()) out.gif_fps = float_flag("--gif-fps", args.gif_fps, 0.01f, 100.0f);
    out.contact_sheet = args.sheet_path;
    if (!args.columns.empty()) out.columns = int_flag("--columns", args.columns, 1, 1000);
    if (!args.thumb_width.empty()) out.thumb_width = int_flag("--thumb-width", args.thumb_width, 1, 16384);
    if (out.contact_sheet == "-") {
        throw UsageError{"--contact-sheet: cannot tell the format of -: write images to a file whose extension names the format"};
    }
    out.quiet = args.quiet;
    out.clean = args.clean;
    return out;
}

void add_arguments(CLI::App& app, SequenceArgs& args, RenderFlags& flags) {
    app.add_option("meshes", args.meshes,
                   "A.obj B.obj, the keyframe meshes K0.obj K1.obj ..., an MD2 or a glTF model (none: the --scene's md2)");
    app.add_option("--animation", args.animation, "MD2 model: the animation played (default: every frame); glTF: its name or index");
    app.add_option("--palette", args.palette, k_palette_help);
    app.add_option("-o,--output", args.output_dir, "folder for frame_0000.png, frame_0001.png, ... (created)")->required();
    app.add_option("--frames", args.frames, "number of frames (morph: default 30; keyframes: one pass)");
    app.add_option("--source-fps", args.source_fps, "keyframes: the rate the keys were authored at (e.g. 10)");
    app.add_option("--display-fps", args.display_fps, "keyframes, glTF: the rate frames are shown at (e.g. 60)");
    app.add_flag("--loop", args.loop, "keyframes: wrap from the last key back to the first (default: clamp)");
    app.add_option("--format", args.format, "frame file extension: png (default), exr, tif, ...");
    app.add_option("--gif", args.gif_path, "also write an animated GIF");
    app.add_option("--gif-fps", args.gif_fps, "GIF frame rate (default: --display-fps, else 25)");
    app.add_option("--contact-sheet", args.sheet_path, "also write all frames as thumbnails on one image");
    app.add_option("--columns", args.columns, "contact sheet columns (default: about the square root of the frames)");
    app.add_option("--thumb-width", args.thumb_width, "largest thumbnail width on the contact sheet (default 128)");
    app.add_flag("-q,--quiet", args.quiet, "no progress output");
    app.add_flag("--clean", args.clean, "remove frame files of this --format left in the folder by an earlier, longer run, and the hidden temporaries of interrupted (killed) writes");
    flags.add_to(app, /*with_t=*/false);
}

int run_renderer(SequenceRenderer& renderer, const scene::SceneSpec& spec, const SequenceOutputs& outputs) {
    try {
        return renderer.run();
    } catch (const std::bad_alloc&) {
        print_error("mmm " + outputs.command, core::DiagCode::out_of_memory,
                    out_of_memory_message("rendering frames of", spec.width, spec.height));
        return k_exit_failed;
    }
}

}  // namespace

std::string contact_sheet_problem(const SequenceOutputs& outputs, int frames, int width, int height) {
    if (outputs.contact_sheet.empty()) return {};
    const SheetLayout layout = sheet_layout(outputs, frames, width, height);
    const std::int64_t w = std::int64_t{layout.thumb.width} * layout.columns;
    const std::int64_t h = std::int64_t{layout.thumb.height} * layout.rows;
    // The sheet is held whole (and as a float image while it is written): 8192 × 8192 at most.
    constexpr std::int64_t k_max_sheet_pixels = std::int64_t{8192} * 8192;
    if (w <= 16384 && h <= 16384 && w * h <= k_max_sheet_pixels) return {};
    return "--contact-sheet: " + std::to_string(frames) + " thumbnails of " + std::to_string(layout.thumb.width) + "x" +
           std::to_string(layout.thumb.height) + " in " + std::to_string(layout.columns) + " columns make a " +
           std::to_string(w) + "x" + std::to_string(h) +
           " sheet, over the limit of 8192x8192 pixels (16384 a side); lower --thumb-width or --frames, or change --columns";
}

int render_sequence(const scene::SceneSpec& spec, scene::Player& player, const scene::Timeline& timeline, int frames,
                    const SequenceOutputs& outputs) {
    SequenceRenderer renderer(spec, [&](int k) { return player.prepare(k, timeline); }, frames, outputs);
    return run_renderer(renderer, spec, outputs);
}

namespace {

/// Reads spec's source once (every keyframe, an MD2 model's frames, a glTF file) and renders
/// --frames frames of it, or one pass (`mmm sequence A B` without --frames: 30 frames of the morph).
int play(const CLI::App& app, std::optional<int> frames, const scene::SceneSpec& spec, const SequenceOutputs& outputs) {
    scene::Player player(spec, scene::KeyLoading::all);
    print_diagnostics(player.read_diagnostics());
    if (!player.ok()) return k_exit_failed;
    const bool morph_pair = std::holds_alternative<scene::MorphPair>(spec.source);
    const scene::Timeline timeline = morph_pair ? scene::Timeline::morph_pair(frames.value_or(30)) : player.timeline().value_or(scene::Timeline::still());
    int count = 0;
    try {
        count = sequence_frames(frames, timeline);
    } catch (const UsageError& e) {
        return usage_error(app, e.message);
    }
    if (const std::string problem = contact_sheet_problem(outputs, count, spec.width, spec.height); !problem.empty()) {
        return usage_error(app, problem);
    }
    return render_sequence(spec, player, timeline, count, outputs);
}

/// No meshes on the command line: the --scene's md2 source is played, from display frame 0 (its
/// `frame` picks the one frame `mmm render` draws), at its rates and end unless --source-fps,
/// --display-fps, --loop or --animation say otherwise.
int play_scene_md2(const CLI::App& app, const SequenceArgs& args, const RenderFlags& flags) {
    scene::SceneSpec spec;
    int exit_code = k_exit_ok;
    if (!build_spec(app, flags, spec, exit_code)) return exit_code;
    scene::Md2Keyframes* model = std::get_if<scene::Md2Keyframes>(&spec.source);
    if (!model) return usage_error(app, "no meshes given (A.obj B.obj, K0.obj K1.obj ..., A.md2, or md2 in --scene)");
    SequenceOutputs outputs;
    std::optional<int> frames;
    try {
        if (!args.animation.empty()) model->animation = args.animation;
        if (!args.source_fps.empty()) model->source_fps = rate_flag("--source-fps", args.source_fps);
        if (!args.display_fps.empty()) model->display_fps = rate_flag("--display-fps", args.display_fps);
        if (args.loop) model->end = morph::EndMode::loop;
        if (!args.palette.empty()) model->palette = palette_of(args, model->path.string());
        model->frame = 0;
        frames = frames_flag(args);
        outputs = make_outputs(args, spec.source);
    } catch (const UsageError& e) {
        return usage_error(app, e.message);
    }
    return play(app, frames, spec, outputs);
}

/// Refuses a --scene source that the meshes on the command line would contradict; "" when none.
std::string scene_source_problem(const scene::AnimationSource& scene, bool model) {
    if (std::holds_alternative<scene::Keyframes>(scene)) return "the scene has keyframes: mmm sequence takes its keys from the command line";
    if (std::holds_alternative<scene::Md2Keyframes>(scene)) return "the scene has an md2 model: give no meshes (mmm sequence plays the scene's model)";
    if (!model && std::holds_alternative<scene::GltfScene>(scene)) {
        return "the scene has gltf: give its file on the command line (mmm sequence A.gltf --animation NAME)";
    }
    return {};
}

}  // namespace

int cmd_sequence(int argc, char** argv) {
    CLI::App app{"Render an animation: the morph A→B over --frames frames, or keyframe meshes authored at\n"
                 "--source-fps shown at --display-fps through in-betweens. Writes numbered frames, and on\n"
                 "request an animated GIF and a contact sheet.",
                 "mmm sequence"};
    SequenceArgs args;
    RenderFlags flags;
    add_arguments(app, args, flags);
    if (const int code = parse_arguments(app, argc, argv); code >= 0) return code;
    if (args.meshes.empty()) return play_scene_md2(app, args, flags);
    scene::AnimationSource source;
    SequenceOutputs outputs;
    std::optional<int> frames;
    try {  // every value is checked before anything is read (a model's length once read)
        source = command_line_source(args);
        frames = frames_flag(args);
        if (const auto* keys = std::get_if<scene::Keyframes>(&source)) {
            sequence_frames(frames, scene::Timeline::keys(keys->meshes.size(), keys->source_fps, keys->display_fps, keys->end));
        }
        outputs = make_outputs(args, source);
    } catch (const UsageError& e) {
        return usage_error(app, e.message);
    }
    scene::SceneSpec spec;
    int exit_code = k_exit_ok;
    if (!build_spec(app, flags, spec, exit_code)) return exit_code;
    const bool gltf = std::holds_alternative<scene::GltfScene>(source);
    const bool model = gltf || std::holds_alternative<scene::Md2Keyframes>(source);
    if (const std::string problem = scene_source_problem(spec.source, model); !problem.empty()) return usage_error(app, problem);
    if (const scene::GltfScene* from_scene = std::get_if<scene::GltfScene>(&spec.source); gltf && from_scene != nullptr) {
        // A --scene's gltf key keeps its other fields (weights, camera, scene); the command line
        // names the file, the animation and the rate.
        scene::GltfScene merged = *from_scene;
        const scene::GltfScene& given = std::get<scene::GltfScene>(source);
        merged.path = given.path;
        merged.animation = given.animation;
        merged.display_fps = given.display_fps;
        merged.frame = 0;
        merged.time.reset();
        source = merged;
    }
    spec.source = source;
    return play(app, frames, spec, outputs);
}

}  // namespace mmm::cli

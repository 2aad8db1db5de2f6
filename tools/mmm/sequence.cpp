// `mmm sequence`: an animation as numbered frames, optionally an animated GIF and a contact sheet.
//   mmm sequence A.obj B.obj --frames N -o DIR                  the morph A→B, t = k / (N - 1)
//   mmm sequence K0.obj K1.obj ... --source-fps 10 --display-fps 60 -o DIR
//                                                               keyframes played through in-betweens
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gif_writer.hpp"
#include "mmm/loaders/image.hpp"
#include "scene.hpp"

namespace mmm::cli {

namespace {

struct SequenceArgs {
    std::vector<std::string> meshes;
    std::string output_dir;
    std::string frames, source_fps, display_fps, gif_fps, columns, thumb_width;
    std::string format = "png";
    std::string gif_path, sheet_path;
    bool loop = false;
    bool quiet = false;
};

/// Which two keys, at which t and blend, display frame k shows.
struct FrameChoice {
    std::size_t from = 0, to = 1;
    float t = 0.0f;
    float blend = 0.0f;
};

/// The plan of a sequence: the number of frames and how each is chosen.
struct Plan {
    bool keyframes = false;
    int frames = 30;
    double source_fps = 0.0, display_fps = 0.0;
    morph::EndMode end = morph::EndMode::clamp;
    std::size_t key_count = 2;

    FrameChoice frame(int k, const SceneSpec& spec) const {
        FrameChoice c;
        if (keyframes) {
            const morph::KeySample s = morph::sample_keys(k, key_count, source_fps, display_fps, end);
            c.from = s.key;
            c.to = s.next;
            c.t = s.t;
            c.blend = spec.blend.value_or(0.0f);  // texture1 belongs to key 1, not to every next key
            return c;
        }
        // k / (N - 1) is exactly 0 at the first frame and exactly 1 at the last (x / x = 1 in IEEE).
        c.t = frames > 1 ? static_cast<float>(k) / static_cast<float>(frames - 1) : 0.0f;
        c.blend = spec.blend.value_or(c.t);
        return c;
    }
};

/// Box-filtered thumbnail: each thumbnail pixel averages a factor × factor block (edge blocks
/// average what is inside the image). Summed in a fixed order, so the same bits everywhere.
loaders::Image thumbnail(const raster::Framebuffer& fb, int factor) {
    loaders::Image thumb;
    thumb.width = (fb.width + factor - 1) / factor;
    thumb.height = (fb.height + factor - 1) / factor;
    thumb.rgba.assign(static_cast<std::size_t>(thumb.width) * static_cast<std::size_t>(thumb.height) * 4, 0.0f);
    for (int ty = 0; ty < thumb.height; ++ty) {
        for (int tx = 0; tx < thumb.width; ++tx) {
            glm::vec4 sum(0.0f);
            int n = 0;
            for (int y = ty * factor; y < std::min(fb.height, (ty + 1) * factor); ++y) {
                for (int x = tx * factor; x < std::min(fb.width, (tx + 1) * factor); ++x, ++n) {
                    sum += fb.color[static_cast<std::size_t>(y) * static_cast<std::size_t>(fb.width) + static_cast<std::size_t>(x)];
                }
            }
            const glm::vec4 mean = sum / static_cast<float>(n);
            float* out = &thumb.rgba[(static_cast<std::size_t>(ty) * static_cast<std::size_t>(thumb.width) + static_cast<std::size_t>(tx)) * 4];
            for (int c = 0; c < 4; ++c) out[c] = mean[c];
        }
    }
    return thumb;
}

/// Thumbnails in rows of `columns`, left to right, top to bottom, on the background colour.
loaders::Image contact_sheet(const std::vector<loaders::Image>& thumbs, int columns, glm::vec4 background) {
    loaders::Image sheet;
    const int rows = (static_cast<int>(thumbs.size()) + columns - 1) / columns;
    const int tw = thumbs.front().width, th = thumbs.front().height;
    sheet.width = tw * columns;
    sheet.height = th * rows;
    sheet.rgba.resize(static_cast<std::size_t>(sheet.width) * static_cast<std::size_t>(sheet.height) * 4);
    for (std::size_t i = 0; i < sheet.rgba.size(); i += 4) {
        for (int c = 0; c < 4; ++c) sheet.rgba[i + static_cast<std::size_t>(c)] = background[c];
    }
    for (std::size_t k = 0; k < thumbs.size(); ++k) {
        const int x0 = static_cast<int>(k) % columns * tw, y0 = static_cast<int>(k) / columns * th;
        for (int y = 0; y < th; ++y) {
            const float* src = &thumbs[k].rgba[static_cast<std::size_t>(y) * static_cast<std::size_t>(tw) * 4];
            float* dst = &sheet.rgba[(static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(sheet.width) + static_cast<std::size_t>(x0)) * 4];
            std::copy(src, src + static_cast<std::size_t>(tw) * 4, dst);
        }
    }
    return sheet;
}

std::string frame_name(int k, const std::string& extension) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%04d.%s", k, extension.c_str());
    return name;
}

/// Reads the plan from the arguments; throws UsageError.
Plan make_plan(const SequenceArgs& args) {
    Plan plan;
    plan.keyframes = !args.source_fps.empty() || !args.display_fps.empty();
    plan.key_count = args.meshes.size();
    if (!plan.keyframes) {
        if (args.meshes.size() != 2) throw UsageError{"a morph sequence takes exactly two meshes (A.obj B.obj); "
                                                      "give --source-fps and --display-fps for keyframes"};
        if (!args.frames.empty()) plan.frames = int_flag("--frames", args.frames, 1, 100000);
        return plan;
    }
    if (args.source_fps.empty() || args.display_fps.empty()) throw UsageError{"keyframes need both --source-fps and --display-fps"};
    if (args.meshes.size() < 2) throw UsageError{"keyframes need at least two meshes"};
    plan.source_fps = float_flag("--source-fps", args.source_fps, 0.001f, 10000.0f);
    plan.display_fps = float_flag("--display-fps", args.display_fps, 0.001f, 10000.0f);
    plan.end = args.loop ? morph::EndMode::loop : morph::EndMode::clamp;
    // By default one pass through the keys: the last key itself when clamped, back to the
    // first key (not drawn twice) when looping.
    const double keys = static_cast<double>(plan.key_count);
    const double span = (args.loop ? keys : keys - 1.0) * plan.display_fps / plan.source_fps;
    plan.frames = static_cast<int>(std::floor(span + 1e-9)) + (args.loop ? 0 : 1);
    if (!args.frames.empty()) plan.frames = int_flag("--frames", args.frames, 1, 100000);
    if (plan.frames < 1 || plan.frames > 100000) throw UsageError{"the sequence would have " + std::to_string(plan.frames) + " frames (1 to 100000)"};
    return plan;
}

void add_arguments(CLI::App& app, SequenceArgs& args, RenderFlags& flags) {
    app.add_option("meshes", args.meshes, "A.obj B.obj, or the keyframe meshes K0.obj K1.obj ...")->required();
    app.add_option("-o,--output", args.output_dir, "folder for frame_0000.png, frame_0001.png, ... (created)")->required();
    app.add_option("--frames", args.frames, "number of frames (morph: default 30; keyframes: one pass)");
    app.add_option("--source-fps", args.source_fps, "keyframes: the rate the keys were authored at (e.g. 10)");
    app.add_option("--display-fps", args.display_fps, "keyframes: the rate frames are shown at (e.g. 60)");
    app.add_flag("--loop", args.loop, "keyframes: wrap from the last key back to the first (default: clamp)");
    app.add_option("--format", args.format, "frame file extension: png (default), exr, tif, ...");
    app.add_option("--gif", args.gif_path, "also write an animated GIF");
    app.add_option("--gif-fps", args.gif_fps, "GIF frame rate (default: --display-fps, else 25)");
    app.add_option("--contact-sheet", args.sheet_path, "also write all frames as thumbnails on one image");
    app.add_option("--columns", args.columns, "contact sheet columns (default: about the square root of the frames)");
    app.add_option("--thumb-width", args.thumb_width, "contact sheet thumbnail width upper bound (default 128)");
    app.add_flag("-q,--quiet", args.quiet, "no progress output");
    flags.add_to(app, /*with_t=*/false);
}

/// Renders every frame and writes it; collects what the GIF and the contact sheet need.
class SequenceRenderer {
public:
    SequenceRenderer(const SequenceArgs& args, const SceneSpec& spec, const SceneAssets& assets, const Plan& plan)
        : args_(args), spec_(spec), assets_(assets), plan_(plan) {}

    /// Returns the exit code.
    int run() {
        std::error_code ec;
        std::filesystem::create_directories(args_.output_dir, ec);
        if (ec) {
            print_file_error(args_.output_dir, "cannot create the folder: " + ec.message());
            return k_exit_failed;
        }
        Progress progress(plan_.frames);
        for (int k = 0; k < plan_.frames; ++k) {
            const FrameChoice c = plan_.frame(k, spec_);
            const PreparedScene prepared = prepare_frame(assets_, spec_, c.from, c.to, c.t, c.blend);
            const raster::Framebuffer fb = render_scene(prepared, spec_.threads);
            const std::filesystem::path path = std::filesystem::path(args_.output_dir) / frame_name(k, args_.format);
            if (const std::string error = write_framebuffer(path, fb, spec_.output); !error.empty()) {
                if (!args_.quiet) progress.finish();
                print_file_error(path.string(), error);
                return k_exit_failed;
            }
            keep(fb);
            if (!args_.quiet) progress.update(k + 1, path.string());
        }
        if (!args_.quiet) progress.finish();
        return write_extras();
    }

private:
    const SequenceArgs& args_;
    const SceneSpec& spec_;
    const SceneAssets& assets_;
    const Plan& plan_;
    std::vector<GifFrame> gif_frames_;
    std::vector<loaders::Image> thumbs_;

    void keep(const raster::Framebuffer& fb) {
        if (!args_.gif_path.empty()) gif_frames_.push_back(GifFrame{fb.width, fb.height, fb.to_rgba8()});
        if (!args_.sheet_path.empty()) {
            const int thumb_width = args_.thumb_width.empty() ? 128 : int_flag("--thumb-width", args_.thumb_width, 1, 16384);
            thumbs_.push_back(thumbnail(fb, std::max(1, (fb.width + thumb_width - 1) / thumb_width)));
        }
    }

    int write_extras() {
        if (!args_.gif_path.empty()) {
            const double fps = !args_.gif_fps.empty() ? float_flag("--gif-fps", args_.gif_fps, 0.01f, 100.0f)
                               : plan_.keyframes  ? plan_.display_fps
                                                  : 25.0;
            if (const std::string error = loaders::write_file_atomically(args_.gif_path, encode_gif(gif_frames_, fps));
                !error.empty()) {
                print_file_error(args_.gif_path, error);
                return k_exit_failed;
            }
            if (!args_.quiet) std::printf("wrote %s (%zu frames)\n", args_.gif_path.c_str(), gif_frames_.size());
        }
        if (!args_.sheet_path.empty()) {
            const int n = static_cast<int>(thumbs_.size());
            int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
            if (!args_.columns.empty()) columns = int_flag("--columns", args_.columns, 1, 1000);
            const loaders::Image sheet = contact_sheet(thumbs_, std::min(columns, n), spec_.background);
            if (const std::string error = loaders::write_image(args_.sheet_path, sheet); !error.empty()) {
                print_file_error(args_.sheet_path, error);
                return k_exit_failed;
            }
            if (!args_.quiet) std::printf("wrote %s (%dx%d)\n", args_.sheet_path.c_str(), sheet.width, sheet.height);
        }
        return k_exit_ok;
    }
};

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
    Plan plan;
    try {
        plan = make_plan(args);
        // Checked before any rendering, so a bad value never leaves half a sequence behind.
        if (!args.gif_fps.empty()) (void)float_flag("--gif-fps", args.gif_fps, 0.01f, 100.0f);
        if (!args.columns.empty()) (void)int_flag("--columns", args.columns, 1, 1000);
        if (!args.thumb_width.empty()) (void)int_flag("--thumb-width", args.thumb_width, 1, 16384);
    } catch (const UsageError& e) {
        return usage_error(app, e.message);
    }
    SceneSpec spec;
    int exit_code = k_exit_ok;
    if (!build_spec(app, flags, spec, exit_code)) return exit_code;
    spec.mesh_a = args.meshes[0];
    spec.mesh_b = args.meshes[1];
    const std::vector<std::filesystem::path> extra(args.meshes.begin() + 2, args.meshes.end());
    const SceneAssets assets = load_assets(spec, extra);
    print_diagnostics(assets.diagnostics);
    if (!assets.ok()) return k_exit_failed;
    return SequenceRenderer(args, spec, assets, plan).run();
}

}  // namespace mmm::cli

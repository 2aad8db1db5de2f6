// `mmm sequence`: an animation as numbered frames, optionally an animated GIF and a contact sheet.
//   mmm sequence A.obj B.obj --frames N -o DIR                  the morph A→B, t = k / (N - 1)
//   mmm sequence K0.obj K1.obj ... --source-fps 10 --display-fps 60 -o DIR
//                                                               keyframes played through in-betweens
#include "sequence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gif_writer.hpp"
#include "mmm/loaders/image.hpp"

namespace mmm::cli {

FrameChoice SequencePlan::frame(int k, const SceneSpec& spec) const {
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

std::string frame_name(int k, const std::string& extension) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%04d.%s", k, extension.c_str());
    return name;
}

namespace {

std::size_t at(int x, int y, int width) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
}

/// Box-filtered thumbnail: each thumbnail pixel averages a factor × factor block (edge blocks
/// average what is inside the image). Summed in a fixed order, so the same bits everywhere.
loaders::Image thumbnail(const raster::Framebuffer& fb, int factor) {
    loaders::Image thumb;
    thumb.width = (fb.width + factor - 1) / factor;
    thumb.height = (fb.height + factor - 1) / factor;
    thumb.rgba.assign(at(0, thumb.height, thumb.width) * 4, 0.0f);
    for (int ty = 0; ty < thumb.height; ++ty) {
        for (int tx = 0; tx < thumb.width; ++tx) {
            glm::vec4 sum(0.0f);
            int n = 0;
            for (int y = ty * factor; y < std::min(fb.height, (ty + 1) * factor); ++y) {
                for (int x = tx * factor; x < std::min(fb.width, (tx + 1) * factor); ++x, ++n) sum += fb.color[at(x, y, fb.width)];
            }
            const glm::vec4 mean = sum / static_cast<float>(n);
            std::copy(&mean.x, &mean.x + 4, &thumb.rgba[at(tx, ty, thumb.width) * 4]);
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
    sheet.rgba.resize(at(0, sheet.height, sheet.width) * 4);
    for (std::size_t i = 0; i < sheet.rgba.size(); i += 4) std::copy(&background.x, &background.x + 4, &sheet.rgba[i]);
    for (std::size_t k = 0; k < thumbs.size(); ++k) {
        const int x0 = static_cast<int>(k) % columns * tw, y0 = static_cast<int>(k) / columns * th;
        for (int y = 0; y < th; ++y) {
            const float* row = &thumbs[k].rgba[at(0, y, tw) * 4];
            std::copy(row, row + static_cast<std::size_t>(tw) * 4, &sheet.rgba[at(x0, y0 + y, sheet.width) * 4]);
        }
    }
    return sheet;
}

/// Renders every frame and writes it; keeps what the GIF and the contact sheet need.
class SequenceRenderer {
public:
    SequenceRenderer(const SceneSpec& spec, const SceneAssets& assets, const SequencePlan& plan,
                     const SequenceOutputs& outputs)
        : spec_(spec), assets_(assets), plan_(plan), out_(outputs) {}

    int run() {
        std::error_code ec;
        std::filesystem::create_directories(out_.dir, ec);
        if (ec) {
            print_file_error(out_.dir.string(), "cannot create the folder: " + ec.message());
            return k_exit_failed;
        }
        Progress progress(plan_.frames);
        for (int k = 0; k < plan_.frames; ++k) {
            const FrameChoice c = plan_.frame(k, spec_);
            const PreparedScene prepared = prepare_frame(assets_, spec_, c.from, c.to, c.t, c.blend);
            const raster::Framebuffer fb = render_scene(prepared, spec_.threads);
            const std::filesystem::path path = out_.dir / frame_name(k, out_.extension);
            if (const std::string error = write_framebuffer(path, fb, spec_.output); !error.empty()) {
                if (!out_.quiet) progress.finish();
                print_file_error(path.string(), error);
                return k_exit_failed;
            }
            keep(fb);
            if (!out_.quiet) progress.update(k + 1, path.string());
        }
        if (!out_.quiet) progress.finish();
        return write_extras();
    }

private:
    const SceneSpec& spec_;
    const SceneAssets& assets_;
    const SequencePlan& plan_;
    const SequenceOutputs& out_;
    std::vector<GifFrame> gif_frames_;
    std::vector<loaders::Image> thumbs_;

    void keep(const raster::Framebuffer& fb) {
        if (!out_.gif.empty()) gif_frames_.push_back(GifFrame{fb.width, fb.height, fb.to_rgba8()});
        if (!out_.contact_sheet.empty()) {
            thumbs_.push_back(thumbnail(fb, std::max(1, (fb.width + out_.thumb_width - 1) / out_.thumb_width)));
        }
    }

    int write_extras() {
        if (!out_.gif.empty()) {
            const std::string bytes = encode_gif(gif_frames_, out_.gif_fps);
            if (const std::string error = loaders::write_file_atomically(out_.gif, bytes); !error.empty()) {
                print_file_error(out_.gif.string(), error);
                return k_exit_failed;
            }
            if (!out_.quiet) std::printf("wrote %s (%zu frames)\n", out_.gif.string().c_str(), gif_frames_.size());
        }
        if (!out_.contact_sheet.empty()) {
            const int n = static_cast<int>(thumbs_.size());
            const int columns = out_.columns > 0 ? out_.columns : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
            const loaders::Image sheet = contact_sheet(thumbs_, std::min(columns, n), spec_.background);
            loaders::WriteImageOptions options;
            options.png_compression = spec_.output.png_compression.value_or(-1);
            if (const std::string error = loaders::write_image(out_.contact_sheet, sheet, options); !error.empty()) {
                print_file_error(out_.contact_sheet.string(), error);
                return k_exit_failed;
            }
            if (!out_.quiet) {
                std::printf("wrote %s (%dx%d)\n", out_.contact_sheet.string().c_str(), sheet.width, sheet.height);
            }
        }
        return k_exit_ok;
    }
};

/// The command line of `mmm sequence`, as text until checked by make_plan/make_outputs.
struct SequenceArgs {
    std::vector<std::string> meshes;
    std::string output_dir, frames, source_fps, display_fps, gif_fps, columns, thumb_width;
    std::string format = "png";
    std::string gif_path, sheet_path;
    bool loop = false;
    bool quiet = false;
};

/// Throws UsageError.
SequencePlan make_plan(const SequenceArgs& args) {
    SequencePlan plan;
    plan.keyframes = !args.source_fps.empty() || !args.display_fps.empty();
    plan.key_count = args.meshes.size();
    if (!plan.keyframes) {
        if (args.meshes.size() != 2) {
            throw UsageError{"a morph sequence takes two meshes (A.obj B.obj); give --source-fps and "
                             "--display-fps to play keyframes"};
        }
        if (!args.frames.empty()) plan.frames = int_flag("--frames", args.frames, 1, 100000);
        return plan;
    }
    if (args.source_fps.empty() || args.display_fps.empty()) throw UsageError{"keyframes need both --source-fps and --display-fps"};
    if (args.meshes.size() < 2) throw UsageError{"keyframes need at least two meshes"};
    plan.source_fps = float_flag("--source-fps", args.source_fps, 0.001f, 10000.0f);
    plan.display_fps = float_flag("--display-fps", args.display_fps, 0.001f, 10000.0f);
    plan.end = args.loop ? morph::EndMode::loop : morph::EndMode::clamp;
    // By default one pass through the keys: ending on the last key when clamped; when looping,
    // ending just before the first key comes round again.
    const double keys = static_cast<double>(plan.key_count);
    const double span = (args.loop ? keys : keys - 1.0) * plan.display_fps / plan.source_fps;
    const double frames = std::floor(span + 1e-9) + (args.loop ? 0.0 : 1.0);
    if (!args.frames.empty()) {
        plan.frames = int_flag("--frames", args.frames, 1, 100000);
    } else if (frames >= 1.0 && frames <= 100000.0) {
        plan.frames = static_cast<int>(frames);
    } else {
        throw UsageError{"one pass through the keys would be " + std::to_string(frames) + " frames; give --frames"};
    }
    return plan;
}

/// Throws UsageError.
SequenceOutputs make_outputs(const SequenceArgs& args, const SequencePlan& plan) {
    SequenceOutputs out;
    out.dir = args.output_dir;
    out.extension = args.format;
    if (out.extension.empty() || out.extension.find_first_of("/\\.") != std::string::npos) {
        throw UsageError{"--format: expected an extension such as png or exr, got '" + args.format + "'"};
    }
    out.gif = args.gif_path;
    out.gif_fps = plan.keyframes ? plan.display_fps : 25.0;
    if (!args.gif_fps.empty()) out.gif_fps = float_flag("--gif-fps", args.gif_fps, 0.01f, 100.0f);
    out.contact_sheet = args.sheet_path;
    if (!args.columns.empty()) out.columns = int_flag("--columns", args.columns, 1, 1000);
    if (!args.thumb_width.empty()) out.thumb_width = int_flag("--thumb-width", args.thumb_width, 1, 16384);
    out.quiet = args.quiet;
    return out;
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
    app.add_option("--thumb-width", args.thumb_width, "largest thumbnail width on the contact sheet (default 128)");
    app.add_flag("-q,--quiet", args.quiet, "no progress output");
    flags.add_to(app, /*with_t=*/false);
}

}  // namespace

int render_sequence(const SceneSpec& spec, const SceneAssets& assets, const SequencePlan& plan,
                    const SequenceOutputs& outputs) {
    return SequenceRenderer(spec, assets, plan, outputs).run();
}

int cmd_sequence(int argc, char** argv) {
    CLI::App app{"Render an animation: the morph A→B over --frames frames, or keyframe meshes authored at\n"
                 "--source-fps shown at --display-fps through in-betweens. Writes numbered frames, and on\n"
                 "request an animated GIF and a contact sheet.",
                 "mmm sequence"};
    SequenceArgs args;
    RenderFlags flags;
    add_arguments(app, args, flags);
    if (const int code = parse_arguments(app, argc, argv); code >= 0) return code;
    SequencePlan plan;
    SequenceOutputs outputs;
    try {  // every value is checked before anything is rendered
        plan = make_plan(args);
        outputs = make_outputs(args, plan);
    } catch (const UsageError& e) {
        return usage_error(app, e.message);
    }
    SceneSpec spec;
    int exit_code = k_exit_ok;
    if (!build_spec(app, flags, spec, exit_code)) return exit_code;
    if (spec.keyframes.active()) {
        return usage_error(app, "the scene has keyframes: mmm sequence takes its keys from the command line");
    }
    spec.mesh_a = args.meshes[0];
    spec.mesh_b = args.meshes[1];
    const std::vector<std::filesystem::path> extra(args.meshes.begin() + 2, args.meshes.end());
    const SceneAssets assets = load_assets(spec, extra);
    print_diagnostics(assets.diagnostics);
    if (!assets.ok()) return k_exit_failed;
    return render_sequence(spec, assets, plan, outputs);
}

}  // namespace mmm::cli

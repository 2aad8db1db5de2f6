// Writing a render's image (render_output.hpp).
#include "render_output.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <new>
#include <system_error>
#include <utility>

#include "exit_codes.hpp"
#include "memory_limit.hpp"
#include "messages.hpp"
#include "mmm/core/output.hpp"

namespace mmm::cli {

std::string image_target_problem(const std::filesystem::path& path, bool force) {
    if (path == "-") return "cannot tell the format of -: write images to a file whose extension names the format";
    core::OutputOptions options;
    options.force = force;
    return core::check_output_target(path, options);
}

bool handle_stale_temporaries(const std::filesystem::path& folder, bool clean, bool quiet) {
    for (const core::StaleTemporary& stale : core::stale_temporaries(folder)) {
        const std::string file = stale.file.string();
        if (!clean) {
            print_warning(file, core::DiagCode::stale_temporary,
                          "a temporary left by an interrupted write (process " + std::to_string(stale.pid) +
                              " is gone); --clean removes it");
            continue;
        }
        if (std::error_code ec; !std::filesystem::remove(stale.file, ec) && ec) {
            print_file_error(file, "cannot remove the stale temporary: " + ec.message());
            return false;
        }
        if (!quiet) std::printf("removed the stale temporary %s\n", core::printable(file).c_str());
    }
    return true;
}

namespace {

int draw_and_write(const scene::PreparedScene& prepared, const scene::SceneSpec& spec, bool quiet) {
    raster::DrawOptions options;
    options.threads = spec.threads;
    const int width = std::clamp(prepared.scene.width, 0, raster::k_max_frame_side);
    const int height = std::clamp(prepared.scene.height, 0, raster::k_max_frame_side);
    // A PNG streams band by band into its encoder: the picture is never held whole.
    if (const std::string error = scene::render_to_file(prepared, options, spec.output.path, spec.output); !error.empty()) {
        print_file_error(spec.output.path.string(), error);
        return k_exit_failed;
    }
    if (!quiet) std::printf("wrote %s (%dx%d)\n", spec.output.path.string().c_str(), width, height);
    return k_exit_ok;
}

/// The out-of-memory message's estimate: a PNG streams, anything else holds float images.
std::int64_t peak_bytes_per_pixel(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".png" ? k_streamed_png_bytes_per_pixel : k_peak_bytes_per_pixel;
}

}  // namespace

int render_to_file(const scene::SceneSpec& spec, bool quiet, const char* command, bool clean) {
    if (const std::string problem = image_target_problem(spec.output.path, spec.output.force); !problem.empty()) {
        print_file_error(spec.output.path.string(), problem);
        return k_exit_failed;
    }
    if (!handle_stale_temporaries(spec.output.path.parent_path(), clean, quiet)) return k_exit_failed;
    scene::PreparedScene prepared;
    try {
        prepared = scene::prepare_scene(spec);
    } catch (const std::bad_alloc&) {
        print_error(std::string("mmm ") + command, core::DiagCode::out_of_memory,
                    "out of memory while loading the meshes and textures");
        return k_exit_failed;
    }
    print_diagnostics(prepared.diagnostics);
    if (!prepared.ok()) return k_exit_failed;
    try {
        return draw_and_write(prepared, spec, quiet);
    } catch (const std::bad_alloc&) {
        // A temporary file the write had made is removed at exit (core::install_cleanup_on_signal).
        print_error(std::string("mmm ") + command, core::DiagCode::out_of_memory,
                    out_of_memory_message("rendering", spec.width, spec.height, peak_bytes_per_pixel(spec.output.path)));
        return k_exit_failed;
    }
}

}  // namespace mmm::cli

#pragma once
// Writing a render's image: the checks before the work (a target that cannot be written, the
// temporaries an interrupted write left), then draw and write, with out of memory reported.
// Shared by `mmm render`, `mmm sequence` and `mmm demo`.
#include <filesystem>
#include <string>

#include "mmm/scene/scene.hpp"

namespace mmm::cli {

/// Why an image cannot be written to `path`, checked before the work of making it: "-" (an
/// image's format comes from the extension, and standard output has none), or what
/// core::check_output_target refuses. Empty when it can be written.
std::string image_target_problem(const std::filesystem::path& path, bool force);

/// The hidden temporaries that interrupted writes (a SIGKILL) left in `folder`
/// (core::stale_temporaries): each is a warning "FILE: warning: ... [stale-temporary]", or
/// with `clean` removed (said on stdout unless `quiet`). False when one could not be removed
/// (printed: exit 1).
bool handle_stale_temporaries(const std::filesystem::path& folder, bool clean, bool quiet);
constexpr const char* k_clean_temporaries_help = "remove the hidden temporaries that interrupted (killed) writes left beside the output";

/// prepare_scene + scene::render_to_file to spec.output.path, printing the
/// diagnostics and, unless `quiet`, "wrote PATH (WxH)". Returns the exit code (0, or 1 after
/// printing why; also when memory runs out, as "mmm COMMAND: error: out of memory while ...").
int render_to_file(const scene::SceneSpec& spec, bool quiet, const char* command = "render", bool clean = false);

}  // namespace mmm::cli

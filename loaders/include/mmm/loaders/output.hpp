#pragma once
// Writing output files so that nothing is lost: every write, flush and close is checked, and a
// failed run leaves whatever was at the target as it was.
#include <filesystem>
#include <string>
#include <string_view>

namespace mmm::loaders {

struct OutputOptions {
    /// Replace a target that is not writable (read-only file), as `cp --force` / `mv -f` do.
    bool force = false;
};

/// Writes `bytes` to `path` so that a failure loses nothing: a regular file is written to a
/// temporary file in the same folder, flushed to disk and renamed over it. Returns an empty
/// string on success, else the error message (naming `path`, not the temporary file).
[[nodiscard]] std::string write_file_atomically(const std::filesystem::path& path, std::string_view bytes,
                                                const OutputOptions& options = {});

}  // namespace mmm::loaders

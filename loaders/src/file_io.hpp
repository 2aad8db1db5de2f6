#pragma once
// Internal: whole-file reading for the parsers.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mmm::loaders::detail {

/// The regular files in `folder` whose names equal `name` ignoring ASCII letter case, in byte
/// order (`name` itself among them when it exists). Files written on case-insensitive systems
/// often name their textures in another letter case than the files have.
std::vector<std::string> case_variants(const std::filesystem::path& folder, const std::string& name);

enum class ReadStatus { ok, unreadable, too_large };

/// Reads the whole file into `bytes`. The file size is checked against `max_bytes` before any
/// allocation. On failure `message` says why.
ReadStatus read_whole_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string& bytes,
                           std::string& message);

}  // namespace mmm::loaders::detail

#include "mmm/loaders/output.hpp"

namespace mmm::loaders::detail {

/// A unique temporary path for a writer that must be given a file name: hidden,
/// same extension, in the folder of the file `path` finally names (symbolic links followed), or
/// in the system's temporary folder when `path` is a stream (FIFO, device, "-"). The path is
/// registered for removal on a signal or exit (install_cleanup_on_signal) until
/// commit_temporary.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

/// Writes the content of `tmp` to `path` through write_file_atomically, then removes `tmp` and
/// unregisters it, whether that succeeded or not. A temporary exactly as long as the file size
/// limit (RLIMIT_FSIZE) counts as cut short by it: the writer may not have checked its writes.
/// Empty string on success.
std::string commit_temporary(const std::filesystem::path& tmp, const std::filesystem::path& path,
                             const OutputOptions& options = {});

}  // namespace mmm::loaders::detail

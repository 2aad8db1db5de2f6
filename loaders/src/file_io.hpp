#pragma once
// Internal: whole-file reading for the parsers.
#include <cstdint>
#include <filesystem>
#include <string>

namespace mmm::loaders::detail {

enum class ReadStatus { ok, unreadable, too_large };

/// Reads the whole file into `bytes`. The file size is checked against `max_bytes` before any
/// allocation. On failure `message` says why.
ReadStatus read_whole_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string& bytes,
                           std::string& message);

}  // namespace mmm::loaders::detail

namespace mmm::loaders::detail {

/// A unique temporary path in the same folder as `path` (hidden, same extension).
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

/// Renames `tmp` over `path`; on failure removes `tmp`. Empty string on success.
std::string commit_temporary(const std::filesystem::path& tmp, const std::filesystem::path& path);

}  // namespace mmm::loaders::detail

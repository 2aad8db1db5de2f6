// Whole-file reads (the write side is output_file.cpp).
#include "file_io.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <unistd.h>

#include "mmm/loaders/output.hpp"
#include "text_scan.hpp"

namespace mmm::loaders {

namespace detail {

std::vector<std::string> case_variants(const std::filesystem::path& folder, const std::string& name) {
    std::vector<std::string> found;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string candidate = it->path().filename().string();
        std::error_code type_ec;  // an entry that cannot be inspected is skipped, not the folder
        if (equals_ignore_case(candidate, name) && it->is_regular_file(type_ec)) found.push_back(candidate);
    }
    std::sort(found.begin(), found.end());
    return found;
}

ReadStatus read_whole_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string& bytes,
                           std::string& message) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        message = ec ? ec.message() : std::string("not a regular file");
        if (!std::filesystem::exists(path, ec)) message = "no such file";
        return ReadStatus::unreadable;
    }
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) {
        message = ec.message();
        return ReadStatus::unreadable;
    }
    if (size > max_bytes) {
        message = "the file has " + std::to_string(size) + " bytes, more than the limit of " +
                  std::to_string(max_bytes);
        return ReadStatus::too_large;
    }
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) {
        message = std::strerror(errno);
        return ReadStatus::unreadable;
    }
    bytes.resize(static_cast<std::size_t>(size));
    const std::size_t got = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), file);
    const bool failed = std::ferror(file) != 0;
    std::fclose(file);
    if (failed || got != bytes.size()) {
        message = "read error";
        return ReadStatus::unreadable;
    }
    return ReadStatus::ok;
}

}  // namespace detail

}  // namespace mmm::loaders

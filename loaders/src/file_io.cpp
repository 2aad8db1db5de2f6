// Whole-file reads and atomic writes.
#include "file_io.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <unistd.h>

#include "mmm/loaders/output.hpp"

namespace mmm::loaders {

namespace detail {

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

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
    // Same folder, so the final rename is atomic (rename(2) within one file system); unique per
    // process and call, so concurrent writers never share a temporary; the real extension is
    // kept last for tools that look at it.
    static std::atomic<unsigned> counter{0};
    // (Built with append: GCC 12 at -O3 warns falsely (-Wrestrict) on chained operator+.)
    std::string name(1, '.');
    name.append(path.filename().string());
    name.append(".tmp");
    name.append(std::to_string(::getpid()));
    name.append("-");
    name.append(std::to_string(counter++));
    name.append(path.extension().string());
    std::filesystem::path tmp = path;
    tmp.replace_filename(name);
    return tmp;
}

std::string commit_temporary(const std::filesystem::path& tmp, const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (!ec) return {};
    std::filesystem::remove(tmp, ec);
    return "cannot rename the temporary file to " + path.string() + ": " + ec.message();
}

}  // namespace detail

std::string write_file_atomically(const std::filesystem::path& path, std::string_view bytes, const OutputOptions&) {
    const std::filesystem::path tmp = detail::temporary_sibling(path);
    std::FILE* file = std::fopen(tmp.c_str(), "wb");
    if (file == nullptr) return "cannot create " + tmp.string() + ": " + std::strerror(errno);
    const std::size_t put = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), file);
    const bool write_failed = put != bytes.size() || std::fflush(file) != 0;
    const bool close_failed = std::fclose(file) != 0;
    if (write_failed || close_failed) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        return "cannot write " + path.string();
    }
    return detail::commit_temporary(tmp, path);
}

}  // namespace mmm::loaders

// Mapped input files (see input_file.hpp).
#include "input_file.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mmm::loaders::detail {

namespace {

std::size_t page_size() {
    static const auto size = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    return size;
}

std::string too_large_message(std::uint64_t size, bool at_least, std::uint64_t max_bytes, const char* limit_name) {
    return std::string("the file has ") + (at_least ? "more than " : "") + std::to_string(size) +
           " bytes, more than the limit of " + std::to_string(max_bytes) + " (" + limit_name + ")";
}

}  // namespace

InputStatus InputFile::open(const std::filesystem::path& path, std::uint64_t max_bytes, const char* limit_name,
                            std::string& message) {
    close();
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) {
        message = errno == ENOENT ? std::string("no such file") : std::string(std::strerror(errno));
        return InputStatus::unreadable;
    }
    struct stat info {};
    if (::fstat(fd_, &info) != 0) {
        message = std::strerror(errno);
        return InputStatus::unreadable;
    }
    if (S_ISDIR(info.st_mode)) {
        message = "not a regular file (a directory)";
        return InputStatus::unreadable;
    }
    if (!S_ISREG(info.st_mode)) {  // a pipe or FIFO: read what it gives, up to the limit
        for (;;) {
            const std::size_t have = copy_.size();
            copy_.resize(have + (std::size_t{1} << 16));
            const ssize_t got = ::read(fd_, copy_.data() + have, copy_.size() - have);
            if (got < 0 && errno == EINTR) {
                copy_.resize(have);
                continue;
            }
            if (got < 0) {
                message = std::strerror(errno);
                return InputStatus::unreadable;
            }
            copy_.resize(have + static_cast<std::size_t>(got));
            if (copy_.size() > max_bytes) {
                message = too_large_message(max_bytes, true, max_bytes, limit_name);
                copy_ = std::string();
                return InputStatus::too_large;
            }
            if (got == 0) break;
        }
        data_ = copy_.data();
        size_ = copy_.size();
        return InputStatus::ok;
    }
    const auto size = static_cast<std::uint64_t>(info.st_size);
    if (size > max_bytes) {
        message = too_large_message(size, false, max_bytes, limit_name);
        return InputStatus::too_large;
    }
    size_ = static_cast<std::size_t>(size);
    if (size_ == 0) return InputStatus::ok;  // mmap refuses an empty range; the text is empty
    void* map = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd_, 0);
    if (map == MAP_FAILED) {
        message = std::string("cannot map the file: ") + std::strerror(errno);
        size_ = 0;
        return InputStatus::unreadable;
    }
    // The parsers go from the start to the end: more read-ahead from disk, and a hint that pages
    // behind are not needed again. Only a hint: ignored where unsupported.
    ::madvise(map, size_, MADV_SEQUENTIAL);
    data_ = static_cast<const char*>(map);
    mapped_ = true;
    return InputStatus::ok;
}

void InputFile::release_before(const char* p) {
    if (!mapped_ || p < data_ || p > data_ + size_) return;
    const std::size_t page = page_size();
    const auto offset = static_cast<std::size_t>(p - data_);
    // Whole pages only; at the end of the text the last, partial page goes too.
    const std::size_t upto = offset == size_ ? (size_ + page - 1) / page * page : offset / page * page;
    if (upto <= released_) return;
    // MADV_DONTNEED on a private read-only file mapping drops the pages from this process; a
    // later read maps them again from the page cache (or the file), with the same bytes.
    ::madvise(const_cast<char*>(data_) + released_, upto - released_, MADV_DONTNEED);
    released_ = upto;
}

bool InputFile::changed() const {
    if (!mapped_) return false;
    struct stat info {};
    return ::fstat(fd_, &info) != 0 || static_cast<std::uint64_t>(info.st_size) != size_;
}

void InputFile::close() {
    if (mapped_) ::munmap(const_cast<char*>(data_), size_);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    data_ = nullptr;
    size_ = 0;
    mapped_ = false;
    released_ = 0;
    copy_ = std::string();
}

}  // namespace mmm::loaders::detail

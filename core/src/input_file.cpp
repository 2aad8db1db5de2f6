// Mapped input files (see input_file.hpp).
#include "mmm/core/input_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mmm::core {

namespace {

std::size_t page_size() {
    static const auto size = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    return size;
}

std::string too_large_message(std::uint64_t size, bool at_least, std::uint64_t max_bytes, const char* limit_name) {
    return std::string("the file has ") + (at_least ? "more than " : "") + std::to_string(size) +
           " bytes, more than the limit of " + std::to_string(max_bytes) + " (" + limit_name + ")";
}

// ---- The mappings a SIGBUS handler may ask about ---------------------------------------------
// A fixed table, as for the output temporaries: a slot is claimed by compare-and-swap, filled,
// then marked live; mapped_input_at reads only live slots. A full table or a path too long
// only costs the error message (the signal then ends the process as it would have).

constexpr std::size_t k_map_slots = 16;
constexpr std::size_t k_map_path = 4096;
enum MapSlotState : int { k_map_free, k_map_filling, k_map_live };

struct MapSlot {
    std::atomic<int> state{k_map_free};
    const char* begin = nullptr;
    std::size_t size = 0;  ///< the mapped length: whole pages
};

// Both constant-initialized (zero, in .bss), so no start-up code touches their pages, and the
// paths apart from the slots, so that a scan of the slots reads one page, not one per path.
constinit MapSlot g_map_slots[k_map_slots];
constinit char g_map_paths[k_map_slots][k_map_path] = {};

char* path_of(const MapSlot& slot) { return g_map_paths[&slot - g_map_slots]; }

void register_mapping(const std::filesystem::path& path, const char* begin, std::size_t size) {
    const std::string& text = path.native();
    if (text.size() >= k_map_path) return;
    for (MapSlot& slot : g_map_slots) {
        int expected = k_map_free;
        if (!slot.state.compare_exchange_strong(expected, k_map_filling)) continue;
        slot.begin = begin;
        slot.size = (size + page_size() - 1) / page_size() * page_size();  // the kernel maps whole pages
        std::memcpy(path_of(slot), text.c_str(), text.size() + 1);
        slot.state.store(k_map_live);
        return;
    }
}

void unregister_mapping(const char* begin) {
    for (MapSlot& slot : g_map_slots) {
        int expected = k_map_live;
        if (slot.begin != begin || !slot.state.compare_exchange_strong(expected, k_map_filling)) continue;
        slot.begin = nullptr;
        slot.state.store(k_map_free);
        return;
    }
}

}  // namespace

const char* mapped_input_at(const void* address) noexcept {
    const auto* p = static_cast<const char*>(address);
    for (const MapSlot& slot : g_map_slots) {
        if (slot.state.load() != k_map_live) continue;
        if (p >= slot.begin && p < slot.begin + slot.size) return path_of(slot);
    }
    return nullptr;
}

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
    register_mapping(path, data_, size_);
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

void InputFile::release_between(const char* begin, const char* end) {
    if (!mapped_ || begin < data_ || end > data_ + size_ || begin >= end) return;
    const std::size_t page = page_size();
    const std::size_t first = (static_cast<std::size_t>(begin - data_) + page - 1) / page * page;
    const auto stop = static_cast<std::size_t>(end - data_);
    const std::size_t last = stop == size_ ? (size_ + page - 1) / page * page : stop / page * page;
    if (first < last) ::madvise(const_cast<char*>(data_) + first, last - first, MADV_DONTNEED);
}

void InputFile::copy_text(const char* begin, std::size_t size, char* out) const {
    std::size_t done = 0;
    if (mapped_) {
        auto offset = static_cast<off_t>(begin - data_);
        while (done < size) {
            const ssize_t got = ::pread(fd_, out + done, size - done, offset);
            if (got < 0 && errno == EINTR) continue;
            if (got <= 0) break;
            done += static_cast<std::size_t>(got);
            offset += static_cast<off_t>(got);
        }
    }
    if (done < size) std::memcpy(out + done, begin + done, size - done);
}

bool InputFile::changed() const {
    if (!mapped_) return false;
    struct stat info {};
    return ::fstat(fd_, &info) != 0 || static_cast<std::uint64_t>(info.st_size) != size_;
}

void InputFile::close() {
    if (mapped_) {
        unregister_mapping(data_);
        ::munmap(const_cast<char*>(data_), size_);
    }
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    data_ = nullptr;
    size_ = 0;
    mapped_ = false;
    released_ = 0;
    copy_ = std::string();
}

}  // namespace mmm::core

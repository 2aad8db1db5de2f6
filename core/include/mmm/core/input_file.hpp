#pragma once
// A file's bytes for the OBJ and MTL parsers, mapped instead of copied.
//
// A regular file is mapped read-only (PROT_READ, MAP_PRIVATE): no buffer is allocated, zeroed
// and filled, and the parser reads the page cache in place. The parsers read only inside the
// text (loaders/src/io: no 8- or 16-byte load passes its end), so a file whose size is a whole
// number of pages needs no padding. As the parse moves on, the pages behind it are handed back
// (release_before), so the text costs a window of memory rather than its whole size.
//
// Anything else that opens as a file (a pipe, a FIFO) is read with read(2) into memory, up to
// the same limit.
//
// A mapped file that another process truncates while it is parsed raises SIGBUS when the lost
// pages are read, as with any mapped reader. A handler for a process-wide signal does not belong
// in a library, so the library only keeps a signal-safe table of what it has mapped
// (mapped_input_at); a program's handler (loaders::install_cleanup_on_signal) uses it to turn
// that SIGBUS into "FILE: error: the file shrank while it was being read" and exit 1. A change
// of size that does not hit the pages still being read is caught afterwards: changed() compares
// fstat's size with the mapped size, and the readers then report the file as unreadable.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace mmm::core {

enum class InputStatus { ok, unreadable, too_large };

/// The path of the mapped input file whose mapping holds `address`, or nullptr. Async-signal-
/// safe (for a SIGBUS handler): reads a fixed table without locks or allocation.
const char* mapped_input_at(const void* address) noexcept;

class InputFile {
public:
    InputFile() = default;
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    ~InputFile() { close(); }

    /// Opens `path` and maps (or reads) it. The size comes from fstat and is checked against
    /// `max_bytes` before anything is mapped or read; `limit_name` names that limit in the
    /// message, so the user knows what to raise. On failure `message` says why.
    InputStatus open(const std::filesystem::path& path, std::uint64_t max_bytes, const char* limit_name,
                     std::string& message);

    std::string_view text() const { return std::string_view(data_, size_); }

    /// The text before `p` (a position in text()) will not be read again: its whole pages leave
    /// the process's memory (they stay in the page cache). Reading them anyway is still correct,
    /// it only faults them in again. No effect on a file that was read rather than mapped.
    void release_before(const char* p);

    /// The whole pages inside [begin, end) (positions in text()) leave the process's memory, as
    /// for release_before, without moving release_before's mark.
    void release_between(const char* begin, const char* end);

    /// Copies the `size` bytes of text() at `begin` (a position in it) into `out`: the same bytes
    /// as reading them in place, but for a mapped file read with pread(2), so the mapping's pages
    /// are not touched. Where a page fault costs more than copying its bytes (virtual machines
    /// with shadow page tables), a parser that reads each part of a big file twice, or from
    /// several threads, is faster on copies in buffers it reuses. Falls back to copying from the
    /// mapping when pread reads less (a file that shrank then raises SIGBUS as any read of it).
    void copy_text(const char* begin, std::size_t size, char* out) const;

    /// The text is read again from its start (a second pass): release_before starts over.
    void reread() { released_ = 0; }

    /// True when the file's size is no longer the size that was mapped.
    bool changed() const;

    /// Unmaps and closes (the destructor does this too).
    void close();

private:
    int fd_ = -1;
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    bool mapped_ = false;
    std::size_t released_ = 0;  // bytes from the start already handed back (whole pages)
    std::string copy_;          // the bytes of a file that cannot be mapped
};

}  // namespace mmm::core

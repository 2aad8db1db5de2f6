#pragma once
// Writing output files so that nothing is lost: every write, flush and close is checked, and a
// failed run leaves whatever was at the target as it was.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mmm::core {

struct OutputOptions {
    /// Replace a target that is not writable (read-only file), as `cp --force` / `mv -f` do.
    bool force = false;
};

/// Writes `bytes` to `path` so that a failure loses nothing. What happens depends on the target:
///  - a regular file, or nothing yet: the bytes go to a hidden temporary file in the same folder
///    (`.NAME.tmpPID-N.EXT`), which is written with checked write(2) calls, fsync'ed, closed,
///    renamed over `path`, and the folder fsync'ed. The temporary takes the permissions of the
///    file it replaces, else 0666 minus the umask. On any failure the temporary is removed and
///    the old file is untouched.
///  - a symbolic link: followed; the file it points to is replaced as above, the link stays.
///  - a FIFO, a character device, or "-" (standard output): written in place as a stream.
///  - a directory, a socket or a block device: refused ("is a directory", ...).
///  - a read-only file (no write permission; for root, no w bit in its mode): refused with
///    "read-only file (use --force to replace it)" unless `options.force`.
/// Returns an empty string on success, else the message: "cannot write PATH: <strerror>" for a
/// failed system call, naming `path` as given, never the temporary file.
[[nodiscard]] std::string write_file_atomically(const std::filesystem::path& path, std::string_view bytes,
                                                const OutputOptions& options = {});

/// write_file_atomically's promise for a file made piece by piece (an encoder that streams its
/// output): open() makes the temporary a regular target (or a new file) is replaced from, each
/// write() goes straight into it, and commit() syncs it and renames it over the target. Until
/// commit() succeeds nothing is at the target: destroying an uncommitted file (a failed encode,
/// an exception) removes the temporary, and the old file stays as it was. A stream target (a
/// FIFO, a character device, "-") gets nothing before commit() either: its bytes are held and
/// written whole then, as write_file_atomically writes them. Errors name `path` as given,
/// never the temporary; after the first one every call returns it again.
class AtomicFile {
public:
    AtomicFile() = default;
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// The refusals of write_file_atomically (a directory, a read-only file without force, ...),
    /// else the temporary is made. "" on success, else the message.
    [[nodiscard]] std::string open(const std::filesystem::path& path, const OutputOptions& options = {});
    /// Appends `bytes` (checked write(2) calls; over the file size limit: EFBIG, no SIGXFSZ).
    [[nodiscard]] std::string write(std::string_view bytes);
    /// Syncs, closes and renames the temporary over the target (and syncs the folder), or writes a
    /// stream target's bytes. "" on success; on failure the temporary is gone.
    [[nodiscard]] std::string commit();
    /// Gives up: the temporary is removed now (not only when this object goes) and the target
    /// stays as it was. Nothing more can be written.
    void abandon() noexcept;

private:
    void discard() noexcept;
    std::filesystem::path shown_;
    std::filesystem::path target_;
    std::filesystem::path temporary_;
    std::string held_;             ///< a stream target's bytes, written at commit
    std::string error_;
    std::uint64_t written_ = 0;
    unsigned mode_ = 0;            ///< the replaced file's permissions
    int fd_ = -1;                  ///< the temporary; -1 for a stream target or when closed
    int stream_fd_ = -1;           ///< an open descriptor target ("-", /dev/fd/N), else -1
    bool stream_ = false;
    bool existing_ = false;
    bool open_ = false;
};

/// What write_file_atomically would refuse before writing a byte (a directory, a read-only file
/// without force, a missing folder), so a caller can say so before spending time on the
/// content. Empty when `path` may be written.
[[nodiscard]] std::string check_output_target(const std::filesystem::path& path, const OutputOptions& options = {});

/// A temporary of write_file_atomically that outlived its process (killed by SIGKILL, a crash,
/// a power cut: nothing could remove it).
struct StaleTemporary {
    std::filesystem::path file;  ///< FOLDER/.NAME.tmpPID-N.EXT
    long pid = 0;                ///< the process that made it, no longer running
};

/// The stale temporaries in `folder`: hidden files named as write_file_atomically names its
/// temporaries (`.NAME.tmpPID-N.EXT`, EXT being NAME's extension) whose PID is no running
/// process on this machine (kill(PID, 0) says ESRCH). Sorted by name; empty when the folder
/// cannot be read. A live writer's temporary is never listed.
[[nodiscard]] std::vector<StaleTemporary> stale_temporaries(const std::filesystem::path& folder);

/// For programs (the library never installs handlers by itself): on SIGHUP, SIGINT, SIGQUIT and
/// SIGTERM, removes the temporary files of writes in progress and then dies of the signal as
/// it would have; at exit() (also one called from inside a codec library) removes them too.
/// Ignores SIGXFSZ, so a write over the file size limit fails with EFBIG and is reported
/// instead of killing the process. A signal that was ignored when this is called stays ignored.
/// Turns the SIGBUS of an input file that another program truncated while the loaders had it
/// mapped into "FILE: error: the file shrank while it was being read ... [file-unreadable]" on
/// stderr and exit status 1 (temporaries removed); any other SIGBUS still ends the process.
void install_cleanup_on_signal();

}  // namespace mmm::core

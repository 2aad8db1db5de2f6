// Writing output files (output.hpp): what the target is decides how it is written, every system
// call is checked, and the temporary files of writes in progress are known to a signal handler.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <system_error>

#include "mmm/core/file_io.hpp"
#include "mmm/core/input_file.hpp"
#include "mmm/core/output.hpp"

namespace mmm::core {

namespace {

// ---- The temporaries of writes in progress --------------------------------------------------
// A fixed table, so the signal handler needs neither locks nor allocation: a slot is claimed by
// compare-and-swap, filled, then marked live; the handler unlinks only live slots.

constexpr std::size_t k_slots = 64;
constexpr std::size_t k_slot_path = 4096;
enum SlotState : int { k_free, k_filling, k_live };

struct Slot {
    std::atomic<int> state{k_free};
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the slot states");

// Both constant-initialized (zero, in .bss), so no start-up code touches their pages, and the
// paths apart from the states, so that the scan at every exit reads one page, not 64.
constinit Slot g_slots[k_slots];
constinit char g_slot_paths[k_slots][k_slot_path] = {};

char* path_of(const Slot& slot) { return g_slot_paths[&slot - g_slots]; }

/// Async-signal-safe: unlink(2) on each live slot.
void remove_live_temporaries() noexcept {
    for (Slot& slot : g_slots) {
        if (slot.state.load() == k_live) ::unlink(path_of(slot));
    }
}

bool claim(Slot& slot, int expected) { return slot.state.compare_exchange_strong(expected, k_filling); }

/// A free slot, or failing that one whose file is gone (its writer removed the file without
/// unregistering it, as a failed image write does); nullptr when every slot is in use.
Slot* free_slot() {
    for (Slot& slot : g_slots) {
        if (claim(slot, k_free)) return &slot;
    }
    for (Slot& slot : g_slots) {
        struct stat st;
        if (claim(slot, k_live)) {
            if (::lstat(path_of(slot), &st) != 0 && errno == ENOENT) return &slot;
            slot.state.store(k_live);
        }
    }
    return nullptr;
}

/// Remembers `path` for removal on a signal or exit. Too long a path or a full table only
/// costs that cleanup, never the write.
void register_temporary(const std::filesystem::path& path) {
    const std::string& text = path.native();
    if (text.size() >= k_slot_path) return;
    Slot* slot = free_slot();
    if (slot == nullptr) return;
    std::memcpy(path_of(*slot), text.c_str(), text.size() + 1);
    slot->state.store(k_live);
}

void unregister_temporary(const std::filesystem::path& path) {
    for (Slot& slot : g_slots) {
        if (slot.state.load() != k_live || path.native() != path_of(slot)) continue;
        if (claim(slot, k_live)) {
            slot.state.store(k_free);
            return;
        }
    }
}

extern "C" void remove_temporaries_and_die(int signal_number) {
    remove_live_temporaries();
    // SA_RESETHAND restored the default action; the signal is blocked until this returns, and
    // then ends the process as it would have without the handler (exit status, core dump).
    ::raise(signal_number);
}

void remove_temporaries_at_exit() { remove_live_temporaries(); }

void write_stderr(const char* text) noexcept {
    for (std::size_t left = std::strlen(text); left > 0;) {
        const ssize_t put = ::write(STDERR_FILENO, text, left);
        if (put <= 0) return;
        text += put;
        left -= static_cast<std::size_t>(put);
    }
}

/// SIGBUS from reading a mapped input file (mapped_input_at knows it) means another
/// program truncated the file while it was read: an input error like any other, exit 1. Any
/// other SIGBUS is a crash: the temporaries go, and the signal, raised again under the default
/// action (SA_RESETHAND restored it), ends the process as it would have.
extern "C" void report_shrunk_input(int signal_number, siginfo_t* info, void*) {
    remove_live_temporaries();
    const char* path = mapped_input_at(info->si_addr);
    if (path == nullptr) {
        ::raise(signal_number);  // pending until this returns (the signal is blocked in here)
        return;
    }
    write_stderr(path);
    write_stderr(": error: the file shrank while it was being read (another program truncated it) [file-unreadable]\n");
    ::_exit(1);
}

// ---- What the target is ---------------------------------------------------------------------

std::string cannot_write(const std::filesystem::path& shown, int error) {
    return "cannot write " + shown.string() + ": " + std::strerror(error);
}

enum class Kind { absent, regular, stream, directory, socket, block_device };

struct Target {
    std::filesystem::path file;  ///< the path with every symbolic link followed
    Kind kind = Kind::absent;
    struct stat status {};       ///< when it exists
    int error = 0;               ///< errno of a failed lookup (ENOENT is Kind::absent)
};

Kind kind_of(mode_t mode) {
    if (S_ISREG(mode)) return Kind::regular;
    if (S_ISDIR(mode)) return Kind::directory;
    if (S_ISSOCK(mode)) return Kind::socket;
    if (S_ISBLK(mode)) return Kind::block_device;
    return Kind::stream;  // FIFO, character device
}

/// Follows symbolic links by hand (not realpath), so a link to a file that does not exist yet
/// names where the file is to be created, as `cp` and editors treat it.
Target resolve(const std::filesystem::path& path) {
    Target t;
    t.file = path;
    for (int links = 0;; ++links) {
        struct stat st;
        if (::lstat(t.file.c_str(), &st) != 0) {
            if (errno != ENOENT) t.error = errno;
            return t;
        }
        if (!S_ISLNK(st.st_mode)) {
            t.status = st;
            t.kind = kind_of(st.st_mode);
            return t;
        }
        if (links == 40) {  // the kernel's own limit
            t.error = ELOOP;
            return t;
        }
        std::error_code ec;
        const std::filesystem::path next = std::filesystem::read_symlink(t.file, ec);
        if (ec) {
            t.error = ec.value();
            return t;
        }
        t.file = next.is_absolute() ? next : t.file.parent_path() / next;
    }
}

/// "-", /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N name an open descriptor: it is
/// written as it is (sharing its offset and append mode), not reopened through /proc.
std::optional<int> descriptor_of(const std::filesystem::path& path) {
    const std::string& text = path.native();
    if (text == "-" || text == "/dev/stdout") return STDOUT_FILENO;
    if (text == "/dev/stderr") return STDERR_FILENO;
    for (const std::string_view prefix : {std::string_view("/dev/fd/"), std::string_view("/proc/self/fd/")}) {
        if (text.size() <= prefix.size() || text.compare(0, prefix.size(), prefix) != 0) continue;
        int fd = -1;
        const char* end = text.data() + text.size();
        const auto [stop, ec] = std::from_chars(text.data() + prefix.size(), end, fd);
        if (ec == std::errc() && stop == end) return fd;
    }
    return std::nullopt;
}

std::filesystem::path folder_of(const std::filesystem::path& file) {
    return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

/// Root may write any file, so for root "read-only" means no w bit at all, as `cp -i`/`rm`
/// users expect; anyone else is asked the kernel (effective ids).
bool read_only(const Target& t) {
    if (::geteuid() == 0) return (t.status.st_mode & 0222) == 0;
    return ::faccessat(AT_FDCWD, t.file.c_str(), W_OK, AT_EACCESS) != 0 && errno == EACCES;
}

/// Why `t` may not be written; empty when it may.
std::string refusal(const std::filesystem::path& shown, const Target& t, const OutputOptions& options) {
    if (t.error != 0) return cannot_write(shown, t.error);
    switch (t.kind) {
        case Kind::directory: return "is a directory";
        case Kind::socket: return "is a socket";
        case Kind::block_device: return "is a block device";
        case Kind::regular:
            if (!options.force && read_only(t)) return "read-only file (use --force to replace it)";
            break;
        case Kind::absent:
        case Kind::stream: break;
    }
    return {};
}

// ---- Writing ----------------------------------------------------------------------------------

/// write(2) until every byte is out, again after EINTR and after a partial write. 0, or errno.
int write_all(int fd, std::string_view bytes) {
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno;
        if (n == 0) return EIO;  // not expected from a file or a pipe; never loop forever
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    return 0;
}

/// close(2), whose error can be the first report of a failed write (NFS, quotas). EINTR
/// leaves the descriptor closed on Linux, and the data was handed over.
int close_checked(int fd) { return ::close(fd) == 0 || errno == EINTR ? 0 : errno; }

/// A file bigger than the file size limit would make write(2) raise SIGXFSZ, which kills a
/// program that has not ignored it: such a write is refused before it starts.
bool over_file_size_limit(std::uint64_t size, bool or_equal) {
    struct rlimit limit;
    if (::getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return false;
    return or_equal ? size >= limit.rlim_cur : size > limit.rlim_cur;
}

/// fsync of the folder makes the rename itself durable. A folder that cannot be opened for
/// reading, or a file system that cannot sync folders, is no failure of this write.
int sync_folder(const std::filesystem::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return 0;
    int error = ::fsync(fd) == 0 || errno == EINVAL || errno == ENOTSUP ? 0 : errno;
    ::close(fd);
    return error;
}

std::filesystem::path unique_temporary(const std::filesystem::path& folder, const std::filesystem::path& target) {
    // Unique per process and call, so concurrent writers never share a temporary; the real
    // extension is kept last for tools that look at it.
    static std::atomic<unsigned> counter{0};
    // (Built with append: GCC 12 at -O3 warns falsely (-Wrestrict) on chained operator+.)
    std::string name(1, '.');
    name.append(target.filename().string());
    name.append(".tmp");
    name.append(std::to_string(::getpid()));
    name.append("-");
    name.append(std::to_string(counter++));
    name.append(target.extension().string());
    return folder / name;
}

/// Creates a new temporary beside `target`, registered for cleanup; -1 and errno on failure.
int create_temporary(const std::filesystem::path& target, mode_t mode, std::filesystem::path& tmp) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        tmp = unique_temporary(folder_of(target), target);
        // Registered before it exists, so no signal can come between creating and registering.
        register_temporary(tmp);
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
        if (fd >= 0) return fd;
        const int error = errno;
        unregister_temporary(tmp);
        errno = error;
        if (error != EEXIST) return -1;  // EEXIST: left by an earlier process of the same pid
    }
    return -1;
}

std::string replace_file(const std::filesystem::path& shown, const Target& t, std::string_view bytes) {
    const bool existing = t.kind == Kind::regular;
    std::filesystem::path tmp;
    // A new file gets 0666 minus the umask, as any program's; a replaced one keeps its mode.
    const int fd = create_temporary(t.file, existing ? 0600 : 0666, tmp);
    if (fd < 0) return cannot_write(shown, errno);
    int error = write_all(fd, bytes);
    if (error == 0 && existing && ::fchmod(fd, t.status.st_mode & 0777) != 0) error = errno;
    if (error == 0 && ::fsync(fd) != 0) error = errno;
    if (const int closed = close_checked(fd); error == 0) error = closed;
    if (error == 0 && ::rename(tmp.c_str(), t.file.c_str()) != 0) error = errno;
    if (error != 0) ::unlink(tmp.c_str());
    unregister_temporary(tmp);
    if (error == 0) error = sync_folder(folder_of(t.file));
    return error == 0 ? std::string() : cannot_write(shown, error);
}

std::string write_descriptor(const std::filesystem::path& shown, int fd, std::string_view bytes) {
    if (fd == STDOUT_FILENO) std::fflush(stdout);  // what the program printed comes first
    const int error = write_all(fd, bytes);
    return error == 0 ? std::string() : cannot_write(shown, error);
}

std::string write_stream(const std::filesystem::path& shown, const Target& t, std::string_view bytes) {
    // A FIFO blocks here until a reader opens it, as it does for any writer.
    const int fd = ::open(t.file.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) return cannot_write(shown, errno);
    int error = write_all(fd, bytes);
    if (const int closed = close_checked(fd); error == 0) error = closed;
    return error == 0 ? std::string() : cannot_write(shown, error);
}

}  // namespace

std::string check_output_target(const std::filesystem::path& path, const OutputOptions& options) {
    if (descriptor_of(path)) return {};
    const Target t = resolve(path);
    if (std::string why = refusal(path, t, options); !why.empty()) return why;
    if (t.kind != Kind::absent && t.kind != Kind::regular) return {};
    // The temporary is created in the folder and renamed there: it must exist and be writable.
    if (::faccessat(AT_FDCWD, folder_of(t.file).c_str(), W_OK | X_OK, AT_EACCESS) != 0) return cannot_write(path, errno);
    return {};
}

std::string write_file_atomically(const std::filesystem::path& path, std::string_view bytes, const OutputOptions& options) {
    if (const std::optional<int> fd = descriptor_of(path)) return write_descriptor(path, *fd, bytes);
    const Target t = resolve(path);
    if (std::string why = refusal(path, t, options); !why.empty()) return why;
    if (t.kind == Kind::stream) return write_stream(path, t, bytes);
    if (over_file_size_limit(bytes.size(), /*or_equal=*/false)) return cannot_write(path, EFBIG);
    return replace_file(path, t, bytes);
}

// ---- A file written piece by piece ---------------------------------------------------------

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!temporary_.empty()) {
        ::unlink(temporary_.c_str());
        unregister_temporary(temporary_);
        temporary_.clear();
    }
}

void AtomicFile::abandon() noexcept {
    discard();
    open_ = false;
}

std::string AtomicFile::open(const std::filesystem::path& path, const OutputOptions& options) {
    discard();
    shown_ = path;
    error_.clear();
    held_.clear();
    written_ = 0;
    open_ = true;
    if (const std::optional<int> fd = descriptor_of(path)) {
        stream_ = true;
        stream_fd_ = *fd;
        return {};
    }
    stream_fd_ = -1;
    const Target t = resolve(path);
    if (std::string why = refusal(path, t, options); !why.empty()) return error_ = why;
    target_ = t.file;
    stream_ = t.kind == Kind::stream;
    if (stream_) return {};
    existing_ = t.kind == Kind::regular;
    mode_ = static_cast<unsigned>(t.status.st_mode & 0777);
    // As replace_file: a new file gets 0666 minus the umask, a replaced one keeps its mode.
    fd_ = create_temporary(t.file, existing_ ? 0600 : 0666, temporary_);
    if (fd_ < 0) {
        temporary_.clear();  // create_temporary unregistered it
        return error_ = cannot_write(path, errno);
    }
    return {};
}

std::string AtomicFile::write(std::string_view bytes) {
    if (!open_) return "cannot write: no file is open";
    if (!error_.empty()) return error_;
    if (stream_) {
        held_.append(bytes);
        return {};
    }
    written_ += bytes.size();
    int error = over_file_size_limit(written_, /*or_equal=*/false) ? EFBIG : write_all(fd_, bytes);
    if (error == 0) return {};
    discard();
    return error_ = cannot_write(shown_, error);
}

std::string AtomicFile::commit() {
    if (!open_) return "cannot write: no file is open";
    if (!error_.empty()) return error_;
    open_ = false;
    if (stream_) {
        if (stream_fd_ >= 0) return error_ = write_descriptor(shown_, stream_fd_, held_);
        Target t;
        t.file = target_;
        return error_ = write_stream(shown_, t, held_);
    }
    int error = 0;
    if (existing_ && ::fchmod(fd_, static_cast<mode_t>(mode_)) != 0) error = errno;
    if (error == 0 && ::fsync(fd_) != 0) error = errno;
    const int closed = close_checked(fd_);
    fd_ = -1;
    if (error == 0) error = closed;
    if (error == 0 && ::rename(temporary_.c_str(), target_.c_str()) != 0) error = errno;
    if (error != 0) {
        discard();
        return error_ = cannot_write(shown_, error);
    }
    unregister_temporary(temporary_);
    temporary_.clear();
    error = sync_folder(folder_of(target_));
    return error == 0 ? std::string() : (error_ = cannot_write(shown_, error));
}

void install_cleanup_on_signal() {
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_die;
    action.sa_flags = SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    const int fatal[] = {SIGHUP, SIGINT, SIGQUIT, SIGTERM};
    for (const int s : fatal) sigaddset(&action.sa_mask, s);
    for (const int s : fatal) {
        struct sigaction old {};
        if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler != SIG_IGN) ::sigaction(s, &action, nullptr);
    }
    struct sigaction bus {};
    bus.sa_sigaction = report_shrunk_input;
    bus.sa_flags = SA_SIGINFO | SA_RESETHAND;
    sigemptyset(&bus.sa_mask);
    ::sigaction(SIGBUS, &bus, nullptr);
    ::signal(SIGXFSZ, SIG_IGN);
    static std::once_flag at_exit;
    std::call_once(at_exit, [] { std::atexit(remove_temporaries_at_exit); });
}

namespace {

/// The PID of a temporary's name `.NAME.tmpPID-N.EXT`, or 0 when the name is not one.
long temporary_pid(const std::string& name) {
    if (name.size() < 2 || name[0] != '.') return 0;
    const std::size_t tmp = name.rfind(".tmp");
    if (tmp == std::string::npos || tmp < 2) return 0;
    const std::string target = name.substr(1, tmp - 1);
    const std::string ext = std::filesystem::path(target).extension().string();
    const std::string rest = name.substr(tmp + 4);  // PID-N.EXT
    if (rest.size() < ext.size() || rest.compare(rest.size() - ext.size(), ext.size(), ext) != 0) return 0;
    const std::string numbers = rest.substr(0, rest.size() - ext.size());  // PID-N
    const std::size_t dash = numbers.find('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 == numbers.size()) return 0;
    long pid = 0;
    unsigned long serial = 0;
    const char* first = numbers.data();
    const char* end = first + numbers.size();
    const auto [pid_end, pid_ec] = std::from_chars(first, first + dash, pid);
    const auto [serial_end, serial_ec] = std::from_chars(first + dash + 1, end, serial);
    if (pid_ec != std::errc() || pid_end != first + dash || serial_ec != std::errc() || serial_end != end) return 0;
    return pid > 0 ? pid : 0;
}

/// No process has this PID (a process of another user is alive too: EPERM).
bool process_gone(long pid) { return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

}  // namespace

std::vector<StaleTemporary> stale_temporaries(const std::filesystem::path& folder) {
    std::vector<StaleTemporary> stale;
    std::error_code ec;
    const std::filesystem::path dir = folder.empty() ? std::filesystem::path(".") : folder;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const long pid = temporary_pid(name);
        if (pid == 0 || pid == static_cast<long>(::getpid()) || !process_gone(pid)) continue;
        std::error_code type_ec;
        if (!it->is_regular_file(type_ec)) continue;
        stale.push_back({folder.empty() ? std::filesystem::path(name) : folder / name, pid});
    }
    std::sort(stale.begin(), stale.end(), [](const StaleTemporary& a, const StaleTemporary& b) { return a.file < b.file; });
    return stale;
}


std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
    const Target t = resolve(path);
    const bool stream = descriptor_of(path) || t.kind == Kind::stream;
    // A stream's folder (/dev, ...) is no place for a file; the final rename is atomic only
    // within one file system, which is why everything else goes beside its target.
    std::error_code ec;
    const std::filesystem::path folder = stream ? std::filesystem::temp_directory_path(ec) : folder_of(t.file);
    const std::filesystem::path tmp = unique_temporary(folder, path);
    register_temporary(tmp);
    return tmp;
}

std::string commit_temporary(const std::filesystem::path& tmp, const std::filesystem::path& path,
                             const OutputOptions& options) {
    constexpr std::uint64_t k_max_bytes = std::uint64_t{1} << 36;
    std::string bytes, message, error;
    if (read_whole_file(tmp, k_max_bytes, bytes, message) != ReadStatus::ok) {
        error = "cannot write " + path.string() + ": " + message;
    } else if (over_file_size_limit(bytes.size(), /*or_equal=*/true)) {
        error = cannot_write(path, EFBIG);  // the writer's writes stopped at the limit unnoticed
    } else {
        // While the temporary still takes its space: a disk that filled up under a writer that
        // did not check its writes is still full for this copy.
        error = write_file_atomically(path, bytes, options);
    }
    ::unlink(tmp.c_str());
    unregister_temporary(tmp);
    return error;
}


}  // namespace mmm::core

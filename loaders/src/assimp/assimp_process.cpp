// Running mmm-assimp-read and reading its reply (assimp_process.hpp).
//
// The reader is started with posix_spawn: argv only (no shell), an empty environment, stdin
// /dev/null, stdout and stderr pipes, every other descriptor closed, signals at their defaults.
// Its reply is read as it arrives, every count checked before anything is allocated for it
// (assimp_wire.cpp), while stderr is drained into a bounded buffer so that neither pipe can stall
// the other. Then the process is reaped, and how it ended decides the outcome: a complete reply
// and exit 0 is the scene; the out-of-memory exit is the memory cap; SIGXCPU (or SIGKILL after
// the CPU cap, or mmm's own SIGKILL after the wall-time cap) is the time cap; any other signal is
// a crash. A reply that breaks the wire is refused whatever the exit, and the reader is killed
// rather than waited for.
#include "assimp/assimp_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

#include "mmm/core/module.hpp"

namespace mmm::loaders::detail {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* k_program = "mmm-assimp-read";
/// How much of the reader's stderr is kept for a message.
constexpr std::size_t k_max_stderr_bytes = 4096;

/// The reader's path, or "" with `why` naming the folders searched.
fs::path find_program(std::string& why) {
    std::string searched;
    for (const fs::path& folder : core::module_folders()) {  // where the modules are, too
        const fs::path file = folder / k_program;
        if (::access(file.c_str(), X_OK) == 0) return file;
        searched += (searched.empty() ? "" : ", ") + folder.string();
    }
    why = std::string(k_program) + " was not found in " + searched + "; install mmm with it, or set MMM_MODULE_DIR to its folder";
    return {};
}

/// A descriptor closed when it goes.
class Fd {
public:
    Fd() = default;
    explicit Fd(int fd) : fd_(fd) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() { reset(); }
    int get() const { return fd_; }
    void reset(int fd = -1) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = fd;
    }

private:
    int fd_ = -1;
};

struct Child {
    pid_t pid = -1;
    Fd out, err;
};

std::vector<std::string> arguments(const fs::path& program, const std::string& file, const mmm_assimp_limits& limits,
                                   const AssimpCaps& caps) {
    const auto n = [](std::uint64_t v) { return std::to_string(v); };
    return {program.string(),  "--wire",          n(assimp_wire::k_version),   "--memory-bytes", n(caps.memory_bytes),
            "--cpu-seconds",   n(caps.cpu_seconds), "--max-file-bytes",          n(limits.max_file_bytes),
            "--max-vertices",  n(limits.max_vertices), "--max-triangles",        n(limits.max_triangles),
            "--max-materials", n(limits.max_materials), "--root",                limits.root, file};
}

/// Starts the reader; false with `why` when it cannot be.
bool spawn(const std::vector<std::string>& args, Child& child, std::string& why) {
    int out[2], err[2];
    if (::pipe2(out, O_CLOEXEC) != 0) {
        why = std::string("cannot make a pipe: ") + std::strerror(errno);
        return false;
    }
    child.out.reset(out[0]);
    Fd out_write(out[1]);
    if (::pipe2(err, O_CLOEXEC) != 0) {
        why = std::string("cannot make a pipe: ") + std::strerror(errno);
        return false;
    }
    child.err.reset(err[0]);
    Fd err_write(err[1]);
    ::fcntl(child.out.get(), F_SETPIPE_SZ, 1 << 20);  // fewer switches for a large scene; a smaller pipe works too

    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&files, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&files, err[1], STDERR_FILENO);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
    posix_spawn_file_actions_addclosefrom_np(&files, STDERR_FILENO + 1);  // (mmm's own are close-on-exec too)
#endif
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none, every;
    sigemptyset(&none);
    sigfillset(&every);
    sigdelset(&every, SIGKILL);
    sigdelset(&every, SIGSTOP);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &every);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    char* no_environment[] = {nullptr};
    const int status = ::posix_spawn(&child.pid, argv[0], &files, &attributes, argv.data(), no_environment);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attributes);
    if (status != 0) {
        why = std::string(k_program) + " cannot be started: " + std::strerror(status);
        child.pid = -1;
        return false;
    }
    return true;
}

/// The reader's stdout as a wire source, until a deadline; its stderr is kept meanwhile.
class ChildSource final : public assimp_wire::Source {
public:
    ChildSource(Child& child, Clock::time_point deadline) : child_(child), deadline_(deadline) {}

    bool read(void* data, std::size_t size) override {
        auto* p = static_cast<char*>(data);
        while (size > 0) {
            if (!wait_for_output()) return false;
            const ssize_t n = ::read(child_.out.get(), p, size);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                ended_ = true;
                return false;
            }
            p += n;
            size -= static_cast<std::size_t>(n);
        }
        return true;
    }
    bool at_end() override {
        char byte = 0;
        return !read(&byte, 1) && ended_;
    }
    /// Reads stderr to its end (the reader has exited, or is about to), until the deadline.
    void finish_stderr() {
        while (child_.err.get() >= 0 && !late()) {
            pollfd fd{child_.err.get(), POLLIN, 0};
            if (::poll(&fd, 1, milliseconds_left()) > 0) drain_stderr();
        }
    }
    bool timed_out() const { return timed_out_; }
    const std::string& stderr_text() const { return stderr_; }

private:
    /// Polls until stdout has bytes (or its end), keeping stderr flowing; false past the deadline.
    bool wait_for_output() {
        for (;;) {
            if (late()) {
                timed_out_ = true;
                return false;
            }
            pollfd fds[2] = {{child_.out.get(), POLLIN, 0}, {child_.err.get(), POLLIN, 0}};
            const int ready = ::poll(fds, child_.err.get() >= 0 ? 2 : 1, milliseconds_left());
            if (ready < 0 && errno != EINTR) return false;
            if (ready <= 0) continue;
            if (child_.err.get() >= 0 && fds[1].revents != 0) drain_stderr();
            if (fds[0].revents != 0) return true;
        }
    }
    void drain_stderr() {
        char chunk[4096];
        const ssize_t n = ::read(child_.err.get(), chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) return;
        if (n <= 0) {
            child_.err.reset();
            return;
        }
        stderr_.append(chunk, std::min(static_cast<std::size_t>(n), k_max_stderr_bytes - std::min(k_max_stderr_bytes, stderr_.size())));
    }
    bool late() const { return Clock::now() >= deadline_; }
    int milliseconds_left() const {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
        return static_cast<int>(std::clamp<long long>(left + 1, 0, 60'000));
    }

    Child& child_;
    Clock::time_point deadline_;
    std::string stderr_;
    bool ended_ = false, timed_out_ = false;
};

struct Ending {
    int status = 0;
    double cpu_seconds = 0.0;
    bool killed_by_mmm = false;  ///< mmm sent SIGKILL (past the wall-time deadline)
};

/// Waits for the reader to end; past the deadline (or at once when `kill_now`) it is killed first.
Ending reap(pid_t pid, Clock::time_point deadline, bool kill_now) {
    Ending e;
    rusage usage{};
    if (kill_now) ::kill(pid, SIGKILL);
    for (;;) {
        const pid_t done = ::wait4(pid, &e.status, kill_now || e.killed_by_mmm ? 0 : WNOHANG, &usage);
        if (done == pid) break;
        if (done < 0 && errno != EINTR) break;
        if (done == 0 && Clock::now() >= deadline) {
            ::kill(pid, SIGKILL);
            e.killed_by_mmm = true;
        } else if (done == 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }
    e.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                    static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
    return e;
}

/// Whole MiB, rounded down: "needs more than N MiB" stays true.
std::string mib(std::uint64_t bytes) { return std::to_string(bytes >> 20); }

std::string signal_name(int signal) {
    const char* abbreviation = ::sigabbrev_np(signal);
    return "signal " + std::to_string(signal) + (abbreviation != nullptr ? std::string(", SIG") + abbreviation : std::string());
}

/// The first line of the reader's stderr, bounded, for a message.
std::string first_line(const std::string& text) {
    const std::string line = text.substr(0, text.find('\n'));
    return line.empty() ? std::string("it wrote nothing on stderr") : "\"" + core::bounded(line, 200) + "\"";
}

/// What the reader's ending means, when no complete reply came.
ReaderFailure failure_of(const Ending& e, const AssimpCaps& caps, const std::string& by, const std::string& stderr_text,
                         const std::string& reply_why) {
    using core::DiagCode;
    const std::string cpu_cap = std::to_string(caps.cpu_seconds);
    if (e.killed_by_mmm)
        return {DiagCode::too_large, by + ": did not finish reading the file within " + std::to_string(caps.wall_seconds) +
                                         " s (four times its CPU-time cap, ObjOptions::limits.max_assimp_cpu_seconds)"};
    if (WIFSIGNALED(e.status)) {
        const int signal = WTERMSIG(e.status);
        if (signal == SIGXCPU || (signal == SIGKILL && e.cpu_seconds >= static_cast<double>(caps.cpu_seconds)))
            return {DiagCode::too_large, by + ": used more than " + cpu_cap + " s of CPU time reading the file, its cap " +
                                             "(ObjOptions::limits.max_assimp_cpu_seconds)"};
        return {DiagCode::malformed_statement, by + " crashed while reading the file (" + signal_name(signal) + ")"};
    }
    const int code = WIFEXITED(e.status) ? WEXITSTATUS(e.status) : -1;
    if (code == assimp_wire::k_exit_out_of_memory) {
        const std::string whose = caps.memory_from_process ? "this process's address-space cap (mmm --max-memory)"
                                                           : "its cap (ObjOptions::limits.max_assimp_memory_bytes)";
        return {DiagCode::too_large, by + ": needs more than " + mib(caps.memory_bytes) + " MiB of memory to read the file, " + whose};
    }
    if (code == assimp_wire::k_exit_usage)
        return {DiagCode::format_unavailable, std::string(k_program) + " refused to run: " + first_line(stderr_text)};
    if (code != 0)
        return {DiagCode::malformed_statement, by + ": the reader failed (exit status " + std::to_string(code) + "; " +
                                                   first_line(stderr_text) + ")"};
    return {DiagCode::malformed_statement, std::string(k_program) + " sent a malformed reply: " + reply_why};
}

}  // namespace

bool run_assimp_reader(const std::string& file, const mmm_assimp_limits& limits, const AssimpCaps& caps,
                       assimp_wire::Reply& reply, ReaderFailure& failure) {
    std::string why;
    const fs::path program = find_program(why);
    Child child;
    if (program.empty() || !spawn(arguments(program, file, limits, caps), child, why)) {
        failure = {core::DiagCode::format_unavailable, why};
        return false;
    }
    const Clock::time_point deadline = Clock::now() + std::chrono::seconds(caps.wall_seconds);
    ChildSource source(child, deadline);
    const assimp_wire::Bounds bounds{limits.max_vertices, limits.max_triangles, limits.max_materials};
    assimp_wire::ReadResult read = assimp_wire::read_opening(source, reply);
    if (read.ok()) read = assimp_wire::read_scene(source, bounds, reply);
    // A reply cut short is explained by how the reader ended; one that breaks the wire is refused
    // as it is, and the reader is not waited for.
    const bool wire_broken = !read.ok() && read.status != assimp_wire::ReadStatus::truncated && !source.timed_out();
    if (!wire_broken) source.finish_stderr();
    const Ending ending = reap(child.pid, deadline, wire_broken || source.timed_out());
    const std::string by = reply.importer.empty() ? "assimp" : "assimp (" + reply.importer + ")";
    if (read.ok() && WIFEXITED(ending.status) && WEXITSTATUS(ending.status) == 0) return true;
    if (wire_broken) {
        failure = read.status == assimp_wire::ReadStatus::over_limit
                      ? ReaderFailure{core::DiagCode::too_large, std::string(k_program) + " sent a scene over the limits: " + read.why}
                      : ReaderFailure{core::DiagCode::malformed_statement, std::string(k_program) + " sent a malformed reply: " + read.why};
        return false;
    }
    Ending judged = ending;
    judged.killed_by_mmm = ending.killed_by_mmm || source.timed_out();
    failure = failure_of(judged, caps, by, source.stderr_text(), read.why);
    return false;
}

}  // namespace mmm::loaders::detail

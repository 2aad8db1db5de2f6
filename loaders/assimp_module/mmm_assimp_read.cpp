// mmm-assimp-read: reads one mesh file with assimp (mmm_assimp.h) in a process of its own and
// writes the flat scene to its stdout (assimp_wire.hpp). mmm::loaders starts it
// (src/assimp/assimp_process.cpp); it is not a command for people, so its arguments are all
// required and their errors terse:
//
//   mmm-assimp-read --wire V --memory-bytes N --cpu-seconds N --max-file-bytes N
//                   --max-vertices N --max-triangles N --max-materials N --root DIR FILE
//
// Before assimp runs, the process caps itself: its address space (RLIMIT_AS, soft and hard, so
// assimp cannot raise it), its CPU time (RLIMIT_CPU: SIGXCPU at N s, SIGKILL a second later),
// the files it may write (RLIMIT_FSIZE 0, with SIGXFSZ ignored so a write fails instead) and
// core dumps (none). An allocation that fails under the cap ends the process at once with
// k_exit_out_of_memory: assimp would turn it into a message, or carry on with half a scene.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <string_view>

#include "assimp_wire.hpp"
#include "mmm_assimp.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MMM_READER_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define MMM_READER_UNDER_ASAN 1
#endif

namespace {

using namespace mmm::assimp_wire;

struct Arguments {
    std::uint64_t wire = 0, memory_bytes = 0, cpu_seconds = 0;
    mmm_assimp_limits limits{};
    std::string root;
    const char* file = nullptr;
};

bool number(std::string_view text, std::uint64_t& value) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size();
}

bool parse(int argc, char** argv, Arguments& a, std::string& why) {
    struct Option {
        const char* name;
        std::uint64_t* value;
    };
    const Option options[] = {{"--wire", &a.wire},
                              {"--memory-bytes", &a.memory_bytes},
                              {"--cpu-seconds", &a.cpu_seconds},
                              {"--max-file-bytes", &a.limits.max_file_bytes},
                              {"--max-vertices", &a.limits.max_vertices},
                              {"--max-triangles", &a.limits.max_triangles},
                              {"--max-materials", &a.limits.max_materials}};
    unsigned seen = 0;
    bool have_root = false;
    int i = 1;
    for (; i + 1 < argc && std::string_view(argv[i]).starts_with("--"); i += 2) {
        const std::string_view name = argv[i];
        if (name == "--root") {
            a.root = argv[i + 1];
            have_root = true;
            continue;
        }
        bool known = false;
        for (unsigned k = 0; k < std::size(options); ++k) {
            if (name != options[k].name) continue;
            known = true;
            seen |= 1u << k;
            if (!number(argv[i + 1], *options[k].value)) {
                why = std::string(name) + " takes a number, not '" + argv[i + 1] + "'";
                return false;
            }
        }
        if (!known) {
            why = "unknown option " + std::string(name);
            return false;
        }
    }
    if (seen != (1u << std::size(options)) - 1 || !have_root || i + 1 != argc) {
        why = "usage: mmm-assimp-read --wire V --memory-bytes N --cpu-seconds N --max-file-bytes N --max-vertices N "
              "--max-triangles N --max-materials N --root DIR FILE";
        return false;
    }
    if (a.wire != k_version) {
        why = "wire version " + std::to_string(a.wire) + " asked, this reader writes " + std::to_string(k_version) +
              " (it belongs to another version of mmm)";
        return false;
    }
    a.file = argv[i];
    a.limits.root = a.root.c_str();
    return true;
}

/// Sets a resource's soft and hard limit to `value`, or to the hard limit already there when
/// that is lower.
bool cap(int resource, rlim_t soft, rlim_t hard) {
    rlimit now{};
    if (::getrlimit(resource, &now) == 0 && now.rlim_max != RLIM_INFINITY) {
        hard = std::min(hard, now.rlim_max);
        soft = std::min(soft, hard);
    }
    const rlimit wanted{soft, hard};
    return ::setrlimit(resource, &wanted) == 0;
}

bool apply_caps(const Arguments& a, std::string& why) {
    ::signal(SIGXFSZ, SIG_IGN);
    bool ok = cap(RLIMIT_CORE, 0, 0) && cap(RLIMIT_FSIZE, 0, 0) &&
              cap(RLIMIT_CPU, static_cast<rlim_t>(a.cpu_seconds), static_cast<rlim_t>(a.cpu_seconds + 1));
#ifndef MMM_READER_UNDER_ASAN
    // (A sanitizer build maps terabytes of shadow memory: it runs without the address-space cap.)
    ok = ok && cap(RLIMIT_AS, static_cast<rlim_t>(a.memory_bytes), static_cast<rlim_t>(a.memory_bytes));
#endif
    if (!ok) why = std::string("cannot set a resource limit: ") + std::strerror(errno);
    return ok;
}

[[noreturn]] void out_of_memory() { ::_exit(k_exit_out_of_memory); }

/// stdout, written in blocks of 1 MiB.
class StdoutSink final : public Sink {
public:
    bool write(const void* data, std::size_t size) override {
        const char* p = static_cast<const char*>(data);
        while (size > 0) {
            if (used_ == sizeof buffer_ && !flush()) return false;
            const std::size_t n = std::min(size, sizeof buffer_ - used_);
            std::memcpy(buffer_ + used_, p, n);
            used_ += n;
            p += n;
            size -= n;
        }
        return true;
    }
    bool flush() {
        for (std::size_t done = 0; done < used_;) {
            const ssize_t n = ::write(STDOUT_FILENO, buffer_ + done, used_ - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return false;
            done += static_cast<std::size_t>(n);
        }
        used_ = 0;
        return true;
    }

private:
    char buffer_[1 << 20];
    std::size_t used_ = 0;
};

StdoutSink out;  // static storage: the buffer is not on the stack

}  // namespace

int main(int argc, char** argv) {
    Arguments a;
    std::string why;
    if (!parse(argc, argv, a, why) || !apply_caps(a, why)) {
        std::fprintf(stderr, "mmm-assimp-read: %s\n", why.c_str());
        return k_exit_usage;
    }
    std::set_new_handler(out_of_memory);
    if (!write_opening(out, mmm_assimp_importer_name(a.file)) || !out.flush()) ::_exit(k_exit_write_failed);
    const mmm_assimp_scene* scene = mmm_assimp_read(a.file, &a.limits);
    const bool written = write_scene(out, *scene) && out.flush();
    // The process ends here: nothing is released, no destructor of assimp's runs.
    ::_exit(written ? 0 : k_exit_write_failed);
}

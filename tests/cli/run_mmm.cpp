// See run_mmm.hpp.
#include "run_mmm.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mmm::test {

namespace {

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

RunResult run_mmm(const std::vector<std::string>& args, const std::filesystem::path& cwd, const RunLimits& limits) {
    TempDir capture;
    const std::string out_path = (capture / "stdout").string(), err_path = (capture / "stderr").string();
    std::vector<std::string> argv_strings{MMM_EXE};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : argv_strings) argv.push_back(s.data());
    argv.push_back(nullptr);

    const pid_t pid = fork();
    if (pid == 0) {
        // Child: only async-signal-safe calls until exec.
        const int in = open("/dev/null", O_RDONLY);
        const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (in < 0 || out < 0 || err < 0 || chdir(cwd.c_str()) != 0) _exit(127);
        if (limits.address_space != 0) {
            const rlimit limit{limits.address_space, limits.address_space};
            if (setrlimit(RLIMIT_AS, &limit) != 0) _exit(127);
        }
        dup2(in, 0);
        dup2(out, 1);
        dup2(err, 2);
        execv(argv[0], argv.data());
        _exit(127);
    }
    RunResult result;
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) != pid) return result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = slurp(out_path);
    result.err = slurp(err_path);
    return result;
}

TempDir::TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "mmm-cli-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

void write_text(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

std::string read_text(const std::filesystem::path& path) { return slurp(path); }

std::vector<std::string> list_dir(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string pixel_hash(const loaders::Image& image) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&h](const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            h ^= p[i];
            h *= 1099511628211ull;
        }
    };
    mix(&image.width, sizeof image.width);
    mix(&image.height, sizeof image.height);
    mix(image.rgba.data(), image.rgba.size() * sizeof(float));
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
}

std::string pixel_hash(const std::filesystem::path& image_file) {
    const loaders::ImageResult result = loaders::read_image(image_file);
    return result.ok() ? pixel_hash(result.image) : "unreadable";
}

std::vector<loaders::Diagnostic> loader_diagnostics(const std::string& obj_path, const std::filesystem::path& cwd) {
    const std::filesystem::path before = std::filesystem::current_path();
    std::filesystem::current_path(cwd);  // so the file names read exactly as the CLI's
    loaders::ObjResult result = loaders::read_obj(obj_path);
    std::filesystem::current_path(before);
    return std::move(result.diagnostics);
}

std::string loader_stderr(const std::string& obj_path, const std::filesystem::path& cwd) {
    std::string text;
    for (const loaders::Diagnostic& d : loader_diagnostics(obj_path, cwd)) text += loaders::format_diagnostic(d) + "\n";
    return text;
}

std::filesystem::path data_dir() { return MMM_CLI_DATA; }

}  // namespace mmm::test

#pragma once
// Runs a shell command and captures its standard output and exit code (tests only).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace mmm::test {

struct Output {
    int exit_code = -1;  ///< the process's exit status, -1 if it did not exit normally
    std::string text;    ///< everything it wrote to stdout (add 2>&1 to the command for stderr)
};

inline Output run(const std::string& command) {
    Output out;
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return out;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.text.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
    return out;
}

/// 'path' for the shell (test paths never contain a single quote). Built by appending: GCC 12
/// at -O3 reports a false -Wrestrict on "'" + s + "'".
inline std::string quoted(const std::filesystem::path& path) {
    std::string s;
    s.reserve(path.native().size() + 2);
    s.push_back('\'');
    s.append(path.native());
    s.push_back('\'');
    return s;
}

}  // namespace mmm::test

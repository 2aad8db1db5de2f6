#pragma once
// The corpus folders the replay tests read: tests/fuzz/corpus/<kind>/ (MMM_FUZZ_CORPUS is set by
// tests/fuzz/CMakeLists.txt), listed in name order so a failure always names the same file first.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace mmm::fuzz_corpus {

inline std::vector<std::filesystem::path> corpus_files(const char* kind) {
    std::vector<std::filesystem::path> out;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(MMM_FUZZ_CORPUS) / kind))
        if (entry.is_regular_file()) out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

inline std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace mmm::fuzz_corpus

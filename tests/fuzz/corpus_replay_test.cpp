// Replays every file of tests/fuzz/corpus/obj and corpus/mtl (seeds and the inputs that once
// broke the parsers) through the fuzz checks in the regular build, so a regression fails CTest
// even where libFuzzer is not available.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "fuzz_check.hpp"

namespace mmm::loaders {
namespace {

std::vector<std::filesystem::path> files_in(const char* folder) {
    std::vector<std::filesystem::path> out;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(MMM_FUZZ_CORPUS) / folder))
        if (entry.is_regular_file()) out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(FuzzCorpus, ObjInputsKeepTheirInvariants) {
    const auto files = files_in("obj");
    EXPECT_GE(files.size(), 10u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        fuzz::check_obj(read_bytes(path));
    }
}

TEST(FuzzCorpus, MtlInputsKeepTheirInvariants) {
    const auto files = files_in("mtl");
    EXPECT_GE(files.size(), 5u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        fuzz::check_mtl(read_bytes(path));
    }
}

}  // namespace
}  // namespace mmm::loaders

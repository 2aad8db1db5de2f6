// Replays every file of tests/fuzz/corpus/pic (the decoder's test files as seeds, and every input
// that once broke it) through the fuzz checks in the regular build.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_pic_check.hpp"

namespace mmm::loaders {
namespace {

TEST(FuzzCorpus, PicInputsKeepTheirInvariants) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(MMM_FUZZ_CORPUS) / "pic"))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    EXPECT_GE(files.size(), 7u);
    std::size_t decoded = 0;
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        std::ifstream in(path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        fuzz::check_pic(bytes);
        detail::PicImage image;
        decoded += detail::decode_softimage_pic(bytes, std::uint64_t{1} << 16, image).status == detail::PicStatus::ok;
    }
    // The seven seeds are valid files; the checks above would pass on a decoder that refuses
    // everything, so count the successes too.
    EXPECT_GE(decoded, 7u);
}

}  // namespace
}  // namespace mmm::loaders

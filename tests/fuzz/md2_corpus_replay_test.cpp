// Replays every file of tests/fuzz/corpus/md2, corpus/md3, corpus/mdl and corpus/pcx (the seeds
// make_md2_pcx_seeds.py and make_mdl_seeds.py write, and every input that once broke a reader)
// through the fuzz checks in the regular build.
#include <gtest/gtest.h>

#include "corpus_files.hpp"
#include "fuzz_md2_check.hpp"
#include "fuzz_md3_check.hpp"
#include "fuzz_mdl_check.hpp"
#include "md3_builder.hpp"
#include "mdl_builder.hpp"

namespace mmm::loaders {
namespace {

TEST(FuzzCorpus, Md2InputsKeepTheirInvariants) {
    const std::vector<std::filesystem::path> files = fuzz_corpus::corpus_files("md2");
    EXPECT_GE(files.size(), 4u);
    std::size_t decoded = 0;
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        const std::string bytes = fuzz_corpus::read_bytes(path);
        fuzz::check_md2(bytes);
        decoded += parse_md2(bytes, path.filename().string()).ok();
    }
    // The four seeds are valid files; the checks would pass on a reader that refuses everything.
    EXPECT_GE(decoded, 4u);
}

TEST(FuzzCorpus, Md3InputsKeepTheirInvariants) {
    const std::vector<std::filesystem::path> files = fuzz_corpus::corpus_files("md3");
    EXPECT_GE(files.size(), 2u);
    std::size_t decoded = 0;
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        const std::string bytes = fuzz_corpus::read_bytes(path);
        fuzz::check_md3(bytes);
        decoded += parse_md3(bytes, path.filename().string()).ok();
    }
    EXPECT_GE(decoded, 2u);  // the seeds are valid files
}

TEST(FuzzCorpus, MdlInputsKeepTheirInvariants) {
    const std::vector<std::filesystem::path> files = fuzz_corpus::corpus_files("mdl");
    EXPECT_GE(files.size(), 3u);
    std::size_t decoded = 0;
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        const std::string bytes = fuzz_corpus::read_bytes(path);
        fuzz::check_mdl(bytes);
        decoded += parse_mdl(bytes, path.filename().string()).ok();
    }
    // The three seeds are valid files; the checks would pass on a reader that refuses everything.
    EXPECT_GE(decoded, 3u);
}

/// seed-flag.mdl is the flag model mdl_builder.hpp builds, with one pose: make_mdl_seeds.py and
/// the builder write the same bytes.
TEST(FuzzCorpus, MdlFlagSeedIsTheBuildersFlag) {
    const std::string seed = fuzz_corpus::read_bytes(std::filesystem::path(MMM_FUZZ_CORPUS) / "mdl" / "seed-flag.mdl");
    EXPECT_EQ(seed, test::build_mdl(test::flag_spec({0})).bytes);
}

/// seed-rising_box.md3 is the loaders tests' rising box (md3_builder.hpp), four frames.
TEST(FuzzCorpus, Md3BoxSeedIsTheBuildersBox) {
    const std::string seed = fuzz_corpus::read_bytes(std::filesystem::path(MMM_FUZZ_CORPUS) / "md3" / "seed-rising_box.md3");
    EXPECT_EQ(seed, test::build_md3({"rise1", "rise2", "rise3", "fall1"}, {test::rising_box({0, 32, 64, 16})}).bytes);
}

TEST(FuzzCorpus, PcxInputsKeepTheirInvariants) {
    const std::vector<std::filesystem::path> files = fuzz_corpus::corpus_files("pcx");
    EXPECT_GE(files.size(), 5u);
    std::size_t decoded = 0;
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        const std::string bytes = fuzz_corpus::read_bytes(path);
        fuzz::check_pcx(bytes);
        imageio::detail::PcxImage image;
        decoded += imageio::detail::decode_pcx(bytes, std::uint64_t{1} << 16, image).status == imageio::detail::PcxStatus::ok;
    }
    EXPECT_GE(decoded, 5u);
}

}  // namespace
}  // namespace mmm::loaders

// Replays every file of tests/fuzz/corpus/obj and corpus/mtl (seeds and the inputs that once
// broke the parsers) through the fuzz checks in the regular build, so a regression fails CTest
// even where libFuzzer is not available.
#include <gtest/gtest.h>

#include "corpus_files.hpp"
#include "fuzz_check.hpp"

namespace mmm::loaders {
namespace {

using fuzz_corpus::read_bytes;

TEST(FuzzCorpus, ObjInputsKeepTheirInvariants) {
    const auto files = fuzz_corpus::corpus_files("obj");
    EXPECT_GE(files.size(), 10u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        fuzz::check_obj(read_bytes(path));
    }
}

TEST(FuzzCorpus, MtlInputsKeepTheirInvariants) {
    const auto files = fuzz_corpus::corpus_files("mtl");
    EXPECT_GE(files.size(), 5u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        fuzz::check_mtl(read_bytes(path));
    }
}

}  // namespace
}  // namespace mmm::loaders

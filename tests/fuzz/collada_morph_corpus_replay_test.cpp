// Replays every file of tests/fuzz/corpus/collada_morph (seeds: the golden's cube_morph.dae and
// the three.js skin-and-morph file; and every input that once broke the reading) through
// fuzz_collada_morph's checks in the regular build.
#include <gtest/gtest.h>

#include "corpus_files.hpp"
#include "fuzz_collada_morph_check.hpp"

namespace mmm::collada_morph {
namespace {

TEST(FuzzCorpus, ColladaMorphInputsKeepTheirInvariants) {
    const auto files = fuzz_corpus::corpus_files("collada_morph");
    ASSERT_GE(files.size(), 3u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        fuzz::check_prepare(fuzz_corpus::read_bytes(path));
    }
}

/// The seeds are morph files mmm reads: each is rewritten for assimp.
TEST(FuzzCorpus, ColladaMorphSeedsAreRewritten) {
    for (const auto& path : fuzz_corpus::corpus_files("collada_morph")) {
        if (!path.filename().string().starts_with("seed-")) continue;
        SCOPED_TRACE(path.filename().string());
        Morphs morphs;
        EXPECT_TRUE(morphs.prepare(fuzz_corpus::read_bytes(path), fuzz::k_max_shapes));
        EXPECT_NE(morphs.rewritten(), "");
    }
}

}  // namespace
}  // namespace mmm::collada_morph

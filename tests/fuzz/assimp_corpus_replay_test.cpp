// Replays every file of tests/fuzz/corpus/assimp (seeds: a byte naming the extension, then a file
// from tests/data/assimp or a small text mesh; and every input that once broke the front door)
// through fuzz_assimp's checks in the regular build.
#include <gtest/gtest.h>

#include "corpus_files.hpp"
#include "fuzz_assimp_check.hpp"

namespace mmm::loaders {
namespace {

/// The folder the inputs are written to goes when the tests end.
class RemoveInputFolder : public ::testing::Environment {
public:
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(fuzz::assimp_fuzz_folder(), ec);
    }
};
[[maybe_unused]] ::testing::Environment* const k_remove_input_folder = ::testing::AddGlobalTestEnvironment(new RemoveInputFolder);

TEST(FuzzCorpus, AssimpInputsKeepTheirInvariants) {
    const auto files = fuzz_corpus::corpus_files("assimp");
    EXPECT_GE(files.size(), 4u);
    std::size_t read = 0;
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        const std::string bytes = fuzz_corpus::read_bytes(path);
        fuzz::check_assimp(bytes);
        read += path.filename().string().starts_with("seed-");
    }
    EXPECT_GE(read, 4u);
}

/// The seeds are meshes: the checks would pass on a front door that refuses everything.
TEST(FuzzCorpus, AssimpSeedsAreMeshes) {
    for (const auto& path : fuzz_corpus::corpus_files("assimp")) {
        if (!path.filename().string().starts_with("seed-")) continue;
        SCOPED_TRACE(path.filename().string());
        const std::string bytes = fuzz_corpus::read_bytes(path);
        const std::filesystem::path file = fuzz::assimp_fuzz_folder() /
                                           (std::string("seed") + fuzz::assimp_fuzz_extension(static_cast<unsigned char>(bytes[0])));
        std::ofstream(file, std::ios::binary).write(bytes.data() + 1, static_cast<std::streamsize>(bytes.size() - 1));
        const AssimpResult r = read_assimp(file);
        EXPECT_TRUE(r.ok());
        EXPECT_GT(r.mesh.triangle_count(), 0u);
    }
}

}  // namespace
}  // namespace mmm::loaders

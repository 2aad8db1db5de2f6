// Replays every file of tests/fuzz/corpus/assimp (seeds: a byte naming the extension, then a file
// from tests/data/assimp or a small text mesh; and every input that once broke the front door,
// e.g. the two on which assimp's memory has no bound) through fuzz_assimp's checks in the regular
// build, read by the reader process; and every file of corpus/assimp_wire (seeds: the reader's
// replies to tests/data/assimp) through fuzz_assimp_wire's.
#include <gtest/gtest.h>

#include "../loaders/reader_cap.hpp"
#include "corpus_files.hpp"
#include "fuzz_assimp_check.hpp"
#include "fuzz_assimp_wire_check.hpp"

namespace mmm::loaders {
namespace {

TEST(FuzzCorpus, AssimpInputsKeepTheirInvariants) {
    const auto files = fuzz_corpus::corpus_files("assimp");
    EXPECT_GE(files.size(), 4u);
    std::size_t read = 0;
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        // The inputs on which assimp's memory runs to the cap are not read where there is none.
        if (!test::k_reader_memory_capped && path.filename().string().starts_with("oom-")) continue;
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

TEST(FuzzCorpus, AssimpWireInputsKeepTheirInvariants) {
    const auto files = fuzz_corpus::corpus_files("assimp_wire");
    EXPECT_GE(files.size(), 2u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        fuzz::check_assimp_wire(fuzz_corpus::read_bytes(path));
    }
}

/// The wire seeds are replies the reader accepts, of whole cubes: the checks would pass on a
/// reader that refuses everything.
TEST(FuzzCorpus, AssimpWireSeedsAreAcceptedReplies) {
    for (const auto& path : fuzz_corpus::corpus_files("assimp_wire")) {
        if (!path.filename().string().starts_with("seed-")) continue;
        SCOPED_TRACE(path.filename().string());
        const std::string bytes = fuzz_corpus::read_bytes(path);
        assimp_wire::StringSource source(bytes);
        assimp_wire::Reply reply;
        assimp_wire::ReadResult r = assimp_wire::read_opening(source, reply);
        if (r.ok()) r = assimp_wire::read_scene(source, fuzz::k_wire_fuzz_bounds, reply);
        EXPECT_TRUE(r.ok()) << r.why;
        EXPECT_EQ(reply.scene.triangle_count, 12u);
    }
}

}  // namespace
}  // namespace mmm::loaders

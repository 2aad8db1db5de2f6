// load_assets reads a pair's meshes at the same time (and each large one in parallel chunks when
// threads are left over): the keys and the diagnostics, in their order, are those of a load on
// one thread.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "mmm/scene/scene.hpp"

namespace mmm::scene {
namespace {

namespace fs = std::filesystem;

/// A grid of n x n quads (so each face is triangulated: a warning), with a usemtl naming an
/// unknown material (a warning) halfway, and `extra` appended; large enough to be parsed in chunks.
std::string grid_obj(int n, float lift, const std::string& extra) {
    std::string text = "mtllib missing.mtl\n";
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x)
            text += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(lift * float(x * y) / float(n)) + "\n";
    for (int y = 0; y < n; ++y) {
        if (y == n / 2) text += "usemtl nowhere\n";
        for (int x = 0; x < n; ++x) {
            const int a = y * (n + 1) + x + 1;
            text += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + n + 2) + " " +
                    std::to_string(a + n + 1) + "\n";
        }
    }
    return text + extra;
}

std::string described(const std::vector<core::Diagnostic>& diagnostics) {
    std::string out;
    for (const core::Diagnostic& d : diagnostics) out += core::format_diagnostic(d) + "\n";
    return out;
}

SceneAssets load_pair(const fs::path& a, const fs::path& b, int threads) {
    SceneSpec spec;
    spec.source = MorphPair{a, b, 0.5f};
    spec.threads = threads;
    return load_assets(spec);
}

class PairLoading : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) / "pair_loading";
        fs::create_directories(dir_);
    }
    fs::path write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name, std::ios::binary) << text;
        return dir_ / name;
    }
    fs::path dir_;
};

TEST_F(PairLoading, ConcurrentLoadGivesTheOneThreadKeysAndDiagnosticsInOrder) {
    const fs::path a = write("a.obj", grid_obj(120, 0.0f, ""));
    const fs::path b = write("b.obj", grid_obj(120, 2.0f, "s 1\nvt 0 0\n"));
    ASSERT_GT(fs::file_size(a), std::uintmax_t{256} << 10);  // several chunks when a file gets 2 threads
    const SceneAssets one = load_pair(a, b, 1);
    ASSERT_TRUE(one.ok()) << described(one.diagnostics);
    ASSERT_EQ(one.keys.size(), 2u);
    // A's warnings, then B's, each in file order.
    const std::string expected = described(one.diagnostics);
    EXPECT_LT(expected.find("a.obj"), expected.find("b.obj"));
    EXPECT_NE(expected.find("mtl-missing"), std::string::npos) << expected;
    EXPECT_NE(expected.find("material-unknown"), std::string::npos) << expected;
    for (int threads : {2, 3, 4}) {
        const SceneAssets many = load_pair(a, b, threads);
        EXPECT_EQ(described(many.diagnostics), expected) << threads << " threads";
        ASSERT_EQ(many.keys.size(), 2u);
        for (std::size_t k = 0; k < 2; ++k) {
            const auto& x = one.keys[k].positions;
            const auto& y = many.keys[k].positions;
            ASSERT_EQ(x.size(), y.size());
            EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])), 0) << threads << " threads, key " << k;
            EXPECT_EQ(one.keys[k].indices, many.keys[k].indices) << threads << " threads, key " << k;
            EXPECT_EQ(std::memcmp(one.keys[k].normals.data(), many.keys[k].normals.data(),
                                  one.keys[k].normals.size() * sizeof(glm::vec3)),
                      0);
        }
        EXPECT_EQ(one.triangle_material, many.triangle_material);
    }
}

TEST_F(PairLoading, ErrorsOfBothFilesInFileOrderWhateverTheThreads) {
    const fs::path a = write("bad_a.obj", grid_obj(110, 0.0f, "f 1 2 999999\nv 1 2\n"));
    const fs::path b = write("bad_b.obj", "v 0 0 0\nf 1 2 3\n" + grid_obj(110, 1.0f, "vn 1 nan 0\n"));
    const SceneAssets one = load_pair(a, b, 1);
    EXPECT_FALSE(one.ok());
    const std::string expected = described(one.diagnostics);
    EXPECT_NE(expected.find("bad_a.obj"), std::string::npos);
    EXPECT_LT(expected.find("bad_a.obj"), expected.find("bad_b.obj")) << expected;
    EXPECT_NE(expected.find("index-out-of-range"), std::string::npos) << expected;
    EXPECT_NE(expected.find("non-finite-number"), std::string::npos) << expected;
    for (int threads : {2, 4}) EXPECT_EQ(described(load_pair(a, b, threads).diagnostics), expected) << threads << " threads";
}

}  // namespace
}  // namespace mmm::scene

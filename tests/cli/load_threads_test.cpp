// The scene's meshes are read on several threads; what a run prints and writes must not depend
// on how many: diagnostics come in file order (A's, then B's), the image has the same bytes.
#include <string>

#include <gtest/gtest.h>

#include "run_mmm.hpp"

namespace mmm::test {
namespace {

/// An n × n quad grid without normals (so the reader warns that it generates them), preceded by
/// `header` and `comment_lines` comment lines, which change the reading time but not the mesh.
std::string grid_obj(const std::string& header, int n, int comment_lines) {
    std::string text = header;
    for (int i = 0; i < comment_lines; ++i) text += "# padding that only makes this file slower to read\n";
    for (int y = 0; y <= n; ++y) {
        for (int x = 0; x <= n; ++x) {
            text += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string((x * y) % 3) + "\n";
        }
    }
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            const int a = y * (n + 1) + x + 1;
            text += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + n + 2) + " " +
                    std::to_string(a + n + 1) + "\n";
        }
    }
    return text;
}

struct ThreadedRun {
    RunResult result;
    std::string image;  ///< the output file's bytes
};

ThreadedRun render_with_threads(const TempDir& dir, int threads) {
    write_text(dir / "scene.json", R"({"mesh_a": "a.obj", "mesh_b": "b.obj", "t": 0.5, "size": [64, 48], )"
                                   R"("output": "out.png", "threads": )" +
                                       std::to_string(threads) + "}");
    ThreadedRun run;
    run.result = run_mmm({"render", "--scene", "scene.json", "--force"}, dir.path());
    run.image = read_text(dir / "out.png");
    return run;
}

TEST(LoadThreads, OneAndTwoThreadsPrintAndWriteTheSame) {
    TempDir dir;
    // A is much slower to read than B, so a run that printed in the order the reads finish would
    // put B's warnings first. Both warn about their missing MTL, quads and generated normals.
    write_text(dir / "a.obj", grid_obj("mtllib a-missing.mtl\n", 60, 50000));
    write_text(dir / "b.obj", grid_obj("mtllib b-missing.mtl\nbogus_statement 1\n", 60, 0));

    const ThreadedRun one = render_with_threads(dir, 1);
    const ThreadedRun two = render_with_threads(dir, 2);
    ASSERT_EQ(one.result.exit_code, 0) << one.result.err;
    ASSERT_EQ(two.result.exit_code, 0) << two.result.err;
    const std::string& err = one.result.err;
    const std::size_t a_warning = err.find("a.obj:1:");
    const std::size_t b_warning = err.find("b.obj:1:");
    ASSERT_NE(a_warning, std::string::npos) << err;
    ASSERT_NE(b_warning, std::string::npos) << err;
    EXPECT_LT(a_warning, b_warning) << err;
    EXPECT_NE(err.find("b.obj:2:1: warning:"), std::string::npos) << err;
    EXPECT_EQ(two.result.err, one.result.err);
    EXPECT_EQ(two.result.out, one.result.out);
    ASSERT_FALSE(one.image.empty());
    EXPECT_EQ(two.image, one.image);
}

}  // namespace
}  // namespace mmm::test

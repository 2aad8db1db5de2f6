// `mmm demo`: the default picture, its sequence mode, its kept assets and its usage errors.
#include <gtest/gtest.h>

#include "run_mmm.hpp"

namespace mmm::test {
namespace {

// The decoded pixels of `mmm demo` (512x512 PNG). The demo is deterministic by contract, so
// this only changes when the renderer's output legitimately changes; then look at the new
// picture before updating the constant (and the README picture with it).
constexpr const char* k_demo_hash = "6a3c844240f9162b";

TEST(Demo, NoArgumentsWritesMmmDemoPngInTheCurrentFolder) {
    TempDir dir;
    const RunResult r = run_mmm({"demo"}, dir.path());
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out, "wrote mmm-demo.png (512x512)\n");
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{"mmm-demo.png"});  // no temp files left
    EXPECT_EQ(pixel_hash(dir / "mmm-demo.png"), k_demo_hash);
}

TEST(Demo, PixelsDoNotDependOnTheThreadCount) {
    TempDir dir;
    ASSERT_EQ(run_mmm({"demo", "--threads", "1", "-o", "one.png"}, dir.path()).exit_code, 0);
    ASSERT_EQ(run_mmm({"demo", "--threads", "3", "-o", "three.png"}, dir.path()).exit_code, 0);
    EXPECT_EQ(pixel_hash(dir / "one.png"), k_demo_hash);
    EXPECT_EQ(pixel_hash(dir / "three.png"), k_demo_hash);
}

TEST(Demo, KeptAssetsRenderTheSamePictureThroughTheSceneFile) {
    TempDir dir;
    const RunResult demo = run_mmm({"demo", "--assets", "assets", "-q"}, dir.path());
    ASSERT_EQ(demo.exit_code, 0) << demo.err;
    EXPECT_EQ(demo.out, "");
    EXPECT_EQ(list_dir(dir / "assets"), (std::vector<std::string>{"bricks.png", "checker.png", "cube.mtl", "cube.obj",
                                                                   "scene.json", "twisted.mtl", "twisted.obj"}));
    const RunResult render = run_mmm({"render", "--scene", "assets/scene.json", "-o", "again.png"}, dir.path());
    ASSERT_EQ(render.exit_code, 0) << render.err;
    EXPECT_EQ(render.out, "wrote again.png (512x512)\n");
    EXPECT_EQ(pixel_hash(dir / "again.png"), k_demo_hash);
}

TEST(Demo, FramesWritesANumberedSequenceFromCubeToTwistedCube) {
    TempDir dir;
    const RunResult r = run_mmm({"demo", "--frames", "3", "--size", "64x48", "-o", "seq"}, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out,
              "[1/3] seq/frame_0000.png\n[2/3] seq/frame_0001.png\n[3/3] seq/frame_0002.png\n"
              "wrote 3 frames to seq\n");
    EXPECT_EQ(list_dir(dir / "seq"), (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png"}));
    // The middle frame is the single picture at t = 0.5, at this size.
    ASSERT_EQ(run_mmm({"demo", "--t", "0.5", "--size", "64x48", "-o", "middle.png"}, dir.path()).exit_code, 0);
    EXPECT_EQ(pixel_hash(dir / "seq/frame_0001.png"), pixel_hash(dir / "middle.png"));
    EXPECT_NE(pixel_hash(dir / "seq/frame_0000.png"), pixel_hash(dir / "seq/frame_0002.png"));
    EXPECT_EQ(imageio::read_image(dir / "seq/frame_0000.png").image.width, 64);
}

TEST(Demo, BadFrameCountIsAUsageError) {
    TempDir dir;
    const RunResult r = run_mmm({"demo", "--frames", "0"}, dir.path());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "mmm demo: error: --frames: expected a whole number from 1 to 10000, got '0' [usage]\n"
                     "run 'mmm demo --help' for usage\n");
    EXPECT_TRUE(list_dir(dir.path()).empty());
}

TEST(Demo, GifWithoutFramesIsAUsageError) {
    TempDir dir;
    const RunResult r = run_mmm({"demo", "--gif", "x.gif"}, dir.path());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "mmm demo: error: --gif needs --frames [usage]\nrun 'mmm demo --help' for usage\n");
}

TEST(Demo, HelpGoesToStdoutAndExitsZero) {
    TempDir dir;
    const RunResult r = run_mmm({"demo", "--help"}, dir.path());
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_NE(r.out.find("Usage: mmm demo [OPTIONS]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--frames"), std::string::npos);
}

TEST(Dispatcher, UnknownCommandIsAUsageError) {
    TempDir dir;
    const RunResult r = run_mmm({"rendr"}, dir.path());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err.rfind("mmm: error: unknown command 'rendr' [usage]\n", 0), 0u) << r.err;
}

}  // namespace
}  // namespace mmm::test

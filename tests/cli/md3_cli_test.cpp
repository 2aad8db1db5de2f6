// Quake III MD3 models from the command line: `mmm info`, renders of a frame and of an
// animation's frame, in-betweens at 10 → 60 FPS in `render --scene` and `sequence`, the real
// watercan model with the image its shader names, and an unknown animation's message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../loaders/md3_builder.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

class Md3Cli : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override {
        // A box whose top rises 0, 1/2, 1 unit over "rise1".."rise3", then "fall1" back to 1/4.
        const std::string bytes = build_md3({"rise1", "rise2", "rise3", "fall1"}, {rising_box({0, 32, 64, 16})}).bytes;
        std::ofstream(dir / "box.md3", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    RunResult mmm(std::vector<std::string> args) { return run_mmm(args, dir.path()); }
    std::string render_hash(std::vector<std::string> args) {
        args.insert(args.end(), {"--size", "48x48", "--eye", "3,2,4", "--target", "0,0.3,0", "-q", "-o", "r.png"});
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(r.err, "");
        return pixel_hash(dir / "r.png");
    }
};

TEST_F(Md3Cli, InfoListsFramesSurfacesAndAnimations) {
    const RunResult r = mmm({"info", "box.md3"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out,
              "box.md3\n"
              "  frames      4\n"
              "  vertices    8 per frame\n"
              "  triangles   12\n"
              "  surfaces    1\n"
              "    body       shader none\n"
              "  animations  2\n"
              "    rise       frames 0-2 (3)\n"
              "    fall       frames 3-3 (1)\n");
}

TEST_F(Md3Cli, FramesAndAnimationsRender) {
    const std::string frame2 = render_hash({"render", "box.md3", "--frame", "2"});
    EXPECT_NE(frame2, render_hash({"render", "box.md3", "--frame", "1"}));
    EXPECT_EQ(frame2, render_hash({"render", "box.md3", "--animation", "rise", "--frame", "2"}));
    EXPECT_EQ(render_hash({"render", "box.md3", "--frame", "3"}), render_hash({"render", "box.md3", "--animation", "fall"}));
    EXPECT_EQ(frame2, "e396f1e9ea86f263");  // this renderer's exact pixels
    const RunResult bad = mmm({"render", "box.md3", "--animation", "walk", "-o", "bad.png"});
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_EQ(bad.err, "box.md3: error: no animation 'walk' (the file has: rise, fall) [invalid-scene]\n");
    EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

TEST_F(Md3Cli, InBetweensAt60FpsFromKeysAt10) {
    // rise: 3 keys at 10 FPS shown at 60, clamped: 2 * 6 + 1 = 13 frames, frame 6k exactly key k.
    const RunResult r = mmm({"sequence", "box.md3", "--animation", "rise", "--source-fps", "10", "--display-fps", "60",
                             "--size", "48x48", "--eye", "3,2,4", "--target", "0,0.3,0", "-q", "-o", "seq"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir / "seq")) ++files;
    EXPECT_EQ(files, 13u);
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0006.png"), render_hash({"render", "box.md3", "--frame", "1"}));
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0012.png"), render_hash({"render", "box.md3", "--frame", "2"}));
    // Half way from key 0 to key 1 the top has risen 1/4: the file's frame 3 ("fall1") is that pose.
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0003.png"), render_hash({"render", "box.md3", "--frame", "3"}));
    write_text(dir / "half.json", R"({"md2": {"file": "box.md3", "display_fps": 60, "frame": 3}})");
    EXPECT_EQ(render_hash({"render", "--scene", "half.json"}), pixel_hash(dir / "seq" / "frame_0003.png"));
}

TEST_F(Md3Cli, TheWatercanIsTexturedByTheImageItsShaderNames) {
    const fs::path data = (data_dir() / ".." / "md3").lexically_normal();
    for (const char* f : {"watercan.md3", "water_can.tga"}) fs::copy_file(data / f, dir / f);
    const std::string shaded = render_hash({"render", "watercan.md3"});
    EXPECT_EQ(shaded, render_hash({"render", "watercan.md3", "--texture0", "water_can.tga"}));
    fs::remove(dir / "water_can.tga");
    const RunResult white = mmm({"render", "watercan.md3", "--size", "48x48", "-o", "white.png"});
    EXPECT_EQ(white.exit_code, 0);
    EXPECT_EQ(white.err, "watercan.md3: warning: skin 'models/mapobjects/kt_utilities/water_can...' not found, nor "
                         "'water_can.tga' next to the model; it renders as white [texture-missing]\n");
}

}  // namespace
}  // namespace mmm::test

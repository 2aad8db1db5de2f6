// `mmm render`: the morph's exact ends, flags over scene keys, output formats, errors, atomicity.
#include <cmath>

#include <gtest/gtest.h>

#include "demo_assets.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

/// A folder with the demo's cube.obj, twisted.obj, their MTLs and textures.
class Render : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override { ASSERT_EQ(cli::write_demo_assets(dir.path()), ""); }
    RunResult mmm(std::vector<std::string> args) { return run_mmm(args, dir.path()); }
    /// Renders with a fixed camera (auto-framing would follow each mesh's own bounding sphere).
    std::string render_hash(std::vector<std::string> args, const std::string& out = "out.png") {
        for (const char* a : {"--eye", "3,2.5,4", "--target", "0,0,0", "--size", "96x80", "-q", "-o"}) args.push_back(a);
        args.push_back(out);
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(r.err, "");
        return pixel_hash(dir / out);
    }
};

TEST_F(Render, AtTZeroTheMorphIsExactlyA) {
    EXPECT_EQ(render_hash({"render", "cube.obj", "twisted.obj", "--t", "0"}), render_hash({"render", "cube.obj"}));
}

TEST_F(Render, AtTOneTheMorphIsExactlyBWithBsTexture) {
    // t = 1: B's positions bit for bit, and blend 1 samples only texture1 (B's map_Kd).
    EXPECT_EQ(render_hash({"render", "cube.obj", "twisted.obj", "--t", "1"}), render_hash({"render", "twisted.obj"}));
}

TEST_F(Render, HalfwayDiffersFromBothEnds) {
    const std::string half = render_hash({"render", "cube.obj", "twisted.obj", "--t", "0.5"});
    EXPECT_NE(half, render_hash({"render", "cube.obj"}));
    EXPECT_NE(half, render_hash({"render", "twisted.obj"}));
    // The dissolve alone (positions of A, textures half and half) is yet another picture.
    EXPECT_NE(half, render_hash({"render", "cube.obj", "twisted.obj", "--t", "0", "--blend", "0.5"}));
}

TEST_F(Render, ThreadCountDoesNotChangeAPixel) {
    EXPECT_EQ(render_hash({"render", "cube.obj", "twisted.obj", "--t", "0.3", "--threads", "1"}),
              render_hash({"render", "cube.obj", "twisted.obj", "--t", "0.3", "--threads", "4"}));
}

TEST_F(Render, FlagsOverrideSceneKeys) {
    write_text(dir / "s.json", R"({"mesh_a": "cube.obj", "mesh_b": "twisted.obj", "t": 0, "size": [8, 8],
        "camera": {"eye": [9, 9, 9]}, "background": [1, 0, 0, 1]})");
    EXPECT_EQ(render_hash({"render", "--scene", "s.json", "--t", "0.25", "--background", "0,0,1"}),
              render_hash({"render", "cube.obj", "twisted.obj", "--t", "0.25", "--background", "0,0,1,1"}));
}

TEST_F(Render, ScenePathsAreRelativeToTheSceneFile) {
    write_text(dir / "scenes/s.json", R"({"mesh_a": "../cube.obj", "output": "../from-scene.png", "size": [16, 16]})");
    const RunResult r = mmm({"render", "--scene", "scenes/s.json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "wrote scenes/../from-scene.png (16x16)\n");
    EXPECT_EQ(imageio::read_image(dir / "from-scene.png").image.width, 16);
}

TEST_F(Render, ExrHoldsTheFloatsThePngRounds) {
    render_hash({"render", "cube.obj", "twisted.obj", "--t", "0.5"}, "out.png");
    render_hash({"render", "cube.obj", "twisted.obj", "--t", "0.5"}, "out.exr");
    const core::Image png = imageio::read_image(dir / "out.png").image;
    const core::Image exr = imageio::read_image(dir / "out.exr").image;
    ASSERT_EQ(exr.width, 96);
    ASSERT_EQ(exr.height, 80);
    ASSERT_EQ(png.rgba.size(), exr.rgba.size());
    std::size_t different = 0, fractional = 0;
    for (std::size_t i = 0; i < png.rgba.size(); ++i) {
        const float rounded = std::round(std::clamp(exr.rgba[i], 0.0f, 1.0f) * 255.0f) / 255.0f;
        different += png.rgba[i] != rounded;
        fractional += exr.rgba[i] * 255.0f != std::round(exr.rgba[i] * 255.0f);
    }
    EXPECT_EQ(different, 0u);
    EXPECT_GT(fractional, 1000u);  // the EXR really keeps more than 8 bits
}

TEST_F(Render, MissingMapKdIsAWarningAndSamplesWhite) {
    std::string mtl = read_text(dir / "cube.mtl");
    mtl.replace(mtl.find("map_Kd checker.png"), 18, "map_Kd gone.png");
    write_text(dir / "plain.mtl", mtl);
    std::string obj = read_text(dir / "cube.obj");
    obj.replace(obj.find("mtllib cube.mtl"), 15, "mtllib plain.mtl");
    write_text(dir / "plain.obj", obj);
    core::Image white;
    white.width = white.height = 1;
    white.rgba = {1.0f, 1.0f, 1.0f, 1.0f};
    ASSERT_EQ(imageio::write_image(dir / "white.png", white), "");

    const RunResult r = mmm({"render", "plain.obj", "--eye", "3,2.5,4", "--size", "96x80", "-q", "-o", "missing.png"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.err.find("warning:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("gone.png"), std::string::npos) << r.err;
    EXPECT_EQ(pixel_hash(dir / "missing.png"), render_hash({"render", "cube.obj", "--texture0", "white.png"}));
}

TEST_F(Render, MissingMeshFailsWithTheLoadersMessageAndWritesNothing) {
    const RunResult r = mmm({"render", "nope.obj", "-o", "x.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, loader_stderr("nope.obj", dir.path()));
    EXPECT_NE(r.err.find("[file-unreadable]\n"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST_F(Render, MalformedObjGivesFileLineColumn) {
    write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 x\n");
    const RunResult r = mmm({"render", "bad.obj", "-o", "x.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, loader_stderr("bad.obj", dir.path()));
    EXPECT_EQ(r.err.rfind("bad.obj:3:7: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("[malformed-number]\n"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST_F(Render, MismatchedPairIsRefusedWithTheFirstDifference) {
    write_text(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1\n");
    const RunResult r = mmm({"render", "cube.obj", "tri.obj", "-o", "x.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "tri.obj: error: cannot morph: cube.obj has 24 vertices, tri.obj has 3 [mesh-mismatch]\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST_F(Render, AFailedRenderLeavesAnExistingOutputAlone) {
    write_text(dir / "keep.png", "precious");
    const auto before = list_dir(dir.path());
    const RunResult r = mmm({"render", "cube.obj", "nope.obj", "-o", "keep.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(read_text(dir / "keep.png"), "precious");
    EXPECT_EQ(list_dir(dir.path()), before);  // and no temporary file left beside it
}

TEST_F(Render, AnUnwritableOutputIsAnErrorNamingIt) {
    const RunResult r = mmm({"render", "cube.obj", "--size", "8x8", "-o", "no/such/folder/x.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "no/such/folder/x.png: error: the folder no/such/folder does not exist [output-unwritable]\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

TEST_F(Render, MissingTextureFileNamedByAFlagIsAnError) {
    const RunResult r = mmm({"render", "cube.obj", "--texture0", "nope.png", "-o", "x.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "nope.png: error: cannot open texture file [file-unreadable]\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST_F(Render, SceneErrorsNameThePathLineAndColumn) {
    write_text(dir / "scene.json", "{\n  \"mesh_a\": \"cube.obj\",\n  \"lights\": [\n    {\"direction\": [0, 0, 1]},\n"
                                   "    {\"direction\": [0, 1, 0], \"colour\": [1, 1, 1]}\n  ]\n}\n");
    const RunResult r = mmm({"render", "--scene", "scene.json", "-o", "x.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "scene.json:5:30: error: lights[1].colour: unknown key [invalid-scene]\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

struct UsageCase {
    std::vector<std::string> args;
    std::string first_line;
};

TEST_F(Render, BadFlagsAreUsageErrorsWithAHint) {
    const UsageCase cases[] = {
        {{"render", "cube.obj", "-o", "x.png", "--bogus"}, "mmm render: error: The following argument was not expected: --bogus"},
        {{"render", "cube.obj", "-o", "x.png", "--size", "0x5"}, "mmm render: error: --size: expected WIDTHxHEIGHT with each 1 to 16384, got '0x5'"},
        {{"render", "cube.obj", "-o", "x.png", "--size", "64"}, "mmm render: error: --size: expected WIDTHxHEIGHT with each 1 to 16384, got '64'"},
        {{"render", "cube.obj", "-o", "x.png", "--size", "16385x16"}, "mmm render: error: --size: expected WIDTHxHEIGHT with each 1 to 16384, got '16385x16'"},
        {{"render", "cube.obj", "-o", "x.png", "--eye", "1,2"}, "mmm render: error: --eye: expected 3 comma-separated numbers, got '1,2'"},
        {{"render", "cube.obj", "-o", "x.png", "--t", "nan"}, "mmm render: error: --t: expected a number, got 'nan'"},
        {{"render", "cube.obj", "-o", "x.png", "--blend", "2"}, "mmm render: error: --blend: must be between 0 and 1, got '2'"},
        {{"render", "cube.obj", "-o", "x.png", "--fovy", "180"}, "mmm render: error: --fovy: must be between 0.001 and 179, got '180'"},
        {{"render", "cube.obj", "-o", "x.png", "--threads", "-1"}, "mmm render: error: --threads: expected a whole number from 0 to 1024, got '-1'"},
        {{"render", "cube.obj", "-o", "x.png", "--near", "5", "--far", "1"}, "mmm render: error: --far must be greater than --near"},
        {{"render", "cube.obj", "-o", "x.png", "--filter", "cubic"}, "mmm render: error: --filter: unknown value 'cubic' (expected nearest, bilinear, trilinear)"},
        {{"render", "cube.obj", "-o", "x.png", "--background", "1,1"}, "mmm render: error: --background: expected r,g,b or r,g,b,a, got '1,1'"},
        {{"render", "-o", "x.png"}, "mmm render: error: no mesh given (A.obj, or mesh_a in --scene)"},
        {{"render", "cube.obj"}, "mmm render: error: no output given (-o OUT, or output in --scene)"},
        {{"render", "a.obj", "b.obj", "c.obj", "-o", "x.png"}, "mmm render: error: The following argument was not expected: c.obj"},
    };
    for (const UsageCase& c : cases) {
        const RunResult r = mmm(c.args);
        EXPECT_EQ(r.exit_code, 2) << c.first_line;
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err, c.first_line + " [usage]\nrun 'mmm render --help' for usage\n");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST_F(Render, RealMorphPairFromTheKhronosSamples) {
    const auto base = (data_dir() / "khronos-AnimatedMorphCube/AnimatedMorphCube_suv_base.obj").string();
    const auto target = (data_dir() / "khronos-AnimatedMorphCube/AnimatedMorphCube_suv_target0.obj").string();
    const RunResult r = mmm({"render", base, target, "--t", "0.5", "--size", "64x64", "-o", "k.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const core::Image image = imageio::read_image(dir / "k.png").image;
    std::size_t lit = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) lit += image.rgba[i] > 0.0f;
    EXPECT_GT(lit, 64u * 64u / 10u);  // auto-framing put the mesh in view
    EXPECT_LT(lit, 64u * 64u);        // and not over the whole picture
}

}  // namespace
}  // namespace mmm::test

// What the CLI refuses rather than do wrong: running out of memory, degenerate cameras, nothing
// to draw, a file that is not OBJ, a morph that overflows, diff thresholds out of range,
// duplicate scene keys. Every case checks the exit code, the exact message, and that no output
// appeared or an existing one kept its bytes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "demo_assets.hpp"
#include "mmm/core/version.hpp"
#include "mmm/imageio/imageio.hpp"
#include "mmm/morph/morph.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

/// "mmm COMMAND: error: MESSAGE" and the hint line, as every usage error prints it.
std::string usage(const std::string& command, const std::string& message) {
    return "mmm " + command + ": error: " + message + " [usage]\nrun 'mmm " + command + " --help' for usage\n";
}

/// A folder with the demo's meshes and an old out.png that a failed run must leave alone.
class Refusals : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override {
        ASSERT_EQ(cli::write_demo_assets(dir.path()), "");
        write_text(dir / "out.png", "old bytes");
        before_ = list_dir(dir.path());
    }
    RunResult mmm(std::vector<std::string> args, const RunOptions& options = {}) { return run_mmm(args, dir.path(), options); }
    /// The folder holds what it held after SetUp (no output, no temporary), out.png unchanged.
    void expect_untouched() {
        EXPECT_EQ(list_dir(dir.path()), before_);
        EXPECT_EQ(read_text(dir / "out.png"), "old bytes");
    }
    /// A triangle with a normal, so the loader has nothing to warn about.
    void write_triangle(const std::string& name, const std::string& first_vertex) {
        write_text(dir / name, "v " + first_vertex + "\nv 0 1 0\nv 0 0 1\nvn 1 0 0\nf 1//1 2//1 3//1\n");
    }

private:
    std::vector<std::string> before_;
};

// ---- memory ----------------------------------------------------------------------------------

constexpr std::uint64_t k_one_gib = std::uint64_t{1} << 30;

RunOptions address_space_limit(std::uint64_t bytes) {
    RunOptions options;
    options.address_space = bytes;
    return options;
}
const std::string k_oom_8192 = "out of memory while rendering 8192x8192 (the image buffers alone need about 2304 MiB)";

TEST_F(Refusals, OutOfMemoryIsAnErrorNotAnAbort) {
    // 1 GiB of address space cannot hold an 8192x8192 float framebuffer (1 GiB of colour), which
    // an EXR is written from.
    const RunResult r = mmm({"render", "cube.obj", "--size", "8192x8192", "--threads", "1", "-o", "out.exr"},
                            address_space_limit(k_one_gib));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "mmm render: error: " + k_oom_8192 + " [out-of-memory]\n");
    EXPECT_EQ(r.out, "");
    expect_untouched();
}

TEST_F(Refusals, MaxMemoryCapsTheRun) {
    const RunResult r = mmm({"render", "cube.obj", "--size", "8192x8192", "--threads", "1", "--max-memory", "1G", "-o", "out.exr"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "mmm render: error: " + k_oom_8192 + " [out-of-memory]\n");
    expect_untouched();
    const RunResult demo = mmm({"demo", "--size", "8192x8192", "--threads", "1", "--max-memory", "1024M", "-o", "out.exr"});
    EXPECT_EQ(demo.exit_code, 1);
    EXPECT_EQ(demo.err, "mmm demo: error: " + k_oom_8192 + " [out-of-memory]\n");
    expect_untouched();
    // A cap the render fits in changes nothing.
    const RunResult fits = mmm({"render", "cube.obj", "--size", "64x64", "--max-memory", "2G", "-q", "-o", "small.png"});
    EXPECT_EQ(fits.exit_code, 0) << fits.err;
    EXPECT_EQ(fits.err, "");
    EXPECT_EQ(imageio::read_image(dir / "small.png").image.width, 64);
}

TEST_F(Refusals, PngStreamsWithinTheCapAFloatFrameExceeds) {
    // The same 8192x8192 render to PNG: its bands go to the encoder as they are drawn, so the
    // picture is never held whole, and it fits the 1 GiB the float frame above does not.
    const RunResult r = mmm({"render", "cube.obj", "--size", "8192x8192", "--threads", "2", "-q", "-o", "big.png"},
                            address_space_limit(k_one_gib));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const std::string png = read_text(dir / "big.png");
    ASSERT_GT(png.size(), 24u);
    // IHDR's width and height, big-endian, at bytes 16 and 20: 0x2000 each.
    EXPECT_EQ(png.substr(16, 8), std::string("\0\0\x20\0\0\0\x20\0", 8));
}

TEST_F(Refusals, MaxMemoryValues) {
    const std::string expected = "expected a size such as 512M or 4G (K, M, G, T: powers of 1024; no unit: bytes), at most 1024T, got ";
    for (const std::string bad : {"4Q", "0", "-1G", "G", "1.5G", "2000T"}) {
        const RunResult r = mmm({"render", "cube.obj", "--max-memory", bad, "-o", "out.png"});
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_EQ(r.err, usage("render", "--max-memory: " + expected + "'" + bad + "'"));
    }
    expect_untouched();
}

TEST_F(Refusals, SequenceOutOfMemoryWritesNoFrame) {
    const RunResult r = mmm({"sequence", "cube.obj", "twisted.obj", "--frames", "2", "--size", "8192x8192", "--threads",
                             "1", "--format", "exr", "-q", "-o", "seq"},
                            address_space_limit(k_one_gib));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "mmm sequence: error: out of memory while rendering frames of 8192x8192 (the image buffers alone "
                     "need about 2304 MiB) [out-of-memory]\n");
    EXPECT_EQ(list_dir(dir / "seq"), std::vector<std::string>{});
    // The GIF needs every whole frame (PNG frames alone would stream).
    const RunResult demo = mmm({"demo", "--frames", "2", "--size", "8192x8192", "--threads", "1", "--gif", "demo.gif",
                                "-q", "-o", "demo"},
                               address_space_limit(k_one_gib));
    EXPECT_EQ(demo.exit_code, 1);
    EXPECT_EQ(demo.err, "mmm demo: error: out of memory while rendering frames of 8192x8192 (the image buffers alone "
                        "need about 2304 MiB) [out-of-memory]\n");
    EXPECT_EQ(list_dir(dir / "demo"), std::vector<std::string>{});
    EXPECT_FALSE(std::filesystem::exists(dir / "demo.gif"));
}

TEST_F(Refusals, ContactSheetOverTheImageLimit) {
    const RunResult r = mmm({"sequence", "cube.obj", "twisted.obj", "--frames", "100", "--size", "1024x1024",
                             "--thumb-width", "1024", "--contact-sheet", "out.png", "-o", "seq"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, usage("sequence", "--contact-sheet: 100 thumbnails of 1024x1024 in 10 columns make a 10240x10240 "
                                       "sheet, over the limit of 8192x8192 pixels (16384 a side); lower --thumb-width "
                                       "or --frames, or change --columns"));
    expect_untouched();
    // One row of 20 thumbnails 1000 wide: 20000 pixels wide, over 16384 even though the area fits.
    const RunResult wide = mmm({"sequence", "cube.obj", "twisted.obj", "--frames", "20", "--size", "1000x10",
                                "--thumb-width", "1000", "--columns", "20", "--contact-sheet", "out.png", "-o", "seq"});
    EXPECT_EQ(wide.exit_code, 2);
    EXPECT_EQ(wide.err, usage("sequence", "--contact-sheet: 20 thumbnails of 1000x10 in 20 columns make a 20000x10 "
                                          "sheet, over the limit of 8192x8192 pixels (16384 a side); lower "
                                          "--thumb-width or --frames, or change --columns"));
    expect_untouched();
}

// ---- cameras ---------------------------------------------------------------------------------

TEST_F(Refusals, DegenerateCameraFlagsAreUsageErrors) {
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"--eye", "1,2,3", "--target", "1,2,3"}, "--eye 1,2,3 equals --target 1,2,3: the camera has no view direction"},
        {{"--eye", "0,5,0", "--target", "0,0,0"},
         "the up vector 0,1,0 is parallel to the view direction (--eye 0,5,0 → --target 0,0,0); give --up"},
        {{"--eye", "0,5,0", "--target", "0,0,0", "--up", "0,-2,0"},
         "--up 0,-2,0 is parallel to the view direction (--eye 0,5,0 → --target 0,0,0)"},
        {{"--up", "0,0,1"}, "--up 0,0,1 is parallel to the view direction (from the default --frame-from 0,0,1)"},
        {{"--frame-from", "0,3,0"}, "the up vector 0,1,0 is parallel to the view direction (from --frame-from 0,3,0); give --up"},
        {{"--up", "0,0,0"}, "--up 0,0,0 is the zero vector"},
        {{"--frame-from", "0,0,0"}, "--frame-from 0,0,0 is the zero vector"},
        {{"--light", "1,1,1", "--light", "0,0,0"}, "--light 0,0,0 is the zero vector (the direction towards the light)"},
        {{"--near", "0"}, "--near: must be between 1e-30 and 1e+30, got '0'"},
        {{"--near", "-1"}, "--near: must be between 1e-30 and 1e+30, got '-1'"},
        {{"--near", "5", "--far", "5"}, "--far must be greater than --near"},
        {{"--fovy", "0"}, "--fovy: must be between 0.001 and 179, got '0'"},
        {{"--fovy", "180"}, "--fovy: must be between 0.001 and 179, got '180'"},
    };
    for (const auto& [flags, message] : cases) {
        std::vector<std::string> args{"render", "cube.obj", "-o", "out.png"};
        args.insert(args.end(), flags.begin(), flags.end());
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 2) << message;
        EXPECT_EQ(r.err, usage("render", message));
    }
    expect_untouched();
}

TEST_F(Refusals, CameraDegenerateOnlyAfterFramingIsAnError) {
    // The demo cube is centred on the origin: an eye there looks at itself. A near plane beyond
    // the auto-framed far plane clips everything.
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"--eye", "0,0,0"}, "cube.obj: error: the camera's eye 0,0,0 is its target [invalid-scene]\n"},
        {{"--eye", "0,4,0"},
         "cube.obj: error: the up vector 0,1,0 is parallel to the view direction (eye 0,4,0 → target 0,0,0) [invalid-scene]\n"},
        {{"--eye", "0,0,9", "--near", "200"},
         "cube.obj: error: the near plane (200) must be nearer than the far plane (100) and beyond 0 [invalid-scene]\n"},
    };
    for (const auto& [flags, message] : cases) {
        std::vector<std::string> args{"render", "cube.obj", "-o", "out.png"};
        args.insert(args.end(), flags.begin(), flags.end());
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 1) << message;
        EXPECT_EQ(r.err, message);
    }
    expect_untouched();
}

TEST_F(Refusals, DegenerateCameraAndLightsInASceneFile) {
    const std::pair<std::string, std::string> cases[] = {
        {R"({"mesh_a": "cube.obj",
  "lights": [{"direction": [0, 0, 0]}]})",
         "s.json:2:15: error: lights[0].direction is the zero vector [invalid-scene]\n"},
        {R"({"mesh_a": "cube.obj",
  "lights": [{"position": [0, 0, 0, 0]}]})",
         "s.json:2:15: error: lights[0].position is a direction (w = 0) of zero length [invalid-scene]\n"},
        {R"({"mesh_a": "cube.obj",
  "camera": {"up": [0, 0, 0]}})",
         "s.json:2:14: error: camera.up is the zero vector [invalid-scene]\n"},
        {R"({"mesh_a": "cube.obj",
  "camera": {"frame_from": [0, 0, 0]}})",
         "s.json:2:14: error: camera.frame_from is the zero vector [invalid-scene]\n"},
        {R"({"mesh_a": "cube.obj",
  "camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})",
         "s.json:2:32: error: camera.target equals camera.eye [invalid-scene]\n"},
        {R"({"mesh_a": "cube.obj",
  "camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 1, 0]}})",
         "s.json:2:53: error: camera.up is parallel to the view direction (camera.eye → camera.target) [invalid-scene]\n"},
        {R"({"mesh_a": "cube.obj",
  "camera": {"eye": [0, 5, 0], "target": [0, 0, 0]}})",
         "s.json:2:3: error: camera: the default up [0, 1, 0] is parallel to the view direction (camera.eye → "
         "camera.target); give camera.up [invalid-scene]\n"},
        {R"({"mesh_a": "cube.obj",
  "camera": {"near": 0}})",
         "s.json:2:14: error: camera.near: must be between 1e-30 and 1e+30 [invalid-scene]\n"},
        {R"({"mesh_a": "cube.obj",
  "camera": {"near": 2, "far": 1}})",
         "s.json:2:25: error: camera.far: must be greater than near [invalid-scene]\n"},
        {R"({"mesh_a": "cube.obj",
  "camera": {"fovy": 180}})",
         "s.json:2:14: error: camera.fovy: must be between 0.001 and 179 [invalid-scene]\n"},
    };
    for (const auto& [text, message] : cases) {
        write_text(dir / "s.json", text);
        const RunResult r = mmm({"render", "--scene", "s.json", "-o", "out.png"});
        EXPECT_EQ(r.exit_code, 1) << text;
        EXPECT_EQ(r.err, message);
    }
    std::filesystem::remove(dir / "s.json");
    expect_untouched();
}

TEST_F(Refusals, FlagsNameTheSceneKeyTheyCombineWith) {
    write_text(dir / "s.json", R"({"mesh_a": "cube.obj", "camera": {"eye": [0, 5, 0]}})");
    const RunResult r = mmm({"render", "--scene", "s.json", "--target", "0,0,0", "-o", "out.png"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, usage("render", "the up vector 0,1,0 is parallel to the view direction (camera.eye 0,5,0 → "
                                     "--target 0,0,0); give --up"));
    std::filesystem::remove(dir / "s.json");
    expect_untouched();
}

// ---- nothing to draw, wrong format -----------------------------------------------------------

TEST_F(Refusals, InputLimitFlagsLowerAndRaiseTheReadersLimits) {
    const RunResult texture = mmm({"render", "cube.obj", "--max-texture-pixels", "65535", "-o", "out.png"});
    EXPECT_EQ(texture.exit_code, 1);
    EXPECT_EQ(texture.err, "checker.png: error: image too large: 256 x 256 pixels [too-large]\n");
    const RunResult mesh = mmm({"render", "cube.obj", "--max-file-bytes", "100", "-o", "out.png"});
    EXPECT_EQ(mesh.exit_code, 1);
    EXPECT_NE(mesh.err.find("cube.obj: error: cannot read: the file has "), std::string::npos) << mesh.err;
    EXPECT_NE(mesh.err.find(" bytes, more than the limit of 100 "), std::string::npos) << mesh.err;
    for (const char* bad : {"1e5", "0", "-3", "2x"}) {
        const RunResult r = mmm({"render", "cube.obj", "--max-texture-pixels", bad, "-o", "out.png"});
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_EQ(r.err.substr(0, 43), "mmm render: error: --max-texture-pixels: ex") << r.err;
    }
    EXPECT_EQ(mmm({"render", "cube.obj", "--max-file-bytes", "12x", "-o", "out.png"}).exit_code, 2);
    expect_untouched();
    // Exactly at the limits the same render works.
    const RunResult at = mmm({"render", "cube.obj", "--max-texture-pixels", "65536", "--max-file-bytes", "1M", "-o",
                              "at.png", "-q"});
    EXPECT_EQ(at.exit_code, 0) << at.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "at.png"));
}

TEST_F(Refusals, NothingToDraw) {
    write_text(dir / "empty.obj", "");
    write_text(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    for (const std::string name : {"empty.obj", "points.obj"}) {
        const RunResult r = mmm({"render", name, "-o", "out.png"});
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_EQ(r.err, name + ": error: no triangles, lines or points to draw [invalid-scene]\n");
        const RunResult s = mmm({"sequence", name, name, "--frames", "2", "-o", "seq"});
        EXPECT_EQ(s.exit_code, 1);
        EXPECT_EQ(s.err, name + ": error: no triangles, lines or points to draw [invalid-scene]\n" + name +
                             ": error: no triangles, lines or points to draw [invalid-scene]\n");
        EXPECT_FALSE(std::filesystem::exists(dir / "seq"));
        std::filesystem::remove(dir / name);
    }
    expect_untouched();
}

TEST_F(Refusals, AMeshThatIsNotObj) {
    write_text(dir / "cube.gltf", R"({"asset": {"version": "2.0"}})");
    std::string binary = "v 0 0 0\n";
    for (int i = 1; i < 32; ++i) binary += static_cast<char>(i == 10 ? 11 : i);
    write_text(dir / "blob.obj", binary);
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        // A glTF A is read as glTF (gltf_scene_test.cpp); this one has nothing to draw.
        {{"render", "cube.gltf", "-o", "out.png"}, "cube.gltf: error: scenes: the file has no scene to draw [invalid-scene]\n"},
        {{"render", "cube.obj", "cube.gltf", "-o", "out.png"},
         "cube.gltf: error: mmm reads Wavefront OBJ meshes (.obj); this file's extension is '.gltf' [wrong-format]\n"},
        // (`mmm info` reads glTF itself: gltf_info_test.cpp; .stl, .3ds, ... through assimp:
        // assimp_cli_test.cpp). USD is neither mmm's nor assimp 5.2's.
        {{"info", "cube.usd"},
         "cube.usd: error: mmm reads Wavefront OBJ meshes (.obj); this file's extension is '.usd' [wrong-format]\n"},
        {{"morph", "cube.obj", "cube.gltf", "--t", "0.5", "-o", "out.png"},
         "cube.gltf: error: mmm reads Wavefront OBJ meshes (.obj); this file's extension is '.gltf' [wrong-format]\n"},
        {{"render", "blob.obj", "-o", "out.png"}, "blob.obj: error: not a Wavefront OBJ file: the content is binary [wrong-format]\n"},
    };
    for (const auto& [args, message] : cases) {
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 1) << message;
        EXPECT_EQ(r.err, message);
        EXPECT_EQ(r.out, "");
    }
    // A NUL byte is the reader's to report, with its line and column.
    write_text(dir / "nul.obj", std::string("v 0 0 0\nv 1\0 0 0\n", 16));
    const RunResult nul = mmm({"render", "nul.obj", "-o", "out.png"});
    EXPECT_EQ(nul.exit_code, 1);
    EXPECT_EQ(nul.err, loader_stderr("nul.obj", dir.path()));
    EXPECT_NE(nul.err.find("nul.obj:2:4: error: "), std::string::npos) << nul.err;
    for (const char* name : {"cube.gltf", "blob.obj", "nul.obj"}) std::filesystem::remove(dir / name);
    expect_untouched();
}

TEST_F(Refusals, ADirectoryOrADeviceIsNotAnInputFile) {
    std::filesystem::create_directory(dir / "folder.obj");
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"render", "folder.obj", "-o", "out.png"}, "folder.obj: error: is a directory [file-unreadable]\n"},
        {{"render", "/dev/null", "-o", "out.png"}, "/dev/null: error: is not a regular file [file-unreadable]\n"},
        {{"info", "folder.obj"}, "folder.obj: error: is a directory [file-unreadable]\n"},
        {{"render", "--scene", "folder.obj", "-o", "out.png"}, "folder.obj: error: is a directory [file-unreadable]\n"},
    };
    for (const auto& [args, message] : cases) {
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 1) << message;
        EXPECT_EQ(r.err, message);
    }
    const RunResult diff = mmm({"diff", "folder.obj", "out.png"});
    EXPECT_EQ(diff.exit_code, 2);
    EXPECT_EQ(diff.err, "folder.obj: error: is a directory [file-unreadable]\n");
    std::filesystem::remove(dir / "folder.obj");
    expect_untouched();
}

// ---- morph overflow --------------------------------------------------------------------------

TEST_F(Refusals, AMorphThatOverflowsWritesNothing) {
    write_triangle("a.obj", "0 0 0");
    write_triangle("b.obj", "3e38 0 0");
    const RunResult morph = mmm({"morph", "a.obj", "b.obj", "--t", "1e6", "-o", "out.png"});
    EXPECT_EQ(morph.exit_code, 1);
    EXPECT_EQ(morph.err, "mmm morph: error: the morph at t = 1e+06 overflows: vertex 0 position is inf [non-finite-number]\n");
    EXPECT_EQ(morph.out, "");
    const RunResult render = mmm({"render", "a.obj", "b.obj", "--t", "1e6", "-o", "out.png"});
    EXPECT_EQ(render.exit_code, 1);
    EXPECT_EQ(render.err, "b.obj: error: the morph at t = 1e+06 overflows: vertex 0 position is inf [invalid-scene]\n");
    // The same pair at a t that stays finite is fine.
    const RunResult fine = mmm({"morph", "a.obj", "b.obj", "--t", "0.5", "-q", "-o", "mid.obj"});
    EXPECT_EQ(fine.exit_code, 0) << fine.err;
    std::filesystem::remove(dir / "a.obj");
    std::filesystem::remove(dir / "b.obj");
    std::filesystem::remove(dir / "mid.obj");
    expect_untouched();
}

// ---- diff ------------------------------------------------------------------------------------

TEST_F(Refusals, DiffThresholdsOutOfRange) {
    ASSERT_EQ(mmm({"render", "cube.obj", "--size", "16x16", "-q", "-o", "a.png"}).exit_code, 0);
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"--fail", "-1"}, "--fail: must be a finite number >= 0, got -1"},
        {{"--fail", "nan"}, "--fail: must be a finite number >= 0, got nan"},
        {{"--warn", "inf"}, "--warn: must be a finite number >= 0, got inf"},
        {{"--fail-percent", "200"}, "--fail-percent: must be between 0 and 100, got 200"},
        {{"--warn-percent", "-0.5"}, "--warn-percent: must be between 0 and 100, got -0.5"},
        {{"--hard-fail", "-1"}, "--hard-fail: must be a number >= 0, got -1"},
        {{"--hard-warn", "nan"}, "--hard-warn: must be a number >= 0, got nan"},
        {{"--scale", "-2"}, "--scale: must be a finite number >= 0, got -2"},
    };
    for (const auto& [flags, message] : cases) {
        std::vector<std::string> args{"diff", "a.png", "a.png", "-o", "out.png"};
        args.insert(args.end(), flags.begin(), flags.end());
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 2) << message;
        EXPECT_EQ(r.err, usage("diff", message));
        EXPECT_EQ(r.out, "");
    }
    // The ends of the ranges are accepted: identical images pass.
    const RunResult edge = mmm({"diff", "a.png", "a.png", "--fail", "0", "--fail-percent", "100", "--hard-fail", "inf", "-q"});
    EXPECT_EQ(edge.exit_code, 0) << edge.err;
    std::filesystem::remove(dir / "a.png");
    expect_untouched();
}

TEST_F(Refusals, DiffWarnsWhenChannelCountsDiffer) {
    // A 2x1 binary PPM (RGB) and the same pixels as a PNG (RGBA, alpha 1).
    write_text(dir / "rgb.ppm", std::string("P6\n2 1\n255\n") + std::string("\x10\x20\x30\x40\x50\x60", 6));
    write_text(dir / "grey.pgm", std::string("P5\n2 1\n255\n") + std::string("\x10\x40", 2));
    const imageio::ImageResult rgb = imageio::read_image(dir / "rgb.ppm");
    ASSERT_TRUE(rgb.ok());
    ASSERT_EQ(rgb.channels, 3);
    ASSERT_EQ(imageio::write_image(dir / "rgba.png", rgb.image), "");
    const RunResult r = mmm({"diff", "rgba.png", "rgb.ppm", "--json"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "rgb.ppm: warning: 3 channels compared as RGBA (alpha 1) [channels-expanded]\n");
    const RunResult grey = mmm({"diff", "grey.pgm", "rgb.ppm", "--json"});
    EXPECT_EQ(grey.exit_code, 1);  // grey 0x10 vs 0x10 0x20 0x30 differs
    EXPECT_EQ(grey.err, "grey.pgm: warning: 1 channel (grey) compared as RGBA (R = G = B, alpha 1) [channels-expanded]\n");
    const RunResult same = mmm({"diff", "rgb.ppm", "rgb.ppm", "-q"});
    EXPECT_EQ(same.exit_code, 0);
    EXPECT_EQ(same.err, "");
}

// ---- scene files, diagnostics caps, demo, version --------------------------------------------

TEST_F(Refusals, DuplicateSceneKeysAreErrors) {
    write_text(dir / "s.json", "{\"mesh_a\": \"cube.obj\",\n \"t\": 0,\n \"camera\": {\"eye\": [1, 2, 3], \"eye\": [4, 5, 6]},\n"
                               " \"lights\": [{\"direction\": [1, 0, 0]}, {\"direction\": [0, 1, 0], \"direction\": [1, 1, 1]}],\n"
                               " \"camera\": {\"eye\": [7, 8, 9]},\n \"t\": 1}\n");
    const RunResult r = mmm({"render", "--scene", "s.json", "-o", "out.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err,
              "s.json:3:31: error: camera.eye: duplicate key (first at line 3, column 13) [invalid-scene]\n"
              "s.json:4:64: error: lights[1].direction: duplicate key (first at line 4, column 40) [invalid-scene]\n"
              "s.json:5:2: error: camera: duplicate key (first at line 3, column 2) [invalid-scene]\n"
              "s.json:6:2: error: t: duplicate key (first at line 2, column 2) [invalid-scene]\n");
    std::filesystem::remove(dir / "s.json");
    expect_untouched();
}

TEST_F(Refusals, WarningsAreCappedPerFile) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n";
    for (int i = 0; i < 60; ++i) text += "usemtl m" + std::to_string(i) + "\nf 1//1 2//1 3//1\n";
    write_text(dir / "many.obj", text);
    const std::vector<core::Diagnostic> all = loader_diagnostics("many.obj", dir.path());
    ASSERT_EQ(all.size(), 60u);
    std::string expected;
    for (std::size_t i = 0; i < 50; ++i) expected += core::format_diagnostic(all[i]) + "\n";
    expected += "many.obj: warning: 10 more warnings not shown [diagnostics-truncated]\n";
    const RunResult r = mmm({"info", "many.obj"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, expected);
}

TEST_F(Refusals, TheReadersErrorCapIsSaid) {
    std::string text;
    for (int i = 0; i < 80; ++i) text += "v 1 2 x\n";
    write_text(dir / "bad.obj", text);
    const std::vector<core::Diagnostic> all = loader_diagnostics("bad.obj", dir.path());
    ASSERT_EQ(all.size(), 50u);
    std::string expected;
    for (const core::Diagnostic& d : all) expected += core::format_diagnostic(d) + "\n";
    expected += "bad.obj: error: stopped after 50 errors; the rest of the file was not checked [diagnostics-truncated]\n";
    const RunResult r = mmm({"info", "bad.obj"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, expected);
}

TEST(DemoAssets, ExistingFilesAreKeptUnlessForce) {
    TempDir dir;
    write_text(dir / "assets/cube.obj", "mine");
    const RunResult r = run_mmm({"demo", "--assets", "assets", "-o", "out.png"}, dir.path());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "assets/cube.obj: error: already exists; give --force to overwrite the demo files [output-unwritable]\n");
    EXPECT_EQ(read_text(dir / "assets/cube.obj"), "mine");
    EXPECT_EQ(list_dir(dir / "assets"), std::vector<std::string>{"cube.obj"});
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
    const RunResult forced = run_mmm({"demo", "--assets", "assets", "--force", "-q", "-o", "out.png"}, dir.path());
    EXPECT_EQ(forced.exit_code, 0) << forced.err;
    EXPECT_EQ(read_text(dir / "assets/cube.obj"), std::string(cli::k_demo_cube_obj));
    EXPECT_TRUE(std::filesystem::exists(dir / "out.png"));
}

TEST(Version, PrintsTheVersionAndThePixelContract) {
    TempDir dir;
    const RunResult r = run_mmm({"--version"}, dir.path());
    EXPECT_EQ(r.exit_code, 0);
    // The child runs on this CPU with this environment, so it picks the kernels this process does.
    EXPECT_EQ(r.out, std::string("mmm ") + MMM_PROJECT_VERSION + "\npixel contract " +
                         std::to_string(core::k_pixel_contract_version) + "\nmorph kernels " +
                         std::string(morph::kernel_isa_name(morph::kernel_isa())) + "\n");
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(core::k_pixel_contract_version, 2);  // raising it means every golden is re-rendered
}

TEST(Version, MmmMaxIsaCapsTheMorphKernels) {
    TempDir dir;
    const char* before = std::getenv("MMM_MAX_ISA");
    const std::string saved = before != nullptr ? before : "";
    ::setenv("MMM_MAX_ISA", "baseline", 1);
    const RunResult r = run_mmm({"--version"}, dir.path());
    if (before != nullptr) ::setenv("MMM_MAX_ISA", saved.c_str(), 1); else ::unsetenv("MMM_MAX_ISA");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("\nmorph kernels baseline\n"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace mmm::test

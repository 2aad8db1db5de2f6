// Where OpenImageIO is mapped: only in a process that meets a format mmm does not decode itself.
// Each test runs its work in a child process (a death test's fork) and reads the child's own
// /proc/self/maps, so the parent never loads the module and the tests do not depend on their
// order. Also: what happens when the module is not installed (MMM_MODULE_DIR pointing at an
// empty folder), and the --png-compression flag and scene key.
//
// Built as its own executable (image_module_tests, see CMakeLists.txt): loaders_tests reads TGA
// files and so maps OpenImageIO itself.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "commands.hpp"
#include "mmm/imageio/imageio.hpp"

namespace mmm::imageio {
namespace {

namespace fs = std::filesystem;

const fs::path k_textures = MMM_TEXTURE_TEST_DATA;
const fs::path k_golden = MMM_GOLDEN_DIR;

bool maps_open_image_io() {
    std::ifstream maps("/proc/self/maps");
    const std::string text((std::istreambuf_iterator<char>(maps)), std::istreambuf_iterator<char>());
    return text.find("libOpenImageIO") != std::string::npos;
}

/// Runs `mmm ARGS...` in this process; returns its exit code.
int run_mmm(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string command = args.front();
    int (*run)(int, char**) = command == "render" ? cli::cmd_render : command == "diff" ? cli::cmd_diff : cli::cmd_golden;
    return run(static_cast<int>(args.size()), argv.data());
}

class OiioModule : public ::testing::Test {
protected:
    void SetUp() override {
        // Each child is a fresh run of its test (not a bare fork), so nothing a previous test
        // loaded is in it.
        GTEST_FLAG_SET(death_test_style, "threadsafe");
        dir_ = fs::temp_directory_path() / ("mmm_oiio_module_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

/// The child's verdict: exit 0 when `ok`, else print `why` and exit 1.
[[noreturn]] void finish(bool ok, const std::string& why) {
    if (!ok) std::fprintf(stderr, "%s\n", why.c_str());
    std::exit(ok ? 0 : 1);
}

TEST_F(OiioModule, RendersReadingAndWritingPngExrAndPicNeverMapOpenImageIO) {
    ASSERT_FALSE(maps_open_image_io());
    const auto child = [&] {
            // Two PNG textures in, PNG and EXR out; then the PIC golden scene, and every built-in
            // format read back.
            const std::string scene = (k_golden / "spot_dissolve_half" / "scene.json").string();
            const std::string pic_scene = (k_golden / "texture_formats_pic" / "scene.json").string();
            const std::string png = (dir_ / "a.png").string(), exr = (dir_ / "a.exr").string();
            bool ok = run_mmm({"render", "-q", "--scene", scene, "--size", "64x64", "-o", png}) == 0;
            ok = ok && run_mmm({"render", "-q", "--scene", scene, "--size", "64x64", "-o", exr}) == 0;
            ok = ok && run_mmm({"render", "-q", "--scene", pic_scene, "--size", "64x64", "-o", png}) == 0;
            ok = ok && imageio::read_image(png).ok() && imageio::read_image(exr).ok();
            ok = ok && imageio::read_image(k_textures / "marker_mixed_rle.pic").ok() && imageio::read_image(k_textures / "marker_rgb_half.exr").ok();
            finish(ok && !maps_open_image_io(), ok ? "libOpenImageIO is mapped" : "a render or read failed");
    };
    EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

TEST_F(OiioModule, ReadingATgaMapsOpenImageIO) {
    // The other half of the proof: the check above would pass if /proc/self/maps never named it.
    const auto child = [&] {
            const bool before = maps_open_image_io();
            const imageio::ImageResult tga = imageio::read_image(k_textures / "marker_rgb24.tga");
            finish(!before && tga.ok() && tga.format == "targa" && maps_open_image_io(), "TGA not read through the module");
    };
    EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

TEST_F(OiioModule, WithoutTheModuleOtherFormatsAreFormatUnavailable) {
    const fs::path empty = dir_ / "no_modules";
    fs::create_directories(empty);
    const fs::path tga = k_textures / "marker_rgb24.tga";
    const std::string expected = tga.string() +
                                 ": error: reading TGA files needs the OpenImageIO module (mmm_oiio.so was not found in " +
                                 empty.string() + "; install mmm with it, or set MMM_MODULE_DIR to its folder) [format-unavailable]";
    const auto child = [&] {
            ::setenv("MMM_MODULE_DIR", empty.c_str(), 1);
            const imageio::ImageResult r = imageio::read_image(tga);
            const bool read_ok = r.diagnostics.size() == 1 && r.diagnostics[0].code == core::DiagCode::format_unavailable &&
                                 core::format_diagnostic(r.diagnostics[0]) == expected;
            core::Image image;
            image.width = image.height = 1;
            image.rgba = {1, 0, 0, 1};
            const std::string write_error = imageio::write_image(dir_ / "out.tga", image);
            const bool write_ok = write_error.find("writing TGA files needs the OpenImageIO module") != std::string::npos &&
                                  !fs::exists(dir_ / "out.tga");
            // PNG needs no module.
            const bool png_ok = imageio::write_image(dir_ / "out.png", image).empty() && imageio::read_image(dir_ / "out.png").ok();
            finish(read_ok && write_ok && png_ok && !maps_open_image_io(),
                   (r.diagnostics.empty() ? std::string("no diagnostic") : core::format_diagnostic(r.diagnostics[0])) + " | " + write_error);
    };
    EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

std::vector<float> decoded(const fs::path& path) {
    const imageio::ImageResult r = imageio::read_image(path);
    EXPECT_TRUE(r.ok()) << path;
    return r.image.rgba;
}

TEST_F(OiioModule, PngCompressionFlagChangesTheBytesNotThePixels) {
    const std::string scene = (k_golden / "spot_dissolve_half" / "scene.json").string();
    const fs::path fast = dir_ / "fast.png", store = dir_ / "store.png", small = dir_ / "small.png";
    ASSERT_EQ(run_mmm({"render", "-q", "--scene", scene, "--size", "96x96", "-o", fast.string()}), 0);
    ASSERT_EQ(run_mmm({"render", "-q", "--scene", scene, "--size", "96x96", "--png-compression", "0", "-o", store.string()}), 0);
    ASSERT_EQ(run_mmm({"render", "-q", "--scene", scene, "--size", "96x96", "--png-compression", "9", "-o", small.string()}), 0);
    EXPECT_GT(fs::file_size(store), 96u * 96u * 4u);  // level 0 stores: at least the raw RGBA
    EXPECT_LT(fs::file_size(small), fs::file_size(fast));
    EXPECT_EQ(decoded(store), decoded(fast));
    EXPECT_EQ(decoded(small), decoded(fast));
}

std::string bytes_of(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(OiioModule, ARendersPngIsTheSameFileOnAnyThreadCount) {
    // 512 x 512: several of the encoder's bands, deflated on the render's threads.
    const std::string scene = (k_golden / "spot_dissolve_half" / "scene.json").string();
    std::vector<std::string> files;
    for (const char* threads : {"1", "2", "3"}) {
        const fs::path out = dir_ / (std::string("threads_") + threads + ".png");
        ASSERT_EQ(run_mmm({"render", "-q", "--scene", scene, "--size", "512x512", "--threads", threads, "-o", out.string()}), 0);
        files.push_back(bytes_of(out));
    }
    ASSERT_GT(files[0].size(), 1000u);
    EXPECT_TRUE(files[1] == files[0]);
    EXPECT_TRUE(files[2] == files[0]);
}

TEST_F(OiioModule, PngCompressionOutOfRangeIsAUsageError) {
    const std::string scene = (k_golden / "spot_dissolve_half" / "scene.json").string();
    const fs::path out = dir_ / "x.png";
    for (const char* level : {"10", "-1", "x", "2.5"})
        EXPECT_EQ(run_mmm({"render", "--scene", scene, "--png-compression", level, "-o", out.string()}), 2) << level;
    const std::string png = (k_textures / "marker.png").string();
    EXPECT_EQ(run_mmm({"diff", png, png, "--png-compression", "10", "-o", out.string()}), 2);
    EXPECT_EQ(run_mmm({"golden", "check", "--png-compression", "-3"}), 2);
    EXPECT_FALSE(fs::exists(out));
    // The scene key: a bad value is a scene error (exit 1), a good one is used.
    std::ofstream(dir_ / "bad.json") << R"({"mesh_a": ")" << (k_golden / "assets" / "generated" / "quad_face.obj").string()
                                     << R"(", "output": {"path": "x.png", "png_compression": 12}})";
    EXPECT_EQ(run_mmm({"render", "--scene", (dir_ / "bad.json").string()}), 1);
    EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

}  // namespace
}  // namespace mmm::imageio

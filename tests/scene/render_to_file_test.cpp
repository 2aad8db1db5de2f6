// scene::render_to_file: a PNG streamed band by band from the renderer's 8-bit rows into the
// encoder is the file write_framebuffer writes from the whole float frame, byte for byte, for
// golden scenes of every kind (textures, lights, the debug views made per tile and the depth
// view made from the whole frame, a skinned glTF), on 1 and 3 threads; an EXR keeps its float
// colour and depth; a cancelled draw writes nothing and leaves the old file.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "mmm/imageio/imageio.hpp"
#include "mmm/scene/scene.hpp"

namespace mmm::scene {
namespace {

namespace fs = std::filesystem;

std::string file_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct TempDir {
    fs::path path = fs::temp_directory_path() /
                    ("mmm_render_to_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    TempDir() { fs::create_directories(path); }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

PreparedScene golden_scene(const std::string& name) {
    const SceneSpecResult loaded = load_scene_json(fs::path(MMM_GOLDEN_DIR) / name / "scene.json");
    EXPECT_TRUE(loaded.ok()) << name;
    PreparedScene prepared = prepare_scene(loaded.spec);
    EXPECT_TRUE(prepared.ok()) << name;
    return prepared;
}

TEST(RenderToFile, StreamedPngIsTheFileOfTheWholeFrame) {
    TempDir dir;
    for (const char* name : {"article_cube", "tex_floor_trilinear", "lights_two_sided", "debug_depth", "debug_overdraw",
                             "debug_wireframe", "gltf_skin_cesium_man_f0", "spot_dissolve_half"}) {
        const PreparedScene prepared = golden_scene(name);
        ASSERT_EQ(write_framebuffer(dir.path / "whole.png", render_scene(prepared, 2)), "") << name;
        const std::string expected = file_bytes(dir.path / "whole.png");
        ASSERT_GT(expected.size(), 100u);
        for (int threads : {1, 3}) {
            raster::DrawOptions options;
            options.threads = threads;
            raster::DrawStats stats;
            ASSERT_EQ(render_to_file(prepared, options, dir.path / "streamed.png", {}, &stats), "") << name;
            EXPECT_FALSE(stats.cancelled);
            EXPECT_EQ(file_bytes(dir.path / "streamed.png"), expected) << name << ", " << threads << " threads";
        }
    }
}

TEST(RenderToFile, ExrKeepsFloatColourAndDepth) {
    TempDir dir;
    const PreparedScene prepared = golden_scene("lights_spot_cone");
    const raster::Framebuffer whole = render_scene(prepared, 2);
    ASSERT_EQ(render_to_file(prepared, raster::DrawOptions{}, dir.path / "out.exr"), "");
    const imageio::ImageResult back = imageio::read_image(dir.path / "out.exr");
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back.image.rgba.size(), whole.color.size() * 4);
    bool same = true;
    for (std::size_t p = 0; p < whole.color.size(); ++p) {
        for (int c = 0; c < 4; ++c) same = same && back.image.rgba[4 * p + c] == whole.color[p][c];
    }
    EXPECT_TRUE(same);
    ASSERT_EQ(write_framebuffer(dir.path / "whole.exr", whole), "");
    EXPECT_EQ(file_bytes(dir.path / "out.exr"), file_bytes(dir.path / "whole.exr"));  // depth included
}

TEST(RenderToFile, CancelledDrawLeavesTheOldFile) {
    TempDir dir;
    const fs::path target = dir.path / "kept.png";
    { std::ofstream(target) << "old bytes"; }
    const PreparedScene prepared = golden_scene("article_cube");
    const std::atomic<bool> cancel{true};
    raster::DrawOptions options;
    options.cancel = &cancel;
    raster::DrawStats stats;
    EXPECT_EQ(render_to_file(prepared, options, target, {}, &stats), "the draw was cancelled");
    EXPECT_TRUE(stats.cancelled);
    EXPECT_EQ(file_bytes(target), "old bytes");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace mmm::scene

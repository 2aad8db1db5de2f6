// The planes a draw keeps and the bands it streams: 8-bit rows made tile by tile, float rows,
// depth, render() and render_bands() give the same bits as the float framebuffer of before
// (to_rgba8 of its colour), in every debug view, at every thread count; the bands come once
// each, top first; a writer that says stop, and a cancelled draw, end the stream.
#include <atomic>
#include <cstring>

#include <gtest/gtest.h>

#include "raster_test_util.hpp"

namespace mmm::raster {
namespace {

// A lit sphere in front of a jittered floor: overlapping layers (overdraw > 1), background at
// the corners, a size that is no multiple of the 64-pixel tiles and more than two bands high.
struct Layers {
    test::OwnedMesh mesh;
    Scene scene;
    Layers()
    {
        mesh = test::uv_sphere(30, 60);
        const test::OwnedMesh floor = test::jittered_grid(12, 12, -3.0f, 3.0f, -3.0f, 3.0f, -1.5f, 0.3f, 5);
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(), floor.positions.begin(), floor.positions.end());
        mesh.normals.insert(mesh.normals.end(), floor.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
        mesh.texcoords.insert(mesh.texcoords.end(), floor.texcoords.begin(), floor.texcoords.end());
        for (std::uint32_t i : floor.indices) mesh.indices.push_back(base + i);
        scene.width = 203;
        scene.height = 150;
        scene.background = glm::vec4(0.1f, 0.2f, 0.3f, 1.0f);
        scene.lights = {Light{}};
    }
};

Framebuffer reference(const Layers& l, int threads)
{
    Framebuffer fb;  // the default planes: float colour and depth
    DrawOptions options;
    options.threads = threads;
    render(l.mesh.view(), l.scene, options, fb);
    return fb;
}

// Every band render_bands hands out, joined, and the order they came in.
struct Joined {
    std::vector<std::uint8_t> rgba8;
    std::vector<glm::vec4> color;
    std::vector<float> depth;
    std::vector<int> y0s;
    bool in_order = true;
};

Joined joined_bands(const Layers& l, int threads, const Planes& planes, DrawStats* stats = nullptr)
{
    Joined j;
    BandOutput out;
    out.planes = planes;
    out.write = [&](const FrameBand& band) {
        const int expected = j.y0s.empty() ? 0 : j.y0s.back() + k_band_rows;
        j.in_order = j.in_order && band.y0 == expected && band.width == l.scene.width &&
                     band.rows == std::min(k_band_rows, l.scene.height - band.y0);
        j.y0s.push_back(band.y0);
        const std::size_t n = static_cast<std::size_t>(band.rows) * static_cast<std::size_t>(band.width);
        if (band.rgba8) j.rgba8.insert(j.rgba8.end(), band.rgba8, band.rgba8 + 4 * n);
        if (band.color) j.color.insert(j.color.end(), band.color, band.color + n);
        if (band.depth) j.depth.insert(j.depth.end(), band.depth, band.depth + n);
        return true;
    };
    DrawOptions options;
    options.threads = threads;
    const DrawStats s = render_bands(l.mesh.view(), l.scene, options, out);
    if (stats) *stats = s;
    return j;
}

class FramePlanes : public ::testing::TestWithParam<DebugView> {};

TEST_P(FramePlanes, EightBitPlaneIsTheRoundedColour)
{
    Layers l;
    l.scene.debug_view = GetParam();
    const Framebuffer full = reference(l, 1);
    const std::vector<std::uint8_t> expected = full.to_rgba8();
    ASSERT_EQ(expected.size(), 203u * 150u * 4u);
    for (int threads : {1, 2, 3}) {
        Framebuffer bytes;
        bytes.keep = Planes{true, false, false};
        DrawOptions options;
        options.threads = threads;
        render(l.mesh.view(), l.scene, options, bytes);
        EXPECT_TRUE(bytes.color.empty());
        EXPECT_TRUE(bytes.depth.empty());
        EXPECT_EQ(bytes.rgba8, expected) << threads << " threads";
        EXPECT_EQ(bytes.to_rgba8(), expected);
    }
}

TEST_P(FramePlanes, BandsJoinToTheFramebuffer)
{
    Layers l;
    l.scene.debug_view = GetParam();
    const Framebuffer full = reference(l, 2);
    for (int threads : {1, 2, 5}) {
        DrawStats stats;
        const Joined j = joined_bands(l, threads, Planes{true, true, true}, &stats);
        EXPECT_FALSE(stats.cancelled);
        EXPECT_TRUE(j.in_order);
        EXPECT_EQ(j.y0s, (std::vector<int>{0, 64, 128})) << threads << " threads";
        EXPECT_EQ(j.rgba8, full.to_rgba8());
        EXPECT_TRUE(j.color == full.color);
        EXPECT_EQ(0, std::memcmp(j.depth.data(), full.depth.data(), full.depth.size() * sizeof(float)));
        EXPECT_EQ(j.depth.size(), full.depth.size());
    }
    const Joined bytes_only = joined_bands(l, 2, Planes{true, false, false});
    EXPECT_EQ(bytes_only.rgba8, full.to_rgba8());
    EXPECT_TRUE(bytes_only.color.empty());
    EXPECT_TRUE(bytes_only.depth.empty());
}

INSTANTIATE_TEST_SUITE_P(Views, FramePlanes,
                         ::testing::Values(DebugView::none, DebugView::depth, DebugView::coverage, DebugView::overdraw,
                                           DebugView::wireframe, DebugView::triangle_id, DebugView::normals));

TEST(FramePlanes, KeepingNoPlaneStillDraws)
{
    Layers l;
    Framebuffer all;
    const DrawStats full = render(l.mesh.view(), l.scene, DrawOptions{}, all);
    Framebuffer none;
    none.keep = Planes{false, false, false};
    const DrawStats counted = render(l.mesh.view(), l.scene, DrawOptions{}, none);
    EXPECT_GT(full.fragments, 0u);
    EXPECT_EQ(counted.fragments, full.fragments);
    EXPECT_FALSE(counted.cancelled);
    EXPECT_TRUE(none.color.empty() && none.depth.empty() && none.rgba8.empty());
    EXPECT_EQ(none.width, 203);
}

TEST(FramePlanes, RoundingIsOfTheFloatProduct)
{
    // 0x1.0101p-9 · 255 rounds to the float just below one half: 0 (adding 0.5 in float would
    // round the sum up to 1 and give 1). The plane and to_rgba8 share the function.
    Framebuffer fb;
    fb.resize(1, 1);
    fb.color[0] = glm::vec4(0x1.0101p-9f, 0.5f / 255.0f, 127.5f / 255.0f, 0.0f);
    ASSERT_LT(0x1.0101p-9f * 255.0f, 0.5f);
    EXPECT_EQ(fb.to_rgba8(), (std::vector<std::uint8_t>{0, 1, 128, 0}));
}

TEST(FramePlanes, NothingToDrawIsTheBackground)
{
    Layers l;
    l.mesh = {};
    const Joined j = joined_bands(l, 2, Planes{true, false, true});
    ASSERT_EQ(j.rgba8.size(), 203u * 150u * 4u);
    const std::uint8_t expected[4] = {26, 51, 77, 255};  // round(0.1 · 255), round(0.2 · 255), ...
    for (std::size_t i = 0; i < j.rgba8.size(); ++i) ASSERT_EQ(j.rgba8[i], expected[i % 4]) << i;
    for (float z : j.depth) ASSERT_EQ(z, 1.0f);
}

TEST(FramePlanes, WriterThatStopsEndsTheStream)
{
    Layers l;
    l.scene.height = 400;  // 7 bands
    for (int threads : {1, 2, 4}) {
        int calls = 0;
        BandOutput out;
        out.write = [&](const FrameBand&) { return ++calls < 2; };
        DrawOptions options;
        options.threads = threads;
        const DrawStats stats = render_bands(l.mesh.view(), l.scene, options, out);
        EXPECT_TRUE(stats.cancelled);
        EXPECT_EQ(calls, 2) << threads << " threads";
    }
}

TEST(FramePlanes, CancelledDrawEndsTheStream)
{
    Layers l;
    l.scene.height = 400;
    for (int threads : {1, 3}) {
        std::atomic<bool> cancel{false};
        int calls = 0;
        BandOutput out;
        out.write = [&](const FrameBand&) {
            ++calls;
            cancel = true;  // after the first band
            return true;
        };
        DrawOptions options;
        options.threads = threads;
        options.cancel = &cancel;
        const DrawStats stats = render_bands(l.mesh.view(), l.scene, options, out);
        EXPECT_TRUE(stats.cancelled);
        EXPECT_GE(calls, 1);
        EXPECT_LT(calls, 7) << threads << " threads";
    }
}

}  // namespace
}  // namespace mmm::raster

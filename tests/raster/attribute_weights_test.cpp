// Which positions weight the attributes (raster/src/fragment.cpp): coverage and depth use the
// snapped 24.8 positions, colours and uv the unsnapped window positions, except on a sliver that
// snapping changed much, which keeps the snapped weights.
#include <gtest/gtest.h>

#include "stages.hpp"

namespace mmm::raster {
namespace {

// One triangle drawn straight into an 8×2 tile through the coverage and the shading pass, with
// red, green and blue corners, from screen vertices given exactly (snapped position and offset).
class OneTriangle {
public:
    OneTriangle()
    {
        scene_.width = 8;
        scene_.height = 2;
        scene_.lighting = false;
        scene_.background = glm::vec4(0.0f);
        frame_.scene = &scene_;
        frame_.width = scene_.width;
        frame_.height = scene_.height;
        frame_.shaded.resize(3);
        frame_.shaded[0].primary = glm::vec4(1, 0, 0, 1);
        frame_.shaded[1].primary = glm::vec4(0, 1, 0, 1);
        frame_.shaded[2].primary = glm::vec4(0, 0, 1, 1);
        frame_.screen.resize(3);
    }

    /// Draws; returns the fragment count. Colours are then in color(x, y).
    std::uint64_t draw(const detail::ScreenVertex (&screen)[3])
    {
        const std::uint32_t refs[3] = {0, 1, 2};
        for (std::size_t i = 0; i < 3; ++i) frame_.screen[i] = screen[i];
        color_.assign(16, glm::vec4(-1.0f));
        depth_.assign(16, 1.0f);
        visible_.assign(static_cast<std::size_t>(detail::k_tile_size * detail::k_tile_size), detail::Visible{});
        detail::SetupTriangle t;
        if (!detail::make_setup_triangle(screen, refs, scene_.width, scene_.height, t)) return 0;
        detail::TileTarget tile{0, 0, scene_.width, scene_.height, scene_.width, color_.data(), depth_.data(), nullptr, visible_.data()};
        detail::rasterize_triangle(frame_, chunk_, t, tile);
        detail::shade_tile(frame_, tile);
        return tile.fragments;
    }
    glm::vec4 color(int x, int y) const { return color_[static_cast<std::size_t>(y * scene_.width + x)]; }

private:
    Scene scene_;
    detail::FrameContext frame_;
    detail::Chunk chunk_;
    std::vector<glm::vec4> color_;
    std::vector<float> depth_;
    std::vector<detail::Visible> visible_;
};

detail::ScreenVertex vertex(std::int32_t x, std::int32_t y, float x_offset, float y_offset)
{
    detail::ScreenVertex v;
    v.x = x;
    v.y = y;
    v.z = 0.5f;
    v.inv_w = 1.0f;
    v.x_offset = x_offset;
    v.y_offset = y_offset;
    return v;
}

constexpr float k_half_step = 1.0f / 512.0f;  // the most snapping moves a coordinate, in pixels

TEST(AttributeWeights, FollowTheUnsnappedPositionsWhileCoverageFollowsTheSnappedOnes)
{
    // A triangle over the whole 8×2 image; only vertex 2's unsnapped position differs.
    OneTriangle a, b;
    const detail::ScreenVertex snapped[3] = {vertex(0, 0, 0, 0), vertex(8 * 256, 0, 0, 0), vertex(0, 4 * 256, 0, 0)};
    detail::ScreenVertex moved[3] = {snapped[0], snapped[1], snapped[2]};
    moved[2].x_offset = k_half_step;
    moved[2].y_offset = -k_half_step;
    const std::uint64_t fragments = a.draw(snapped);
    EXPECT_EQ(b.draw(moved), fragments);
    EXPECT_GT(fragments, 8u);
    int differ = 0;
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 8; ++x) {
            if (a.color(x, y).r < 0.0f) continue;  // not covered
            ASSERT_GE(b.color(x, y).r, 0.0f);      // the same pixels are covered
            differ += a.color(x, y) != b.color(x, y);
        }
    }
    EXPECT_GT(differ, 0);
    // Pixel (0, 0) of the snapped triangle: the edge values at (0.5, 0.5) px give weights
    // (1 - 1/16 - 1/8, 1/16, 1/8) exactly.
    EXPECT_EQ(a.color(0, 0), glm::vec4(0.8125f, 0.0625f, 0.125f, 1.0f));
}

TEST(AttributeWeights, ASliverThatSnappingChangedMuchKeepsTheSnappedWeights)
{
    // Snapped, (0, 128), (1024, 128), (512, 129) in 1/256 px covers the centres (0.5 + i, 0.5)
    // on its top edge. Unsnapped, that edge lies at y = 0.5 + 1/512 px, below the centres, and
    // the apex only 1/1024 px below it: a quarter of the snapped area, where the centres would
    // get a weight of -2 for the apex. Such a sliver keeps the snapped weights.
    OneTriangle t;
    const detail::ScreenVertex sliver[3] = {vertex(0, 128, 0, k_half_step), vertex(1024, 128, 0, k_half_step),
                                            vertex(512, 129, 0, -k_half_step / 2.0f)};
    EXPECT_EQ(t.draw(sliver), 4u);
    // The snapped edge values at (128 + 256 i, 128): 1024 - p_x, p_x, 0 over the area 1024.
    EXPECT_EQ(t.color(0, 0), glm::vec4(0.875f, 0.125f, 0.0f, 1.0f));
    EXPECT_EQ(t.color(1, 0), glm::vec4(0.625f, 0.375f, 0.0f, 1.0f));
    EXPECT_EQ(t.color(3, 0), glm::vec4(0.125f, 0.875f, 0.0f, 1.0f));
}

}  // namespace
}  // namespace mmm::raster

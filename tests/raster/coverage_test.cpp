// Coverage: the fill rule against an exact reference, closed meshes covering each pixel exactly
// once, degenerate triangles drawing nothing.
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "pipeline.hpp"
#include "raster_test_util.hpp"
#include "stages.hpp"

namespace mmm::raster {
namespace {

using detail::ScreenVertex;

// Draws triangles given directly in 24.8 fixed point through the real setup and rasterizer
// stages, counting per pixel how many covered it (the overdraw counter, before depth).
class FixedPointTarget {
public:
    FixedPointTarget(int width, int height) : width_(width), height_(height)
    {
        EXPECT_LE(width, detail::k_tile_size);  // drawn as one tile
        EXPECT_LE(height, detail::k_tile_size);
        scene_.debug_view = DebugView::overdraw;
        frame_.scene = &scene_;
        frame_.width = width;
        frame_.height = height;
        frame_.shaded.resize(3);
        frame_.screen.resize(3);
        const auto pixels = static_cast<std::size_t>(width * height);
        color_.assign(pixels, glm::vec4(0.0f));
        depth_.assign(pixels, 1.0f);
        counts_.assign(pixels, 0u);
        visible_.resize(static_cast<std::size_t>(detail::k_tile_size * detail::k_tile_size));  // one tile
    }

    /// Draws one triangle; returns its fragment count.
    std::uint64_t draw(const std::int64_t (&x)[3], const std::int64_t (&y)[3])
    {
        const std::uint32_t refs[3] = {0, 1, 2};
        ScreenVertex screen[3];
        for (int i = 0; i < 3; ++i) {
            screen[i].x = static_cast<std::int32_t>(x[i]);
            screen[i].y = static_cast<std::int32_t>(y[i]);
            screen[i].z = 0.5f;
            frame_.screen[static_cast<std::size_t>(i)] = screen[i];
        }
        detail::SetupTriangle t;
        if (!detail::make_setup_triangle(screen, refs, width_, height_, t)) return 0;
        detail::TileTarget tile{0, 0, width_, height_, width_, color_.data(), depth_.data(), counts_.data(), visible_.data()};
        detail::rasterize_triangle(frame_, chunk_, t, tile);
        return tile.fragments;
    }

    void clear() { std::fill(counts_.begin(), counts_.end(), 0u); }
    std::uint32_t count(int px, int py) const { return counts_[static_cast<std::size_t>(py * width_ + px)]; }

private:
    int width_, height_;
    Scene scene_;
    detail::FrameContext frame_;
    detail::Chunk chunk_;
    std::vector<glm::vec4> color_;
    std::vector<float> depth_;
    std::vector<std::uint32_t> counts_;
    std::vector<detail::Visible> visible_;
};

// Whether a pixel centre lies exactly on an edge's line (a tie the fill rule must break).
bool on_some_edge(const std::int64_t (&x)[3], const std::int64_t (&y)[3], int px, int py)
{
    const std::int64_t cx = 512 * std::int64_t{px} + 256, cy = 512 * std::int64_t{py} + 256;
    for (int k = 0; k < 3; ++k) {
        const int a = k, b = (k + 1) % 3;
        if ((2 * x[b] - 2 * x[a]) * (cy - 2 * y[a]) - (2 * y[b] - 2 * y[a]) * (cx - 2 * x[a]) == 0) return true;
    }
    return false;
}

TEST(FillRule, RandomTrianglesMatchTheExactReference)
{
    constexpr int k_width = 48, k_height = 40, k_triangles = 3000;
    FixedPointTarget target(k_width, k_height);
    std::mt19937 rng(12345);
    std::uniform_int_distribution<std::int64_t> coordinate(-16 * 256, (k_width + 16) * 256);
    std::uniform_int_distribution<std::int64_t> small(-3 * 256, 3 * 256);
    std::uniform_int_distribution<int> kind(0, 3);
    long ties = 0;
    for (int n = 0; n < k_triangles; ++n) {
        std::int64_t x[3], y[3];
        const int k = kind(rng);
        for (int i = 0; i < 3; ++i) {
            // Kinds: 0 anywhere; 1 on the half-pixel grid (vertices and edges through pixel
            // centres: ties everywhere); 2 small; 3 small on the half-pixel grid.
            x[i] = (k >= 2 && i > 0) ? x[0] + small(rng) : coordinate(rng);
            y[i] = (k >= 2 && i > 0) ? y[0] + small(rng) : coordinate(rng);
            if (k == 1 || k == 3) {
                x[i] = (x[i] / 128) * 128;
                y[i] = (y[i] / 128) * 128;
            }
        }
        target.clear();
        const std::uint64_t fragments = target.draw(x, y);
        std::uint64_t expected_fragments = 0;
        for (int py = 0; py < k_height; ++py) {
            for (int px = 0; px < k_width; ++px) {
                const bool expected = test::reference_covers(x, y, px, py);
                expected_fragments += expected ? 1u : 0u;
                if (on_some_edge(x, y, px, py)) ++ties;
                ASSERT_EQ(target.count(px, py), expected ? 1u : 0u)
                    << "triangle " << n << " (" << x[0] << "," << y[0] << ") (" << x[1] << "," << y[1] << ") ("
                    << x[2] << "," << y[2] << ") pixel " << px << "," << py;
            }
        }
        ASSERT_EQ(fragments, expected_fragments) << "triangle " << n;
    }
    // The test is only worth something if the tie-breaking was exercised a lot.
    EXPECT_GT(ties, 10000);
}

TEST(FillRule, EdgesThroughPixelCentresAreOwnedOnce)
{
    // A 4×4-pixel square whose corners are pixel centres, split along both diagonals into four
    // triangles: its horizontal, vertical and diagonal edges all run through pixel centres.
    FixedPointTarget target(8, 8);
    const std::int64_t lo = 2 * 256 + 128, hi = 6 * 256 + 128, mid = 4 * 256 + 128;
    const std::int64_t xs[4][3] = {{lo, hi, mid}, {hi, hi, mid}, {hi, lo, mid}, {lo, lo, mid}};
    const std::int64_t ys[4][3] = {{lo, lo, mid}, {lo, hi, mid}, {hi, hi, mid}, {hi, lo, mid}};
    for (int t = 0; t < 4; ++t) target.draw(xs[t], ys[t]);
    // Centres 2..6 lie on the square's closed boundary; the top-left rule keeps the top row
    // (y = 2) and left column (x = 2) and drops the bottom row and right column (6).
    for (int py = 0; py < 8; ++py) {
        for (int px = 0; px < 8; ++px) {
            const bool inside = px >= 2 && px < 6 && py >= 2 && py < 6;
            EXPECT_EQ(target.count(px, py), inside ? 1u : 0u) << px << "," << py;
        }
    }
}

TEST(FillRule, FanAroundAPixelCentreCoversItOnce)
{
    // 16 triangles meeting at a vertex exactly on the centre of pixel (10, 10): that pixel
    // must be drawn by exactly one of them, and no pixel of the fan twice.
    FixedPointTarget target(21, 21);
    const std::int64_t c = 10 * 256 + 128;
    constexpr int k_spokes = 16;
    std::int64_t rim_x[k_spokes], rim_y[k_spokes];
    for (int i = 0; i < k_spokes; ++i) {
        const double angle = 2.0 * 3.14159265358979 * i / k_spokes;
        rim_x[i] = c + static_cast<std::int64_t>(std::lround(8.0 * 256.0 * std::cos(angle)));
        rim_y[i] = c + static_cast<std::int64_t>(std::lround(8.0 * 256.0 * std::sin(angle)));
    }
    for (int i = 0; i < k_spokes; ++i) {
        const std::int64_t x[3] = {c, rim_x[i], rim_x[(i + 1) % k_spokes]};
        const std::int64_t y[3] = {c, rim_y[i], rim_y[(i + 1) % k_spokes]};
        target.draw(x, y);
    }
    EXPECT_EQ(target.count(10, 10), 1u);
    for (int py = 0; py < 21; ++py) {
        for (int px = 0; px < 21; ++px) EXPECT_LE(target.count(px, py), 1u) << px << "," << py;
    }
    // The ring of pixels within 6 px of the centre is inside the fan: all drawn.
    for (int py = 4; py <= 16; ++py) {
        for (int px = 4; px <= 16; ++px) {
            if ((px - 10) * (px - 10) + (py - 10) * (py - 10) <= 36) {
                EXPECT_EQ(target.count(px, py), 1u) << px << "," << py;
            }
        }
    }
}

TEST(ClosedMesh, JitteredFixedPointGridCoversEveryPixelExactlyOnce)
{
    // Shared vertices on the half-pixel grid (so many edges pass through pixel centres), a
    // random diagonal per cell, interior vertices jittered by up to a third of a cell.
    constexpr int k_width = 61, k_height = 47, k_cells_x = 13, k_cells_y = 11;
    FixedPointTarget target(k_width, k_height);
    std::mt19937 rng(777);
    const std::int64_t x0 = -256, x1 = (k_width + 1) * 256, y0 = -256, y1 = (k_height + 1) * 256;
    const std::int64_t cell_x = (x1 - x0) / k_cells_x, cell_y = (y1 - y0) / k_cells_y;
    std::uniform_int_distribution<std::int64_t> jitter_x(-cell_x / 3, cell_x / 3), jitter_y(-cell_y / 3, cell_y / 3);
    std::int64_t gx[k_cells_y + 1][k_cells_x + 1], gy[k_cells_y + 1][k_cells_x + 1];
    for (int j = 0; j <= k_cells_y; ++j) {
        for (int i = 0; i <= k_cells_x; ++i) {
            gx[j][i] = i == k_cells_x ? x1 : x0 + cell_x * i;
            gy[j][i] = j == k_cells_y ? y1 : y0 + cell_y * j;
            if (i > 0 && i < k_cells_x && j > 0 && j < k_cells_y) {
                gx[j][i] = ((gx[j][i] + jitter_x(rng)) / 128) * 128;
                gy[j][i] = ((gy[j][i] + jitter_y(rng)) / 128) * 128;
            }
        }
    }
    for (int j = 0; j < k_cells_y; ++j) {
        for (int i = 0; i < k_cells_x; ++i) {
            const bool diagonal = (rng() & 1u) != 0;
            const std::int64_t ax = gx[j][i], ay = gy[j][i], bx = gx[j][i + 1], by = gy[j][i + 1];
            const std::int64_t cx = gx[j + 1][i], cy = gy[j + 1][i], dx = gx[j + 1][i + 1], dy = gy[j + 1][i + 1];
            if (diagonal) {
                target.draw({ax, bx, dx}, {ay, by, dy});
                target.draw({ax, dx, cx}, {ay, dy, cy});
            } else {
                target.draw({ax, bx, cx}, {ay, by, cy});
                target.draw({bx, dx, cx}, {by, dy, cy});
            }
        }
    }
    for (int py = 0; py < k_height; ++py) {
        for (int px = 0; px < k_width; ++px) ASSERT_EQ(target.count(px, py), 1u) << px << "," << py;
    }
}

Scene overdraw_scene(int width, int height)
{
    Scene scene;
    scene.width = width;
    scene.height = height;
    scene.lighting = false;
    scene.debug_view = DebugView::overdraw;
    return scene;
}

TEST(ClosedMesh, JitteredWorldGridCoversEveryPixelExactlyOnce)
{
    // Through the whole pipeline: a plane of 96 × 80 jittered cells, larger than the view.
    const test::OwnedMesh mesh = test::jittered_grid(96, 80, -2.0f, 2.0f, -1.7f, 1.7f, 0.0f, 0.3f, 99);
    const Scene scene = overdraw_scene(160, 120);
    Framebuffer fb;
    const DrawStats stats = render(mesh.view(), scene, {}, fb);
    const std::vector<int> counts = test::overdraw_counts(fb);
    for (int py = 0; py < fb.height; ++py) {
        for (int px = 0; px < fb.width; ++px) ASSERT_EQ(counts[static_cast<std::size_t>(py * fb.width + px)], 1) << px << "," << py;
    }
    EXPECT_EQ(stats.fragments, 160u * 120u);
    EXPECT_EQ(stats.triangles_in, 96u * 80u * 2u);
    EXPECT_EQ(stats.triangles_clipped, 0u);
}

TEST(FillRule, RenderedTrianglesMatchTheReferenceOnTheirSnappedVertices)
{
    // Random triangles through render(); the reference takes the snapped window coordinates
    // from the very same transform (view, projection, to_screen) and decides coverage exactly.
    const Scene scene = overdraw_scene(40, 30);
    const glm::mat4 view = view_matrix(scene.camera);
    const glm::mat4 projection = projection_matrix(scene.camera, 40.0f / 30.0f);
    std::mt19937 rng(4242);
    std::uniform_real_distribution<float> coordinate(-1.6f, 1.6f);
    for (int n = 0; n < 300; ++n) {
        test::OwnedMesh mesh;
        std::int64_t x[3], y[3];
        for (int i = 0; i < 3; ++i) {
            const glm::vec3 p(coordinate(rng), coordinate(rng), coordinate(rng) * 0.5f);
            mesh.positions.push_back(p);
            const ScreenVertex s = detail::to_screen(projection * (view * glm::vec4(p, 1.0f)), 40, 30);
            x[i] = s.x;
            y[i] = s.y;
        }
        mesh.indices = {0, 1, 2};
        Framebuffer fb;
        render(mesh.view(), scene, {}, fb);
        const std::vector<int> counts = test::overdraw_counts(fb);
        for (int py = 0; py < 30; ++py) {
            for (int px = 0; px < 40; ++px) {
                ASSERT_EQ(counts[static_cast<std::size_t>(py * 40 + px)], test::reference_covers(x, y, px, py) ? 1 : 0)
                    << "triangle " << n << " pixel " << px << "," << py;
            }
        }
    }
}

TEST(Degenerate, ZeroAreaTrianglesDrawNothing)
{
    test::OwnedMesh mesh;
    mesh.positions = {{-0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 0.0f}, {0.0f, 0.0f, 0.0f},  // collinear
                      {0.3f, 0.1f, 0.0f},                                           // repeated below
                      {0.2f, 0.2f, 0.0f}, {0.2f + 1e-6f, 0.2f, 0.0f}, {0.2f, 0.2f + 1e-6f, 0.0f}};  // sub-grid
    mesh.indices = {0, 1, 2, 3, 3, 3, 0, 3, 3, 4, 5, 6, 2, 2, 1};
    const Scene scene = overdraw_scene(64, 64);
    Framebuffer fb;
    const DrawStats stats = render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_in, 5u);
    EXPECT_EQ(stats.triangles_drawn, 0u);
    EXPECT_EQ(stats.fragments, 0u);
    for (const glm::vec4& c : fb.color) ASSERT_EQ(c, scene.background);
}

TEST(Degenerate, NonFinitePositionsAndBadIndicesAreSkipped)
{
    test::OwnedMesh mesh;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    mesh.positions = {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.0f, 0.5f, 0.0f}, {nan, 0.0f, 0.0f}, {0.0f, inf, 0.0f}};
    mesh.indices = {0, 1, 3, 0, 4, 2, 0, 1, 99, 0, 1, 2};  // only the last triangle is valid
    const Scene scene = overdraw_scene(32, 32);
    Framebuffer fb;
    const DrawStats stats = render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_drawn, 1u);
    EXPECT_GT(stats.fragments, 0u);
    for (int c : test::overdraw_counts(fb)) ASSERT_LE(c, 1);
}

}  // namespace
}  // namespace mmm::raster

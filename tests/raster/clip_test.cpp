// Clipping: triangles crossing the near plane or reaching far outside the viewport draw the
// right pixels, with no crack between clipped neighbours and no fixed-point overflow.
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "pipeline.hpp"
#include "raster_test_util.hpp"
#include "stages.hpp"

namespace mmm::raster {
namespace {

Scene overdraw_scene(int width, int height)
{
    Scene scene;
    scene.width = width;
    scene.height = height;
    scene.lighting = false;
    scene.debug_view = DebugView::overdraw;
    return scene;
}

// A camera at the origin looking down -z: eye space is world space.
Camera straight_ahead()
{
    Camera camera;
    camera.eye = glm::vec3(0.0f);
    camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
    camera.z_near = 0.1f;
    camera.z_far = 100.0f;
    return camera;
}

// The floor y = -1 for x in [-50, 50], z from +5 (behind the camera) to -90, as a grid of
// jittered cells in the (x, z) plane, CCW seen from above.
test::OwnedMesh floor_grid(int cells, float jitter, std::uint32_t seed)
{
    test::OwnedMesh grid = test::jittered_grid(cells, cells, -50.0f, 50.0f, -90.0f, 5.0f, 0.0f, jitter, seed);
    for (glm::vec3& p : grid.positions) p = glm::vec3(p.x, -1.0f, p.y);  // (x, y) → (x, -1, y)
    return grid;
}

// The image row (as a continuous y, 0 = top edge) where the floor's far edge z = -90 appears.
double far_edge_row(const Scene& scene)
{
    const double f = 1.0 / std::tan(0.5 * scene.camera.fovy_degrees * 3.14159265358979323846 / 180.0);
    const double y_ndc = f * -1.0 / 90.0;
    return 0.5 * scene.height - y_ndc * 0.5 * scene.height;
}

void expect_floor_coverage(const Framebuffer& fb, double edge_row)
{
    const std::vector<int> counts = test::overdraw_counts(fb);
    for (int py = 0; py < fb.height; ++py) {
        const double centre = py + 0.5;
        for (int px = 0; px < fb.width; ++px) {
            const int n = counts[static_cast<std::size_t>(py * fb.width + px)];
            ASSERT_LE(n, 1) << "drawn twice at " << px << "," << py;
            if (centre > edge_row + 0.5) {
                ASSERT_EQ(n, 1) << "crack at " << px << "," << py;
            }
            if (centre < edge_row - 0.5) {
                ASSERT_EQ(n, 0) << "above the floor at " << px << "," << py;
            }
        }
    }
}

TEST(NearPlane, FloorThroughTheCameraCoversEverythingBelowItsFarEdge)
{
    Scene scene = overdraw_scene(128, 96);
    scene.camera = straight_ahead();
    const test::OwnedMesh floor = floor_grid(1, 0.0f, 1);  // two huge triangles
    Framebuffer fb;
    const DrawStats stats = render(floor.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_clipped, 2u);
    // Each fans into more than one: more triangles than the chunk's room holds (one per input
    // triangle), so they move to storage of the chunk's own while it is set up.
    EXPECT_GT(stats.triangles_drawn, 2u);
    expect_floor_coverage(fb, far_edge_row(scene));
}

TEST(NearPlane, ClippedNeighboursMeetWithoutCracks)
{
    // Many jittered cells straddle the near plane: each shared edge is clipped once from each
    // side, and the two intersection points must be the same bits.
    Scene scene = overdraw_scene(160, 120);
    scene.camera = straight_ahead();
    const test::OwnedMesh floor = floor_grid(57, 0.3f, 5);
    Framebuffer fb;
    const DrawStats stats = render(floor.view(), scene, {}, fb);
    EXPECT_GT(stats.triangles_clipped, 20u);
    expect_floor_coverage(fb, far_edge_row(scene));
    for (float z : fb.depth) {
        ASSERT_GE(z, 0.0f);
        ASSERT_LE(z, 1.0f);
    }
}

TEST(NearPlane, TrianglesBehindTheCameraOrBeyondFarDrawNothing)
{
    Scene scene = overdraw_scene(64, 64);
    scene.camera = straight_ahead();
    test::OwnedMesh mesh;
    mesh.positions = {{-1, -1, 1}, {1, -1, 1}, {0, 1, 1},              // behind the eye
                      {-1, -1, -200}, {1, -1, -200}, {0, 1, -200}};   // beyond z_far = 100
    mesh.indices = {0, 1, 2, 3, 4, 5};
    Framebuffer fb;
    const DrawStats stats = render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_drawn, 0u);
    EXPECT_EQ(stats.fragments, 0u);
}

TEST(GuardBand, HugeTrianglesFarOutsideTheViewportCoverItExactlyOnce)
{
    // A fan of 12 triangles around the view axis whose rim is 10^6 units out at z = -1, i.e.
    // ~10^8 pixels off screen: far beyond the guard band, so they are clipped against it;
    // snapped unclipped they would overflow 24.8 fixed point.
    Scene scene = overdraw_scene(96, 64);
    scene.camera = straight_ahead();
    test::OwnedMesh fan;
    fan.positions.emplace_back(0.013f, -0.021f, -1.0f);
    constexpr int k_spokes = 12;
    for (int i = 0; i < k_spokes; ++i) {
        const double angle = 2.0 * 3.14159265358979 * (i + 0.3) / k_spokes;
        fan.positions.emplace_back(static_cast<float>(1e6 * std::cos(angle)), static_cast<float>(1e6 * std::sin(angle)), -1.0f);
    }
    for (std::uint32_t i = 0; i < k_spokes; ++i) fan.indices.insert(fan.indices.end(), {0, 1 + i, 1 + (i + 1) % k_spokes});
    Framebuffer fb;
    const DrawStats stats = render(fan.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_clipped, static_cast<std::uint64_t>(k_spokes));
    for (int n : test::overdraw_counts(fb)) ASSERT_EQ(n, 1);
    EXPECT_EQ(stats.fragments, 96u * 64u);
}

TEST(GuardBand, TrianglesInsideTheGuardBandAreNotClipped)
{
    // Vertices 1000 pixels off screen: inside the 2^15-pixel guard band, rasterized directly.
    Scene scene = overdraw_scene(100, 100);
    scene.camera = straight_ahead();
    test::OwnedMesh mesh;
    // At z = -1 one pixel is 2·tan(22.5°) / 100 ≈ 0.00828 units; ±8 units ≈ ±1000 pixels.
    mesh.positions = {{-8.0f, -8.0f, -1.0f}, {8.0f, -8.0f, -1.0f}, {8.0f, 8.0f, -1.0f}, {-8.0f, 8.0f, -1.0f}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    Framebuffer fb;
    const DrawStats stats = render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_clipped, 0u);
    EXPECT_EQ(stats.triangles_drawn, 2u);
    for (int n : test::overdraw_counts(fb)) ASSERT_EQ(n, 1);
}

TEST(GuardBand, AstronomicalCoordinatesAreClippedNotOverflowed)
{
    // A vertex at 10^30 (finite, but 2^100 past any fixed-point range) and one just behind the
    // eye: the triangle is clipped against the guard band and near, and what is left is a
    // normal triangle: a strip of the image covered at most once. A vertex at 3·10^38 becomes
    // infinite in clip space (the projection overflows float): that triangle is skipped.
    Scene scene = overdraw_scene(64, 64);
    scene.camera = straight_ahead();
    test::OwnedMesh mesh;
    mesh.positions = {{-0.2f, -0.2f, -1.0f}, {1e30f, 0.0f, -1.0f}, {-0.2f, 0.3f, 0.5f}, {3e38f, -3e38f, -1e38f}};
    mesh.indices = {0, 1, 2, 0, 3, 2};
    Framebuffer fb;
    const DrawStats stats = render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_clipped, 1u);
    EXPECT_GT(stats.fragments, 100u);
    for (int n : test::overdraw_counts(fb)) ASSERT_LE(n, 1);
}

bool same_bits(const glm::vec4& a, const glm::vec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ClipIntersection, IsTheSameBitsFromBothSidesOfAnEdge)
{
    // Triangles (a, b, c) and (b, a, d) share the edge a–b, seen in opposite directions; the
    // point where it crosses the near plane must not depend on the direction.
    std::mt19937 rng(31);
    std::uniform_real_distribution<float> coordinate(-3.0f, 3.0f);
    const detail::ClipPlanes planes{100.0f, 100.0f};
    int compared = 0;
    for (int n = 0; n < 2000; ++n) {
        detail::ShadedVertex a, b, c, d;
        a.clip = glm::vec4(coordinate(rng), coordinate(rng), -2.0f + coordinate(rng) * 0.1f, 1.0f);  // behind near
        b.clip = glm::vec4(coordinate(rng), coordinate(rng), coordinate(rng) * 0.2f, 1.0f + coordinate(rng) * 0.1f);  // inside
        c.clip = glm::vec4(coordinate(rng), coordinate(rng), 0.0f, 1.0f);
        d.clip = glm::vec4(coordinate(rng), coordinate(rng), 0.0f, 1.0f);
        a.primary = glm::vec4(coordinate(rng));
        b.primary = glm::vec4(coordinate(rng));
        detail::ShadedVertex first[detail::k_max_clipped_vertices], second[detail::k_max_clipped_vertices];
        const int n1 = detail::clip_triangle(a, b, c, detail::k_out_near, planes, first);
        const int n2 = detail::clip_triangle(b, a, d, detail::k_out_near, planes, second);
        ASSERT_GE(n1, 3);
        ASSERT_GE(n2, 3);
        // Sutherland–Hodgman walks a→b→c: the polygons are [I(a,b), b, c, I(c,a)] and
        // [b, I(b,a), I(a,d), d]; I(a,b) and I(b,a) must be the same bits.
        ASSERT_EQ(n1, 4);
        ASSERT_EQ(n2, 4);
        ASSERT_TRUE(same_bits(first[1].clip, b.clip));
        ASSERT_TRUE(same_bits(second[0].clip, b.clip));
        ASSERT_TRUE(same_bits(first[0].clip, second[1].clip)) << "edge " << n;
        ASSERT_TRUE(same_bits(first[0].primary, second[1].primary)) << "edge " << n;
        ++compared;
    }
    EXPECT_EQ(compared, 2000);
}

}  // namespace
}  // namespace mmm::raster

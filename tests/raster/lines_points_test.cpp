// Lines and points (GL 1.5 §3.3, §3.4): the diamond-exit rule against an independent exact
// reference, half-open Bresenham between pixel centres, depth, submission order, lighting,
// clipping, points' pixel and view-volume rule, and thread independence.
#include <algorithm>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "lines_points.hpp"
#include "raster_test_util.hpp"

namespace mmm::raster {
namespace {

// The reference: GL's rule with a concrete ε, in exact 128-bit integers, by another method.
// Coordinates are scaled by S = 2^30 and the endpoints moved by -(ε, ε²) with ε = 2^15 / S, so
// ε² is one unit. The segment meets the open diamond |p - c|₁ < 1/2 when the minimum of the L1
// distance along it (convex and piecewise linear in t) is below 1/2; the minimum is at t = 0,
// t = 1, or where x(t) = c_x or y(t) = c_y.
bool reference_covers(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t cx, std::int64_t cy)
{
    __extension__ typedef __int128 Wide;  // GCC and Clang both have it; -Wpedantic needs the marker
    constexpr Wide k_scale = Wide{1} << 30;
    constexpr Wide k_eps = Wide{1} << 15;
    const Wide pax = ax * k_scale - k_eps, pay = ay * k_scale - 1;
    const Wide pbx = bx * k_scale - k_eps, pby = by * k_scale - 1;
    const Wide qx = cx * k_scale, qy = cy * k_scale;
    const Wide radius = 128 * k_scale;
    const auto abs = [](Wide v) { return v < 0 ? -v : v; };
    if (abs(pbx - qx) + abs(pby - qy) < radius) return false;  // p_b in the diamond
    const Wide dx = pbx - pax, dy = pby - pay;
    // Is the L1 distance at t = p / q (0 ≤ p ≤ q, q > 0) below the radius?
    const auto inside_at = [&](Wide p, Wide q) {
        if (q < 0) {
            p = -p;
            q = -q;
        }
        if (p < 0 || p > q) return false;
        return abs(pax * q + p * dx - qx * q) + abs(pay * q + p * dy - qy * q) < radius * q;
    };
    if (inside_at(0, 1) || inside_at(1, 1)) return true;
    if (dx != 0 && inside_at(qx - pax, dx)) return true;
    if (dy != 0 && inside_at(qy - pay, dy)) return true;
    return false;
}

TEST(DiamondExit, MatchesAnExactReferenceOnRandomAndGridSegments)
{
    std::mt19937 rng(11);
    // Half of the endpoints on the 1/2-pixel grid, where every boundary case happens.
    std::uniform_int_distribution<int> any(0, 256 * 12);
    std::uniform_int_distribution<int> grid(0, 24);
    int produced = 0;
    for (int n = 0; n < 3000; ++n) {
        const bool on_grid = n % 2 == 0;
        const auto coordinate = [&] { return on_grid ? std::int64_t{grid(rng)} * 128 : std::int64_t{any(rng)}; };
        const std::int64_t ax = coordinate(), ay = coordinate(), bx = coordinate(), by = coordinate();
        for (int i = -1; i <= 13; ++i) {
            for (int j = -1; j <= 13; ++j) {
                const std::int64_t cx = 256 * i + 128, cy = 256 * j + 128;
                const bool expected = reference_covers(ax, ay, bx, by, cx, cy);
                ASSERT_EQ(detail::diamond_exit_covers(ax, ay, bx, by, cx, cy), expected)
                    << "segment (" << ax << "," << ay << ")-(" << bx << "," << by << ") fragment " << i << "," << j;
                produced += expected ? 1 : 0;
            }
        }
    }
    EXPECT_GT(produced, 10000);  // the comparison saw real lines, not only empty sets
}

TEST(DiamondExit, BetweenPixelCentresIsHalfOpenBresenham)
{
    // From the centre of (0, 0) to the centre of (dx, dy): max(|dx|, |dy|) fragments, one per
    // major-axis step, the first pixel drawn and the last one not (§3.4.1).
    for (int dx = -6; dx <= 6; ++dx) {
        for (int dy = -6; dy <= 6; ++dy) {
            if (dx == 0 && dy == 0) continue;
            std::vector<std::pair<int, int>> fragments;
            for (int i = -8; i <= 8; ++i) {
                for (int j = -8; j <= 8; ++j) {
                    if (detail::diamond_exit_covers(128, 128, 256 * dx + 128, 256 * dy + 128, 256 * i + 128, 256 * j + 128)) {
                        fragments.emplace_back(i, j);
                    }
                }
            }
            const bool x_major = std::abs(dx) >= std::abs(dy);
            ASSERT_EQ(fragments.size(), static_cast<std::size_t>(std::max(std::abs(dx), std::abs(dy)))) << dx << "," << dy;
            EXPECT_NE(std::find(fragments.begin(), fragments.end(), std::make_pair(0, 0)), fragments.end());
            EXPECT_EQ(std::find(fragments.begin(), fragments.end(), std::make_pair(dx, dy)), fragments.end());
            for (std::size_t a = 0; a < fragments.size(); ++a) {
                for (std::size_t b = a + 1; b < fragments.size(); ++b) {
                    const int major_a = x_major ? fragments[a].first : fragments[a].second;
                    const int major_b = x_major ? fragments[b].first : fragments[b].second;
                    EXPECT_NE(major_a, major_b) << "two fragments in one column/row for " << dx << "," << dy;
                }
            }
        }
    }
}

// An unlit scene whose camera maps world (x, y) at z = 0 to window pixels: a 64×64 viewport
// with the eye at distance d = 32 / tan(22.5°) sees [-32, 32]² at z = 0.
Scene pixel_scene(int size = 64)
{
    Scene scene;
    scene.width = size;
    scene.height = size;
    scene.lighting = false;
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 77.254833995939f * static_cast<float>(size) / 64.0f);
    scene.camera.z_near = 1.0f;
    scene.camera.z_far = 1000.0f;
    return scene;
}

int lit_pixels(const Framebuffer& fb)
{
    int n = 0;
    for (const glm::vec4& c : fb.color) n += c.r > 0.0f ? 1 : 0;
    return n;
}

TEST(Lines, AxisAlignedLoopDrawsEachPixelOfItsPerimeterOnce)
{
    // A closed loop through four pixel centres: each segment draws its start and not its end,
    // so the 20×12 rectangle's outline is 2·(20 + 12) fragments, none drawn twice. (Through
    // pixel corners the (ε, ε²) perturbation moves each side into the pixels below or left of
    // it, and the outline is not closed: that is GL's rule too.)
    test::OwnedMesh mesh;
    mesh.positions = {{-9.5f, -5.5f, 0.0f}, {10.5f, -5.5f, 0.0f}, {10.5f, 6.5f, 0.0f}, {-9.5f, 6.5f, 0.0f}};
    const std::vector<std::uint32_t> lines = {0, 1, 1, 2, 2, 3, 3, 0};
    DrawMesh view = mesh.view();
    view.line_indices = lines;
    Scene scene = pixel_scene();
    scene.debug_view = DebugView::overdraw;
    Framebuffer fb;
    const DrawStats stats = render(view, scene, {}, fb);
    EXPECT_EQ(stats.lines_in, 4u);
    EXPECT_EQ(stats.lines_drawn, 4u);
    EXPECT_EQ(stats.fragments, 64u);
    int once = 0;
    for (const glm::vec4& c : fb.color) {
        EXPECT_LE(c.r, 1.0f / k_overdraw_per_unit);
        once += c.r > 0.0f ? 1 : 0;
    }
    EXPECT_EQ(once, 64);
}

TEST(Lines, DepthTestedAgainstTrianglesAndDrawnInSubmissionOrder)
{
    // A red square at z = 0 and a green line across it at the same depth: GL_LESS keeps the
    // first one drawn, so the runs decide which one shows.
    test::OwnedMesh mesh;
    mesh.positions = {{-8, -8, 0}, {8, -8, 0}, {8, 8, 0}, {-8, 8, 0}, {-20, 0.3f, 0}, {20, 0.3f, 0}};
    mesh.colors = {{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 1, 0, 1}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    const std::vector<std::uint32_t> lines = {4, 5};
    DrawMesh view = mesh.view();
    view.line_indices = lines;
    const Scene scene = pixel_scene();
    const auto pixel = [](const Framebuffer& fb, int x, int y) { return fb.color[static_cast<std::size_t>(y * fb.width + x)]; };
    Framebuffer triangles_first;
    render(view, scene, {}, triangles_first);  // default order: triangles, then lines
    EXPECT_EQ(pixel(triangles_first, 32, 31), glm::vec4(1, 0, 0, 1));  // the line lost the tie
    EXPECT_EQ(pixel(triangles_first, 50, 31), glm::vec4(0, 1, 0, 1));  // outside the square
    const std::vector<PrimitiveRun> order = {{PrimitiveKind::lines, 1}, {PrimitiveKind::triangles, 2}};
    view.order = order;
    Framebuffer lines_first;
    render(view, scene, {}, lines_first);
    EXPECT_EQ(pixel(lines_first, 32, 31), glm::vec4(0, 1, 0, 1));
    // Moved behind the square, the line is hidden whatever the order.
    mesh.positions[4].z = mesh.positions[5].z = -1.0f;
    view = mesh.view();
    view.line_indices = lines;
    view.order = order;
    Framebuffer behind;
    render(view, scene, {}, behind);
    for (int x = 25; x < 39; ++x) EXPECT_EQ(pixel(behind, x, 31), glm::vec4(1, 0, 0, 1)) << x;
}

TEST(Lines, ColoursInterpolateAlongTheSegmentAndAreLitWithTheirMaterial)
{
    test::OwnedMesh mesh;
    mesh.positions = {{-20, 0.3f, 0}, {20, 0.3f, 0}};
    mesh.colors = {{1, 0, 0, 1}, {0, 0, 1, 1}};
    const std::vector<std::uint32_t> lines = {0, 1};
    DrawMesh view = mesh.view();
    view.line_indices = lines;
    Scene scene = pixel_scene();
    Framebuffer fb;
    render(view, scene, {}, fb);
    const glm::vec4 left = fb.color[31 * 64 + 13], right = fb.color[31 * 64 + 50];
    EXPECT_GT(left.r, 0.9f);
    EXPECT_GT(right.b, 0.9f);
    EXPECT_NEAR(fb.color[31 * 64 + 32].r, 0.5f, 0.05f);
    // Lit: a material that only emits gives its emission, whatever the lights.
    scene.lighting = true;
    Material glow;
    glow.ambient = glow.diffuse = glm::vec4(0, 0, 0, 1);
    glow.emission = glm::vec4(0.25f, 0.5f, 0.75f, 1.0f);
    scene.materials = {glow};
    scene.lights = {Light{}};
    const std::vector<std::int32_t> material = {0};
    view.line_material = material;
    render(view, scene, {}, fb);
    EXPECT_EQ(fb.color[31 * 64 + 20], glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
}

TEST(Lines, ClippedAtTheNearPlane)
{
    // From in front of the camera to behind it: the part in front is drawn.
    test::OwnedMesh mesh;
    mesh.positions = {{0.5f, 0.5f, 0}, {0.5f, 0.5f, 200}};
    const std::vector<std::uint32_t> lines = {0, 1};
    DrawMesh view = mesh.view();
    view.line_indices = lines;
    Framebuffer fb;
    const DrawStats stats = render(view, pixel_scene(), {}, fb);
    EXPECT_EQ(stats.lines_drawn, 1u);
    EXPECT_GT(lit_pixels(fb), 0);
}

TEST(Points, OneFragmentInThePixelHoldingThePosition)
{
    test::OwnedMesh mesh;
    // Pixel centres are at world x = -31.5 .. 31.5; x = 0.25, y = 0.25 is in pixel (32, 31)
    // (row 0 at the top); x = y = 0 lies on a corner and goes up and right: pixel (32, 31) too.
    mesh.positions = {{0.25f, 0.25f, 0}, {-10.75f, 5.5f, 0}, {0, 0, 0}, {0, 0, -2000}, {40, 0, 0}};
    const std::vector<std::uint32_t> points = {0, 1, 2, 3, 4};
    DrawMesh view = mesh.view();
    view.point_indices = points;
    Scene scene = pixel_scene();
    scene.debug_view = DebugView::overdraw;
    Framebuffer fb;
    const DrawStats stats = render(view, scene, {}, fb);
    EXPECT_EQ(stats.points_in, 5u);
    EXPECT_EQ(stats.points_drawn, 3u);  // beyond the far plane and beside the viewport: dropped
    EXPECT_EQ(fb.color[31 * 64 + 32].r, 2.0f / k_overdraw_per_unit);
    EXPECT_EQ(fb.color[26 * 64 + 21].r, 1.0f / k_overdraw_per_unit);
    EXPECT_EQ(lit_pixels(fb), 2);
}

// GL keeps the texture state per draw call, not per primitive type: a line and a point of a
// material sample with its sampler, its coordinate set and its texture matrix, as its triangles
// do. A horizontal line over an 8-texel ramp with uv (u, 0) → (u + 1, 0), and a point.
TEST(Lines, TexturedWithTheMaterialsSamplerCoordinateSetAndMatrix)
{
    auto ramp = std::make_shared<Texture>();
    ramp->width = 8;
    ramp->height = 1;
    for (int i = 0; i < 8; ++i) ramp->texels.push_back(glm::vec4(static_cast<float>(i) / 8.0f, 0.25f, 0.5f, 1.0f));
    const auto draw = [&](float offset, const Material& material, bool set1) {
        test::OwnedMesh mesh;
        mesh.positions = {{-20, 0.3f, 0}, {20, 0.3f, 0}, {0.25f, 10.25f, 0}};
        const std::vector<glm::vec2> uv = {{offset, 0.5f}, {offset + 1.0f, 0.5f}, {offset + 0.3f, 0.5f}};
        const std::vector<glm::vec2> other = {{0.9f, 0.9f}, {0.9f, 0.9f}, {0.9f, 0.9f}};
        mesh.texcoords = set1 ? other : uv;
        const std::vector<std::uint32_t> lines = {0, 1}, points = {2};
        const std::vector<std::int32_t> zero = {0};
        DrawMesh view = mesh.view();
        view.texcoords1 = uv;
        if (!set1) view.texcoords1 = {};
        view.line_indices = lines;
        view.line_material = zero;
        view.point_indices = points;
        view.point_material = zero;
        Scene scene = pixel_scene();
        scene.textures = {ramp};
        scene.materials = {material};
        Framebuffer fb;
        render(view, scene, {}, fb);
        return fb.color;
    };
    Material nearest;
    nearest.texture0 = 0;
    nearest.sampler0 = Sampler{Filter::nearest, Wrap::repeat, Wrap::repeat};
    const std::vector<glm::vec4> reference = draw(0.25f, nearest, false);
    Material moved = nearest;
    moved.texture_matrix0 = texture_matrix_trs(glm::vec2(0.25f, 0.0f), 0.0f, glm::vec2(1.0f));
    EXPECT_EQ(draw(0.0f, moved, false), reference) << "the texture matrix";
    Material second_set = nearest;
    second_set.texcoord0 = 1;
    EXPECT_EQ(draw(0.25f, second_set, true), reference) << "texcoord set 1";
    // The material's sampler, not the scene's (bilinear by default): it changes the picture.
    Material scene_sampler = nearest;
    scene_sampler.sampler0.reset();
    EXPECT_NE(draw(0.25f, scene_sampler, false), reference);
    // And the reference has the ramp's texels on it, not one colour.
    std::vector<float> reds;
    for (const glm::vec4& c : reference)
        if (c.g == 0.25f && std::find(reds.begin(), reds.end(), c.r) == reds.end()) reds.push_back(c.r);
    EXPECT_EQ(reds.size(), 8u);
}

TEST(Threads, LinesAndPointsGiveTheSameBitsOnOneTwoAndSevenThreads)
{
    test::OwnedMesh mesh = test::uv_sphere(24, 48);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> coordinate(-1.6f, 1.6f);
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int i = 0; i < 12000; ++i) {
        mesh.positions.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
        mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
        mesh.texcoords.emplace_back(0.0f, 0.0f);
    }
    std::vector<std::uint32_t> lines, points;
    for (std::uint32_t i = 0; i + 1 < 10000; i += 2) lines.insert(lines.end(), {first + i, first + i + 1});
    for (std::uint32_t i = 10000; i < 12000; ++i) points.push_back(first + i);
    std::vector<std::int32_t> line_material(lines.size() / 2, 1);
    DrawMesh view = mesh.view();
    view.line_indices = lines;
    view.line_material = line_material;
    view.point_indices = points;
    const std::vector<PrimitiveRun> order = {{PrimitiveKind::lines, 2000}, {PrimitiveKind::triangles, 1000},
                                             {PrimitiveKind::points, 1000}, {PrimitiveKind::lines, 3000}};
    view.order = order;
    Scene scene;
    scene.width = 300;
    scene.height = 200;
    scene.camera.eye = glm::vec3(0.3f, 0.4f, 2.2f);
    scene.lights = {Light{}};
    Material red;
    red.diffuse = glm::vec4(1, 0, 0, 1);
    scene.materials = {Material{}, red};
    std::vector<std::vector<std::uint8_t>> images;
    for (const int threads : {1, 2, 7}) {
        Framebuffer fb;
        DrawOptions options;
        options.threads = threads;
        const DrawStats stats = render(view, scene, options, fb);
        EXPECT_GT(stats.lines_drawn, 4000u);
        images.push_back(fb.to_rgba8());
    }
    EXPECT_EQ(images[0], images[1]);
    EXPECT_EQ(images[0], images[2]);
}

}  // namespace
}  // namespace mmm::raster

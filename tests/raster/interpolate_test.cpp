// Interpolation: perspective-correct UVs (a checkerboard whose lines stay straight, UVs equal to
// the ray-cast ones), depth linear in screen space, Gouraud colours.
#include <cmath>

#include <gtest/gtest.h>

#include "raster_test_util.hpp"

namespace mmm::raster {
namespace {

constexpr double k_pi = 3.14159265358979323846;
constexpr int k_width = 128, k_height = 96;
constexpr float k_x0 = -2.0f, k_x1 = 2.0f, k_z0 = -1.5f, k_z1 = -12.0f;

// The floor y = -1, x in [x0, x1], z in [z0, z1] as ONE quad (two triangles), u along x and
// v along z. With affine interpolation its texture would kink along the quad's diagonal.
test::OwnedMesh floor_quad()
{
    test::OwnedMesh mesh;
    mesh.positions = {{k_x0, -1.0f, k_z0}, {k_x1, -1.0f, k_z0}, {k_x1, -1.0f, k_z1}, {k_x0, -1.0f, k_z1}};
    mesh.texcoords = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

Scene floor_scene()
{
    Scene scene;
    scene.width = k_width;
    scene.height = k_height;
    scene.lighting = false;
    scene.camera.eye = glm::vec3(0.0f);
    scene.camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
    return scene;
}

// Where the ray through the centre of pixel (px, py) meets the floor, by exact geometry
// (camera at the origin looking down -z, so eye space is world space). False above the horizon.
bool ray_floor(const Scene& scene, int px, int py, double& x, double& z)
{
    const double f = 1.0 / std::tan(0.5 * scene.camera.fovy_degrees * k_pi / 180.0);
    const double aspect = static_cast<double>(scene.width) / scene.height;
    const double x_ndc = (px + 0.5) / scene.width * 2.0 - 1.0;
    const double y_ndc = 1.0 - (py + 0.5) / scene.height * 2.0;  // row 0 = top
    const double dx = x_ndc * aspect / f, dy = y_ndc / f;         // direction (dx, dy, -1)
    if (dy >= 0.0) return false;
    const double t = -1.0 / dy;
    x = t * dx;
    z = -t;
    return true;
}

TEST(PerspectiveCorrect, UVsMatchTheRayCastPointOnTheFloor)
{
    Scene scene = floor_scene();
    scene.debug_view = DebugView::uv;  // writes (fract(u), fract(v)) in float
    Framebuffer fb;
    render(floor_quad().view(), scene, {}, fb);
    test::dump_picture(fb, "interpolate_uv");
    int checked = 0;
    double worst = 0.0;
    for (int py = 0; py < k_height; ++py) {
        for (int px = 0; px < k_width; ++px) {
            double x, z;
            if (!ray_floor(scene, px, py, x, z)) continue;
            const double u = (x - k_x0) / (k_x1 - k_x0), v = (z - k_z0) / (k_z1 - k_z0);
            // Stay a pixel away from the quad's border, where coverage decides, not interpolation.
            if (u < 0.01 || u > 0.99 || v < 0.01 || v > 0.99) continue;
            const glm::vec4 c = fb.color[static_cast<std::size_t>(py * k_width + px)];
            worst = std::max({worst, std::abs(c.r - u), std::abs(c.g - v)});
            ++checked;
        }
    }
    EXPECT_GT(checked, 2000);
    // Weights from the unsnapped positions give ~1e-7 (the float uv's own rounding); weights
    // from the 1/256-pixel-snapped positions gave ~1e-5, affine interpolation would be off by
    // more than 0.1 in the middle of this quad.
    EXPECT_LT(worst, 1e-6) << worst;
}

TEST(PerspectiveCorrect, CheckerboardLinesStayStraight)
{
    // An 8×8 black/white checker, nearest filtering: the texel boundaries u = k/8 are world
    // lines x = const on the floor, so on screen they are straight lines through the vanishing
    // point, x_ndc = -X · y_ndc / aspect. Each colour change along a row must sit on them.
    Scene scene = floor_scene();
    Texture checker;
    checker.width = checker.height = 8;
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) checker.texels.push_back(((x + y) & 1) ? glm::vec4(1.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    }
    scene.textures.push_back(std::make_shared<const Texture>(checker));
    Material material;
    material.texture0 = 0;
    scene.materials.push_back(material);
    scene.sampler0.filter = Filter::nearest;
    test::OwnedMesh mesh = floor_quad();
    mesh.materials = {0, 0};
    Framebuffer fb;
    render(mesh.view(), scene, {}, fb);
    test::dump_picture(fb, "interpolate_checker");
    const double aspect = static_cast<double>(k_width) / k_height;
    int transitions = 0;
    for (int py = 0; py < k_height; ++py) {
        double x, z;
        if (!ray_floor(scene, 0, py, x, z) || z > k_z0 || z < k_z1) continue;
        const double y_ndc = 1.0 - (py + 0.5) / k_height * 2.0;
        for (int px = 0; px + 1 < k_width; ++px) {
            const bool left = fb.color[static_cast<std::size_t>(py * k_width + px)].r > 0.5f;
            const bool right = fb.color[static_cast<std::size_t>(py * k_width + px + 1)].r > 0.5f;
            if (left == right) continue;
            // The nearest boundary line x = X_k, k = 1..7, projected onto this row.
            double best = 1e9;
            for (int k = 1; k < 8; ++k) {
                const double world_x = k_x0 + (k_x1 - k_x0) * (k / 8.0);
                const double x_pixel = (-world_x * y_ndc / aspect + 1.0) * 0.5 * k_width;
                best = std::min(best, std::abs(x_pixel - (px + 1.0)));
            }
            // Also the quad's own left/right border (a change from background to floor).
            const double left_border = (-k_x0 * y_ndc / aspect + 1.0) * 0.5 * k_width;
            const double right_border = (-k_x1 * y_ndc / aspect + 1.0) * 0.5 * k_width;
            best = std::min({best, std::abs(left_border - (px + 1.0)), std::abs(right_border - (px + 1.0))});
            // The line crosses the row between the two pixel centres, px + 0.5 and px + 1.5.
            EXPECT_LE(best, 0.5 + 0.01) << "colour change off every line at " << px << "," << py;
            ++transitions;
        }
    }
    EXPECT_GT(transitions, 200);
}

TEST(Depth, IsWindowZInterpolatedLinearlyInScreenSpace)
{
    // GL 1.5 eq. 3.6 without the w terms: z_w is affine in window coordinates for a plane, so
    // the depth buffer must equal the window z of the ray-cast point.
    const Scene scene = floor_scene();
    Framebuffer fb;
    render(floor_quad().view(), scene, {}, fb);
    const double n = scene.camera.z_near, f = scene.camera.z_far;
    int checked = 0;
    double worst = 0.0;
    for (int py = 0; py < k_height; ++py) {
        for (int px = 0; px < k_width; ++px) {
            double x, z;
            if (!ray_floor(scene, px, py, x, z) || x < k_x0 + 0.05 || x > k_x1 - 0.05 || z > k_z0 - 0.05 || z < k_z1 + 0.05) {
                continue;
            }
            const double w = -z;
            const double z_ndc = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * w);
            const double expected = 0.5 * z_ndc + 0.5;
            worst = std::max(worst, std::abs(fb.depth[static_cast<std::size_t>(py * k_width + px)] - expected));
            ++checked;
        }
    }
    EXPECT_GT(checked, 2000);
    EXPECT_LT(worst, 1e-5);  // float depth near 1 has 6e-8 steps; snapping moves ~2e-6
}

TEST(Gouraud, ColoursAreTheBarycentricMixAtConstantDepth)
{
    // A triangle facing the camera (all w equal, so perspective-correct = affine) with red,
    // green and blue corners: each pixel is the barycentric mix of the corners at its centre.
    Scene scene;
    scene.width = scene.height = 64;
    scene.lighting = false;
    test::OwnedMesh mesh;
    mesh.positions = {{-1.0f, -1.0f, 0.0f}, {1.0f, -0.8f, 0.0f}, {-0.2f, 1.0f, 0.0f}};
    mesh.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    mesh.indices = {0, 1, 2};
    Framebuffer fb;
    render(mesh.view(), scene, {}, fb);
    // Barycentrics from the *unsnapped* window positions (snapping moves them < 1/512 px).
    const glm::mat4 m = projection_matrix(scene.camera, 1.0f) * view_matrix(scene.camera);
    double wx[3], wy[3];
    for (int i = 0; i < 3; ++i) {
        const glm::vec4 c = m * glm::vec4(mesh.positions[static_cast<std::size_t>(i)], 1.0f);
        wx[i] = (c.x / c.w + 1.0) * 32.0;
        wy[i] = (1.0 - c.y / c.w) * 32.0;
    }
    const double area = (wx[1] - wx[0]) * (wy[2] - wy[0]) - (wy[1] - wy[0]) * (wx[2] - wx[0]);
    int checked = 0;
    for (int py = 0; py < 64; ++py) {
        for (int px = 0; px < 64; ++px) {
            const double cx = px + 0.5, cy = py + 0.5;
            double b[3];
            for (int i = 0; i < 3; ++i) {
                const int a = (i + 1) % 3, c = (i + 2) % 3;
                b[i] = ((wx[c] - wx[a]) * (cy - wy[a]) - (wy[c] - wy[a]) * (cx - wx[a])) / area;
            }
            if (b[0] < 0.02 || b[1] < 0.02 || b[2] < 0.02) continue;
            const glm::vec4 got = fb.color[static_cast<std::size_t>(py * 64 + px)];
            EXPECT_NEAR(got.r, b[0], 1e-4) << px << "," << py;
            EXPECT_NEAR(got.g, b[1], 1e-4) << px << "," << py;
            EXPECT_NEAR(got.b, b[2], 1e-4) << px << "," << py;
            ++checked;
        }
    }
    EXPECT_GT(checked, 300);
}

}  // namespace
}  // namespace mmm::raster

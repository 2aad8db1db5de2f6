// Texture coordinates where one pixel covers tens of texels: the three renderers against the
// exact answer, a ray cast in double (README, systematic difference 4).
//
// The floor of golden/tex_floor_bilinear (8 x 42 units, uv = one repeat per unit) with an 8x8
// black-and-white checker, bilinear, no mipmaps, seen at a grazing angle. For each pixel centre
// the ray meets the plane y = 0 at (x, z); u = x + 4, v = 2 - z exactly, and the bilinear sample
// is evaluated in double. Near the far end a pixel row spans ~6 units of v (50 texel rows), so
// a v error of 1e-3 changes the colour by a few 1/255: a precision probe for the whole
// vertex → window → interpolation chain.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "agreement.hpp"
#include "osmesa_render.hpp"

namespace mmm::conformance {
namespace {

constexpr int k_size = 256;
constexpr int k_checker = 8;

struct Floor {
    std::vector<glm::vec3> positions{{-4, 0, 2}, {4, 0, 2}, {4, 0, -40}, {-4, 0, -40}};
    std::vector<glm::vec2> texcoords{{0, 0}, {8, 0}, {8, 42}, {0, 42}};
    std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
    std::vector<std::int32_t> triangle_material{0, 0};
    raster::Scene scene;
    raster::DrawMesh mesh() const { return {positions, {}, texcoords, {}, indices, triangle_material, {}}; }
};

/// Black and white, texel (i, j) white when i + j is odd (j from the bottom; symmetric anyway).
float checker_texel(int i, int j) {
    i = ((i % k_checker) + k_checker) % k_checker;
    j = ((j % k_checker) + k_checker) % k_checker;
    return ((i + j) & 1) ? 1.0f : 0.0f;
}

Floor make_floor() {
    Floor f;
    f.scene.width = f.scene.height = k_size;
    f.scene.lighting = false;
    f.scene.camera.eye = {0.0f, 0.6f, 2.0f};
    f.scene.camera.target = {0.0f, 0.1f, -6.0f};
    f.scene.camera.fovy_degrees = 50.0f;
    raster::Texture texture{k_checker, k_checker, {}, {}, {}};
    for (int row = 0; row < k_checker; ++row)  // row 0 = top = j = 7
        for (int i = 0; i < k_checker; ++i) texture.texels.push_back(glm::vec4(glm::vec3(checker_texel(i, k_checker - 1 - row)), 1.0f));
    f.scene.textures = {std::make_shared<const raster::Texture>(texture)};
    f.scene.sampler0 = {raster::Filter::bilinear, raster::Wrap::repeat, raster::Wrap::repeat};
    raster::Material m;
    m.texture0 = 0;
    f.scene.materials = {m};
    return f;
}

/// GL's bilinear filter (§3.8.8) in double.
double bilinear(double u, double v) {
    const double x = u * k_checker - 0.5, y = v * k_checker - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double a = x - x0, b = y - y0;
    const int i = static_cast<int>(x0), j = static_cast<int>(y0);
    return (1 - a) * (1 - b) * checker_texel(i, j) + a * (1 - b) * checker_texel(i + 1, j) +
           (1 - a) * b * checker_texel(i, j + 1) + a * b * checker_texel(i + 1, j + 1);
}

/// The exact 8-bit red value at pixel (px, py), or -1 off the floor or within 0.1 of its edges.
double exact_red(const raster::Camera& camera, int px, int py) {
    const glm::dvec3 eye(camera.eye), target(camera.target);
    const glm::dvec3 forward = glm::normalize(target - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(camera.up)));
    const glm::dvec3 up = glm::cross(right, forward);
    // tan(fovy/2) from mmm's own cot (projection_matrix), as the renderers see it.
    const double tan_half = 1.0 / static_cast<double>(raster::projection_matrix(camera, 1.0f)[1][1]);
    const double x_ndc = (px + 0.5) / k_size * 2.0 - 1.0, y_ndc = 1.0 - (py + 0.5) / k_size * 2.0;
    const glm::dvec3 direction = forward + x_ndc * tan_half * right + y_ndc * tan_half * up;
    if (direction.y >= 0.0) return -1.0;
    const glm::dvec3 p = eye + (-eye.y / direction.y) * direction;
    if (p.x < -3.9 || p.x > 3.9 || p.z > 1.9 || p.z < -39.9) return -1.0;
    return bilinear(p.x + 4.0, 2.0 - p.z) * 255.0;
}

/// Pixels whose red is off the exact value by more than 1.5 steps (allowing the rounding).
struct Error {
    int checked = 0, off = 0;
    double worst = 0.0;
    double off_percent() const { return checked ? 100.0 * off / checked : 0.0; }
};

Error error_against_ray_cast(const raster::Camera& camera, const std::vector<std::uint8_t>& rgba8) {
    Error e;
    for (int py = 0; py < k_size; ++py) {
        for (int px = 0; px < k_size; ++px) {
            const double exact = exact_red(camera, px, py);
            if (exact < 0.0) continue;
            const double d = std::abs(rgba8[(static_cast<std::size_t>(py) * k_size + px) * 4] - exact);
            ++e.checked;
            e.worst = std::max(e.worst, d);
            if (d > 1.5) ++e.off;
        }
    }
    return e;
}

struct Measured {
    std::string skip;
    Error mmm, softpipe, llvmpipe;
};

const Measured& measured() {
    static const Measured m = [] {
        Measured r;
        const Floor floor = make_floor();
        const ThreeWay three = render_three_ways(floor.mesh(), floor.scene);
        r.skip = !three.skip_reason.empty() ? three.skip_reason : three.error;
        if (!r.skip.empty()) return r;
        r.mmm = error_against_ray_cast(floor.scene.camera, three.mmm);
        r.softpipe = error_against_ray_cast(floor.scene.camera, three.softpipe);
        r.llvmpipe = error_against_ray_cast(floor.scene.camera, three.llvmpipe);
        std::printf("off the ray cast by > 1.5/255 (of %d pixels): mmm %.3f%% (worst %.1f), softpipe %.3f%% (%.1f), "
                    "llvmpipe %.3f%% (%.1f)\n", r.mmm.checked, r.mmm.off_percent(), r.mmm.worst, r.softpipe.off_percent(),
                    r.softpipe.worst, r.llvmpipe.off_percent(), r.llvmpipe.worst);
        return r;
    }();
    return m;
}

TEST(TexcoordPrecision, MesaMatchesTheRayCastUnderHeavyMinification) {
    const Measured& m = measured();
    if (!m.skip.empty()) GTEST_SKIP() << m.skip;
    ASSERT_GT(m.llvmpipe.checked, 10000);
    // Mesa is the yardstick the test below holds mmm to.
    EXPECT_LT(m.softpipe.off_percent(), 0.1);
    EXPECT_LT(m.llvmpipe.off_percent(), 0.1);
}

// mmm weights attributes with the unsnapped window positions (raster/README.md, section 8),
// as Mesa does; weighting them with the 1/256-pixel-snapped ones put 0.20% of these pixels off
// by more than 1.5/255 (worst 3.7/255).
TEST(TexcoordPrecision, MmmMatchesTheRayCastUnderHeavyMinification) {
    const Measured& m = measured();
    if (!m.skip.empty()) GTEST_SKIP() << m.skip;
    EXPECT_LT(m.mmm.off_percent(), 0.1);
}

}  // namespace
}  // namespace mmm::conformance

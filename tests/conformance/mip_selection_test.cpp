// Mip selection, measured instead of eyeballed: a texture whose level k is the flat grey k/8
// turns GL_LINEAR_MIPMAP_LINEAR into a λ meter, red = (1 - frac λ) d1/8 + frac λ (d1+1)/8 = λ/8
// for 0 <= λ <= 6 (GL 1.5 §3.8.8, "Mipmapping"). A screen-facing square is minified uniformly
// so that the exact ρ of eq. 3.17 is 2^1.25 texels per pixel, then turned in the screen plane.
//
// The exact ρ does not change when the square turns. Mesa's softpipe takes the approximation
// the spec allows right after eq. 3.17, f = max(m_u, m_v) with m_u = max(|∂u/∂x|, |∂u/∂y|)
// (the lower bound of the allowed range max(m_u, m_v) <= f <= m_u + m_v), which at 45° is
// ρ/√2: λ is 0.5 lower there. That is Mesa's legal choice, not an mmm bug, and it is the
// cause of the large mmm/softpipe differences on trilinear scenes (README: mip selection).
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "agreement.hpp"
#include "osmesa_render.hpp"

namespace mmm::conformance {
namespace {

constexpr int k_size = 128;
constexpr float k_lambda = 1.25f;
constexpr int k_texture = 64;

struct Probe {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> texcoords;
    std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
    std::vector<std::int32_t> triangle_material{0, 0};
    raster::Scene scene;
    raster::DrawMesh mesh() const { return {positions, {}, texcoords, {}, indices, triangle_material, {}}; }
};

raster::Texture flat(int size, float value) {
    return raster::Texture{size, size, std::vector<glm::vec4>(static_cast<std::size_t>(size * size), glm::vec4(value, value, value, 1.0f)), {}, {}};
}

/// The square turned by the rotation (c, s) = (cos θ, sin θ), given exactly (no libm).
Probe make_probe(float c, float s) {
    Probe p;
    p.scene.width = p.scene.height = k_size;
    p.scene.lighting = false;
    p.scene.sampler0 = {raster::Filter::trilinear, raster::Wrap::repeat, raster::Wrap::repeat};
    raster::Texture texture = flat(k_texture, 0.0f);
    for (int level = 1, size = k_texture / 2; size >= 1; ++level, size /= 2)
        texture.mips.push_back(flat(size, static_cast<float>(level) / 8.0f));
    p.scene.textures = {std::make_shared<const raster::Texture>(std::move(texture))};
    raster::Material m;
    m.texture0 = 0;
    p.scene.materials = {m};
    // World size of one pixel in the plane z = 0, 3 units in front of the default camera:
    // the visible half height is 3 / cot(fovy/2), cot from mmm's own projection matrix.
    const float cot = raster::projection_matrix(p.scene.camera, 1.0f)[1][1];
    const float pixel = 2.0f * 3.0f / cot / static_cast<float>(k_size);
    const float side = 0.9f * pixel * static_cast<float>(k_size);
    const float two_to_lambda = 2.0f * std::sqrt(std::sqrt(2.0f));  // 2^1.25 without libm pow
    const float repeats = two_to_lambda * side / (static_cast<float>(k_texture) * pixel);
    const glm::vec2 corners[4] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}};
    for (const glm::vec2& k : corners) {
        const glm::vec2 q = k * side;
        p.positions.push_back({c * q.x - s * q.y, s * q.x + c * q.y, 0.0f});
        p.texcoords.push_back((k + glm::vec2(0.5f)) * repeats);
    }
    return p;
}

/// λ read back from the red channel at the image centre (each 1/255 step is 8/255 in λ).
float lambda_at_centre(const std::vector<std::uint8_t>& rgba8) {
    const std::size_t centre = (static_cast<std::size_t>(k_size / 2) * k_size + k_size / 2) * 4;
    return static_cast<float>(rgba8[centre]) * 8.0f / 255.0f;
}

struct Lambdas {
    float mmm, softpipe, llvmpipe;
};

Lambdas measure(float c, float s, std::string& skip) {
    const Probe probe = make_probe(c, s);
    const ThreeWay three = render_three_ways(probe.mesh(), probe.scene);
    skip = three.skip_reason;
    if (!skip.empty() || !three.error.empty()) {
        if (skip.empty()) skip = three.error;
        return {};
    }
    return {lambda_at_centre(three.mmm), lambda_at_centre(three.softpipe), lambda_at_centre(three.llvmpipe)};
}

constexpr float k_quantum = 8.0f / 255.0f;  // one 8-bit step of red, in λ

TEST(MipSelection, AxisAlignedSquareGivesTheSameLambdaEverywhere) {
    std::string skip;
    const Lambdas l = measure(1.0f, 0.0f, skip);
    if (!skip.empty()) GTEST_SKIP() << skip;
    std::printf("axis-aligned: lambda mmm %.3f softpipe %.3f llvmpipe %.3f (exact %.3f)\n", l.mmm, l.softpipe, l.llvmpipe, k_lambda);
    EXPECT_NEAR(l.mmm, k_lambda, k_quantum);
    EXPECT_NEAR(l.softpipe, k_lambda, 2.0f * k_quantum);  // util_fast_log2 is an approximation
    EXPECT_NEAR(l.llvmpipe, k_lambda, 2.0f * k_quantum);
}

TEST(MipSelection, At45DegreesMmmKeepsTheExactRhoAndSoftpipeIsHalfALevelSharper) {
    std::string skip;
    const float half_sqrt2 = std::sqrt(0.5f);
    const Lambdas l = measure(half_sqrt2, half_sqrt2, skip);
    if (!skip.empty()) GTEST_SKIP() << skip;
    std::printf("45 degrees:   lambda mmm %.3f softpipe %.3f llvmpipe %.3f (exact %.3f)\n", l.mmm, l.softpipe, l.llvmpipe, k_lambda);
    // mmm: eq. 3.17 exactly, rotation invariant.
    EXPECT_NEAR(l.mmm, k_lambda, k_quantum);
    // softpipe: f = max(m_u, m_v) = ρ/√2, λ - 1/2; legal (GL 1.5 §3.8.8), kept as a test so a
    // Mesa that changes its approximation is noticed here and the README is updated.
    EXPECT_NEAR(l.softpipe, k_lambda - 0.5f, 2.0f * k_quantum);
}

}  // namespace
}  // namespace mmm::conformance

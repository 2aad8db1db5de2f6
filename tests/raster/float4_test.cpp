// The fragment path's four-lane arithmetic (float4.hpp) against the scalar formulas it stands
// for, written here out per component in the order the GL equations are evaluated: every lane
// must give the scalar result to the bit, on ordinary values and on the awkward ones (NaN,
// -0, infinities, values just outside 0..1; a NaN stays a NaN, see expect_same_bits).
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "float4.hpp"
#include "interpolate.hpp"
#include "texture.hpp"

namespace {

using namespace mmm::raster::detail;

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

float clamp01_scalar(float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }

// GL_INTERPOLATE, then GL_MODULATE, then the colour sum on rgb only, each clamped (§3.8.13, §3.9).
glm::vec4 combine_scalar(glm::vec4 t0, glm::vec4 t1, float blend, glm::vec4 primary, glm::vec4 secondary)
{
    const float keep = 1.0f - blend;
    glm::vec4 out;
    for (int c = 0; c < 4; ++c) {
        const float mixed = clamp01_scalar(t1[c] * blend + t0[c] * keep);
        const float modulated = clamp01_scalar(mixed * primary[c]);
        out[c] = c == 3 ? modulated : clamp01_scalar(modulated + secondary[c]);
    }
    return out;
}

// The same bits, except that any NaN equals any NaN: IEEE 754 leaves the sign and payload of a
// NaN result to the hardware, which on x86 picks them by operand order (an input NaN, or the
// "default NaN" of inf × 0), and the compiler may swap the operands of + and × in scalar and
// vector code alike. So NaN-ness is deterministic and tested; a NaN's bits are not promised.
void expect_same_bits(glm::vec4 expected, glm::vec4 actual)
{
    for (int c = 0; c < 4; ++c) {
        if (std::isnan(expected[c])) {
            EXPECT_TRUE(std::isnan(actual[c])) << "lane " << c;
            continue;
        }
        EXPECT_EQ(bits(expected[c]), bits(actual[c])) << "lane " << c;
    }
}

std::vector<float> awkward_values()
{
    const float inf = std::numeric_limits<float>::infinity();
    return {0.0f, -0.0f, 1.0f, 0.5f, -0.25f, 1.0f + 1e-7f, std::nextafter(1.0f, 2.0f), std::nextafter(0.0f, -1.0f),
            inf, -inf, std::numeric_limits<float>::quiet_NaN(), 3.0f, 1e-30f};
}

TEST(Float4, Clamp01KeepsNaNAndNegativeZeroAsTheScalarClamp)
{
    for (float v : awkward_values()) {
        const Float4 c = clamp01(splat(v));
        for (int lane = 0; lane < 4; ++lane) EXPECT_EQ(bits(clamp01_scalar(v)), bits(c[lane])) << v;
    }
    EXPECT_TRUE(std::isnan(clamp01(splat(std::numeric_limits<float>::quiet_NaN()))[0]));
    EXPECT_TRUE(std::signbit(clamp01(splat(-0.0f))[2]));
}

TEST(Float4, InterpolateEqualsTheGlmForm)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<float> value(-2.0f, 2.0f), weight(0.0f, 1.0f);
    for (int i = 0; i < 10000; ++i) {
        const glm::vec4 a0{value(random), value(random), value(random), value(random)};
        const glm::vec4 a1{value(random), value(random), value(random), value(random)};
        const glm::vec4 a2{value(random), value(random), value(random), value(random)};
        const PerspectiveWeights w{0.0f, weight(random), weight(random)};
        const glm::vec4 expected = interpolate(w, a0, a1, a2);
        const Interpolant4 a = make_interpolant(to_float4(a0), to_float4(a1), to_float4(a2));
        expect_same_bits(expected, to_vec4(interpolate4(a, w.l1, w.l2)));
    }
}

TEST(Float4, CombineEqualsTheScalarEquationsOnEveryValueClass)
{
    const std::vector<float> values = awkward_values();
    const std::vector<float> blends = {0.0f, 1.0f, 0.5f, 0.3f, -0.0f};
    for (float a : values)
        for (float b : values)
            for (float blend : blends) {
                const glm::vec4 t0{a, b, 0.25f, a}, t1{b, a, a, 0.75f};
                const glm::vec4 primary{0.9f, a, b, 0.5f}, secondary{b, 0.0f, a, b};
                expect_same_bits(combine_scalar(t0, t1, blend, primary, secondary),
                                 combine(t0, t1, blend, primary, secondary));
            }
}

TEST(Float4, CombineEqualsTheScalarEquationsOnRandomColours)
{
    std::mt19937 random(11);
    std::uniform_real_distribution<float> colour(-0.2f, 1.2f);
    const auto any = [&] { return glm::vec4{colour(random), colour(random), colour(random), colour(random)}; };
    for (int i = 0; i < 20000; ++i) {
        const glm::vec4 t0 = any(), t1 = any(), primary = any(), secondary = any();
        const float blend = colour(random);
        expect_same_bits(combine_scalar(t0, t1, blend, primary, secondary), combine(t0, t1, blend, primary, secondary));
    }
}

}  // namespace

// mmm's own log2 / exp2 / tan / pow against libm (the test may use libm; the renderer may not).
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "detmath.hpp"
#include "mmm/raster/raster.hpp"

namespace {

using mmm::raster::detail::det_cos;
using mmm::raster::detail::det_exp2;
using mmm::raster::detail::det_log2;
using mmm::raster::detail::det_pow;
using mmm::raster::detail::det_tan;

// Distance in units in the last place: the number of doubles between a and b (same sign).
std::int64_t ulps_apart(double a, double b)
{
    const auto ia = std::bit_cast<std::int64_t>(a);
    const auto ib = std::bit_cast<std::int64_t>(b);
    return ia > ib ? ia - ib : ib - ia;
}

std::int64_t ulps_apart_f(float a, float b)
{
    const auto ia = static_cast<std::int64_t>(std::bit_cast<std::int32_t>(a));
    const auto ib = static_cast<std::int64_t>(std::bit_cast<std::int32_t>(b));
    return ia > ib ? ia - ib : ib - ia;
}

// Uniform in [lo, hi) from the raw 64-bit engine output (std::*_distribution is not specified
// bit for bit, the engine is).
double uniform(std::mt19937_64& rng, double lo, double hi)
{
    const double unit = static_cast<double>(rng() >> 11) * 0x1p-53;
    return lo + (hi - lo) * unit;
}

constexpr int k_samples = 200000;

TEST(DetLog2, PowersOfTwoAreExact)
{
    for (int e = -1074; e <= 1023; ++e)
        ASSERT_EQ(det_log2(std::ldexp(1.0, e)), static_cast<double>(e)) << "2^" << e;
}

TEST(DetLog2, WithinTwoUlpOfLibmOverManyMagnitudes)
{
    std::mt19937_64 rng(1);
    std::int64_t worst = 0;
    for (int i = 0; i < k_samples; ++i) {
        // Mantissas near 1 (the hard case: result near 0) and across the exponent range.
        const double x = i % 2 == 0 ? uniform(rng, 0.5, 2.0) : std::exp2(uniform(rng, -1070.0, 1020.0));
        const std::int64_t d = ulps_apart(det_log2(x), std::log2(x));
        worst = std::max(worst, d);
        ASSERT_LE(d, 2) << "x = " << x;
    }
    RecordProperty("worst_ulps", static_cast<int>(worst));
}

TEST(DetLog2, SpecialValues)
{
    EXPECT_EQ(det_log2(0.0), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(det_log2(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isnan(det_log2(-1.0)));
    EXPECT_TRUE(std::isnan(det_log2(std::numeric_limits<double>::quiet_NaN())));
    EXPECT_EQ(det_log2(1.0), 0.0);
}

TEST(DetExp2, IntegersAreExact)
{
    for (int e = -1074; e <= 1023; ++e)
        ASSERT_EQ(det_exp2(static_cast<double>(e)), std::ldexp(1.0, e)) << "2^" << e;
}

TEST(DetExp2, WithinTwoUlpOfLibm)
{
    std::mt19937_64 rng(2);
    for (int i = 0; i < k_samples; ++i) {
        const double x = i % 2 == 0 ? uniform(rng, -1.0, 1.0) : uniform(rng, -1020.0, 1020.0);
        ASSERT_LE(ulps_apart(det_exp2(x), std::exp2(x)), 2) << "x = " << x;
    }
}

TEST(DetExp2, OverflowAndUnderflow)
{
    EXPECT_EQ(det_exp2(1024.0), std::numeric_limits<double>::infinity());
    EXPECT_EQ(det_exp2(-1076.0), 0.0);
    EXPECT_EQ(det_exp2(-1074.0), std::numeric_limits<double>::denorm_min());
    EXPECT_TRUE(std::isnan(det_exp2(std::numeric_limits<double>::quiet_NaN())));
}

TEST(DetTan, WithinThreeUlpOfLibmOnTheOpenQuarterTurn)
{
    std::mt19937_64 rng(3);
    const double half_pi = 1.5707963267948966;
    for (int i = 0; i < k_samples; ++i) {
        const double x = uniform(rng, -half_pi, half_pi);
        if (std::fabs(x) >= half_pi)
            continue;
        ASSERT_LE(ulps_apart(det_tan(x), std::tan(x)), 3) << "x = " << x;
    }
}

TEST(DetTan, OddAndZero)
{
    EXPECT_EQ(det_tan(0.0), 0.0);
    EXPECT_EQ(det_tan(-0.5), -det_tan(0.5));
    // The camera's common case: gluPerspective with fovy = 45 degrees takes tan(22.5 deg).
    EXPECT_LE(ulps_apart(det_tan(0.39269908169872414), std::tan(0.39269908169872414)), 1);
}

TEST(DetCos, WithinThreeUlpOfLibmUpToARightAngle)
{
    std::mt19937_64 rng(5);
    for (int i = 0; i < k_samples; ++i) {
        const double x = uniform(rng, -1.5, 1.5);
        ASSERT_LE(ulps_apart(det_cos(x), std::cos(x)), 3) << "x = " << x;
    }
    EXPECT_EQ(det_cos(0.0), 1.0);
}

TEST(DetPow, ZeroToTheZeroIsOneAsGL)
{
    EXPECT_EQ(det_pow(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(det_pow(0.3f, 0.0f), 1.0f);
    EXPECT_EQ(det_pow(0.0f, 5.0f), 0.0f);
    EXPECT_EQ(det_pow(1.0f, 128.0f), 1.0f);
    EXPECT_EQ(det_pow(2.0f, 10.0f), 1024.0f);
    EXPECT_EQ(det_pow(0.5f, 3.0f), 0.125f);
    EXPECT_EQ(mmm::raster::pow_deterministic(0.25f, 0.5f), 0.5f);
}

TEST(DetPow, WithinOneFloatUlpOfDoublePrecisionLibm)
{
    // The specular range: bases in (0, 1], exponents 0..128, plus a few bases above 1.
    std::mt19937_64 rng(4);
    int not_correctly_rounded = 0;
    for (int i = 0; i < k_samples; ++i) {
        const auto x = static_cast<float>(i % 4 == 0 ? uniform(rng, 1.0, 4.0) : uniform(rng, 0.0, 1.0));
        const auto y = static_cast<float>(uniform(rng, 0.0, 128.0));
        const auto expected = static_cast<float>(std::pow(static_cast<double>(x), static_cast<double>(y)));
        const std::int64_t d = ulps_apart_f(det_pow(x, y), expected);
        ASSERT_LE(d, 1) << x << "^" << y;
        not_correctly_rounded += d != 0 ? 1 : 0;
    }
    // Double-precision intermediates make a float mismatch a near-tie event: rare.
    EXPECT_LE(not_correctly_rounded, k_samples / 10000);
}

}  // namespace

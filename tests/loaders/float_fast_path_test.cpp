// The float fast path of text_scan (Clinger's, done in float) against std::from_chars, which is
// correctly rounded: every number the fast path accepts must give the same bits, and it must
// refuse everything it cannot do exactly.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "text_scan.hpp"

namespace mmm::loaders::detail {
namespace {

std::uint32_t bits(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, 4);
    return b;
}

/// True when the fast path takes the whole of `text`; `value` is its result.
bool fast(std::string_view text, float& value) {
    const char* stop = nullptr;
    return parse_float_fast(text.data(), text.data() + text.size(), stop, value) && stop == text.data() + text.size();
}

float reference(std::string_view text) {
    float value = 0;
    const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    EXPECT_EQ(error, std::errc{}) << text;
    EXPECT_EQ(stop, text.data() + text.size()) << text;
    return value;
}

/// One decimal of a shape exporters write: %.Nf, %g, %e, integers, with leading zeros and dots.
std::string random_decimal(std::mt19937_64& random) {
    char text[64];
    const double sign = random() % 2 ? -1.0 : 1.0;
    const double value = sign * std::ldexp(double(random() % 10000000) / 10000000.0, int(random() % 40) - 20);
    switch (random() % 8) {
        case 0: std::snprintf(text, sizeof text, "%.6f", value); break;
        case 1: std::snprintf(text, sizeof text, "%g", value); break;
        case 2: std::snprintf(text, sizeof text, "%e", value); break;
        case 3: std::snprintf(text, sizeof text, "%.*f", int(random() % 9), value); break;
        case 4: std::snprintf(text, sizeof text, "%.*e", int(random() % 8), value); break;
        case 5:  // the 2^24 boundary of the significand, with a point somewhere
            std::snprintf(text, sizeof text, "%llue%d", 16777216ull - 64 + random() % 128, int(random() % 23) - 11);
            break;
        case 6:  // short significands with exponents written like 1e-010
            std::snprintf(text, sizeof text, "%llue%s%03d", static_cast<unsigned long long>(random() % 100000),
                          random() % 2 ? "-" : "+", int(random() % 13));
            break;
        default: std::snprintf(text, sizeof text, "%.9g", value); break;
    }
    return text;
}

TEST(FloatFastPath, AgreesBitForBitWithFromCharsOnTwoMillionExporterDecimals) {
    std::mt19937_64 random(31337);  // fixed seed: the same numbers every run
    std::size_t taken = 0;
    constexpr int k_count = 2000000;
    for (int i = 0; i < k_count; ++i) {
        const std::string text = random_decimal(random);
        float value = 0;
        if (!fast(text, value)) continue;
        ++taken;
        ASSERT_EQ(bits(value), bits(reference(text))) << text;
    }
    // Most of these shapes are short enough for the fast path; the rest are refused, not guessed.
    EXPECT_GT(taken, std::size_t{k_count / 2});
    EXPECT_LT(taken, std::size_t{k_count});
}

TEST(FloatFastPath, ParseFloatStillAgreesWhereTheFastPathRefuses) {
    std::mt19937_64 random(4242);
    for (int i = 0; i < 200000; ++i) {
        const std::string text = random_decimal(random);
        float value = 0;
        ASSERT_EQ(parse_float(text, value), NumberStatus::ok) << text;
        ASSERT_EQ(bits(value), bits(reference(text))) << text;
    }
}

TEST(FloatFastPath, EdgeCases) {
    for (const char* text : {"0", "-0", "-0.000000", ".5", "-.5", "5.", "1e-010", "1E5", "1e+5", "2.E1", "00000001.5",
                             "16777215", "1677721.5", "0.0000000001", "9999999e10", "1e10", "-1e-10", "0.1", "0.3",
                             "0.000726", "12345678", "-0.510865", "0.999999", "123456.7", "1234567e-10"}) {
        float value = 0;
        ASSERT_TRUE(fast(text, value)) << text;
        EXPECT_EQ(bits(value), bits(reference(text))) << text;
    }
    float value = 0;
    ASSERT_TRUE(fast("-0", value));
    EXPECT_EQ(bits(value), 0x80000000u);
    // Beyond exact float arithmetic, or not a plain decimal: left to the general parser.
    for (const char* text : {"16777216", "0.16777216", "1e11", "1e-11", "3.4028234", "0.00000000001", "+1", "-", ".",
                             "e5", "1e", "1e+", "1.5x", "nan", "inf", "0x10", "1,5", "--1", "1e101", ""}) {
        EXPECT_FALSE(fast(text, value)) << text;
    }
}

TEST(FloatFastPath, StopsAtABlankAndNowhereElse) {
    const std::string text = "0.25 7";
    const char* stop = nullptr;
    float value = 0;
    ASSERT_TRUE(parse_float_fast(text.data(), text.data() + text.size(), stop, value));
    EXPECT_EQ(value, 0.25f);
    EXPECT_EQ(stop, text.data() + 4);
    const std::string glued = "0.25#";
    EXPECT_FALSE(parse_float_fast(glued.data(), glued.data() + glued.size(), stop, value));
}

}  // namespace
}  // namespace mmm::loaders::detail

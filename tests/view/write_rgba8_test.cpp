// The viewer's conversion of the framebuffer into its texture: the very bytes of raster's
// Framebuffer::to_rgba8 (what a saved PNG holds), for every kind of float, in both byte orders.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "view_session.hpp"

namespace {

using mmm::view::ByteOrder;

/// Floats where the rounding could go wrong: 64 neighbours each side of every k / 255 and
/// (k + 0.5) / 255, the ends of the range and what lies beyond, and a sweep over all bit
/// patterns (every 65521st: NaNs, denormals, both signs, huge values).
std::vector<float> awkward_floats() {
    std::vector<float> v;
    auto around = [&](float centre) {
        float down = centre, up = centre;
        v.push_back(centre);
        for (int i = 0; i < 64; ++i) {
            down = std::nextafter(down, -1.0f);
            up = std::nextafter(up, 2.0f);
            v.push_back(down);
            v.push_back(up);
        }
    };
    for (int k = 0; k <= 255; ++k) {
        around(static_cast<float>(k) / 255.0f);
        around((static_cast<float>(k) + 0.5f) / 255.0f);
    }
    const float inf = std::numeric_limits<float>::infinity();
    for (float f : {0.0f, -0.0f, 1.0f, -1.0f, 2.0f, 1e30f, -1e30f, inf, -inf, std::numeric_limits<float>::quiet_NaN(),
                    -std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min()}) {
        v.push_back(f);
    }
    for (std::uint64_t u = 0; u <= 0xFFFFFFFFu; u += 65521u) v.push_back(std::bit_cast<float>(static_cast<std::uint32_t>(u)));
    while (v.size() % 4 != 0) v.push_back(0.5f);
    return v;
}

/// A framebuffer `width` pixels wide holding `values` four to a pixel (the last row padded).
mmm::raster::Framebuffer frame_of(const std::vector<float>& values, int width) {
    mmm::raster::Framebuffer fb;
    const std::size_t pixels = values.size() / 4;
    fb.width = width;
    fb.height = static_cast<int>((pixels + static_cast<std::size_t>(width) - 1) / static_cast<std::size_t>(width));
    fb.color.assign(static_cast<std::size_t>(fb.width) * static_cast<std::size_t>(fb.height), glm::vec4(0.25f));
    for (std::size_t p = 0; p < pixels; ++p) {
        fb.color[p] = glm::vec4(values[4 * p], values[4 * p + 1], values[4 * p + 2], values[4 * p + 3]);
    }
    return fb;
}

TEST(WriteRgba8, RgbaIsToRgba8ByteForByte) {
    const mmm::raster::Framebuffer fb = frame_of(awkward_floats(), 333);
    const std::vector<std::uint8_t> expected = fb.to_rgba8();
    std::vector<std::uint8_t> got(expected.size(), 0x5A);
    mmm::view::write_rgba8(fb, got.data(), static_cast<std::size_t>(fb.width) * 4, ByteOrder::rgba);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_EQ(got[i], expected[i]) << "byte " << i << " from " << fb.color[i / 4][static_cast<int>(i % 4)];
    }
}

TEST(WriteRgba8, BgraSwapsRedAndBlueAndLeavesTheRowPaddingAlone) {
    const mmm::raster::Framebuffer fb = frame_of(awkward_floats(), 200);
    const std::vector<std::uint8_t> rgba = fb.to_rgba8();
    const std::size_t row = static_cast<std::size_t>(fb.width) * 4, pitch = row + 12;
    std::vector<std::uint8_t> got(pitch * static_cast<std::size_t>(fb.height), 0x5A);
    mmm::view::write_rgba8(fb, got.data(), pitch, ByteOrder::bgra);
    for (std::size_t y = 0; y < static_cast<std::size_t>(fb.height); ++y) {
        for (std::size_t x = 0; x < static_cast<std::size_t>(fb.width); ++x) {
            const std::uint8_t* in = rgba.data() + y * row + 4 * x;
            const std::uint8_t* out = got.data() + y * pitch + 4 * x;
            ASSERT_EQ(out[0], in[2]);
            ASSERT_EQ(out[1], in[1]);
            ASSERT_EQ(out[2], in[0]);
            ASSERT_EQ(out[3], in[3]);
        }
        for (std::size_t i = row; i < pitch; ++i) ASSERT_EQ(got[y * pitch + i], 0x5A) << "padding of row " << y;
    }
}

TEST(WriteRgba8, AKeptEightBitPlaneIsCopiedInBothOrders) {
    const mmm::raster::Framebuffer floats = frame_of(awkward_floats(), 199);
    mmm::raster::Framebuffer bytes;
    bytes.keep = mmm::raster::Planes{true, false, false};
    bytes.width = floats.width;
    bytes.height = floats.height;
    bytes.rgba8 = floats.to_rgba8();
    const std::size_t row = static_cast<std::size_t>(floats.width) * 4, pitch = row + 8;
    for (ByteOrder order : {ByteOrder::rgba, ByteOrder::bgra}) {
        std::vector<std::uint8_t> from_floats(pitch * static_cast<std::size_t>(floats.height), 0x5A);
        std::vector<std::uint8_t> from_bytes(from_floats.size(), 0x5A);
        mmm::view::write_rgba8(floats, from_floats.data(), pitch, order);
        mmm::view::write_rgba8(bytes, from_bytes.data(), pitch, order);
        EXPECT_TRUE(from_bytes == from_floats) << (order == ByteOrder::rgba ? "rgba" : "bgra");
    }
}

}  // namespace

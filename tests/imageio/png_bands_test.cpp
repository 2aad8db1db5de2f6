// The fast levels' PNG writer (imageio/src/png_bands.cpp): row bands deflated independently and
// joined into one zlib stream. libpng must read the file back to the very pixels (libpng checks
// every chunk's CRC and the stream's Adler-32), and the bytes must not depend on the threads.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "codecs.hpp"

namespace mmm::imageio::detail {
namespace {

namespace fs = std::filesystem;

/// 8-bit values (as floats v / 255) from a fixed generator, with runs so deflate finds matches.
core::Image pattern_image(int width, int height) {
    core::Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(std::size_t(width) * std::size_t(height) * 4);
    std::uint32_t state = 12345;
    for (std::size_t i = 0; i < image.rgba.size(); ++i) {
        if (i % 7 == 0) state = state * 1664525u + 1013904223u;
        image.rgba[i] = float((state >> 24) & 0xff) / 255.0f;
    }
    return image;
}

DecodedImage decoded(const std::string& png) {
    DecodedImage out;
    const DecodeResult result = decode_png(png, std::uint64_t{1} << 28, out);
    EXPECT_EQ(result.status, DecodeStatus::ok) << result.message;
    return out;
}

/// The bytes for 1, 2, 3 and 8 threads are one file, and libpng decodes it to `image` exactly.
void expect_same_bytes_and_pixels(const core::Image& image, int level) {
    std::string one;
    ASSERT_EQ(encode_png_bands(image, level, 1, one), "");
    for (int threads : {2, 3, 8}) {
        std::string other;
        ASSERT_EQ(encode_png_bands(image, level, threads, other), "");
        EXPECT_EQ(other, one) << threads << " threads, level " << level;
    }
    const DecodedImage back = decoded(one);
    EXPECT_EQ(back.image.width, image.width);
    EXPECT_EQ(back.image.height, image.height);
    EXPECT_EQ(back.channels, 4);
    EXPECT_TRUE(back.image.rgba == image.rgba) << "level " << level;
}

TEST(PngBands, ManyBandsOddWidthSameBytesForEveryThreadCountAndExactPixels) {
    const core::Image image = pattern_image(333, 1003);
    ASSERT_GT(image.height, 3 * png_band_rows(image.width, image.height));  // several bands
    ASSERT_NE(image.height % png_band_rows(image.width, image.height), 0);   // and a short last one
    for (int level = 1; level <= 6; ++level) expect_same_bytes_and_pixels(image, level);
}

TEST(PngBands, OneBandAndOneRowBands) {
    expect_same_bytes_and_pixels(pattern_image(3, 2), 2);  // one band
    // A row longer than a band: one row per band.
    const core::Image wide = pattern_image(70000, 3);
    EXPECT_EQ(png_band_rows(wide.width, wide.height), 1);
    expect_same_bytes_and_pixels(wide, 2);
}

/// Every golden reference re-encoded at the default level decodes to its pixels, identically for
/// any number of threads.
TEST(PngBands, EveryGoldenReferenceRoundTrips) {
    int count = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(MMM_GOLDEN_DIR)) {
        const fs::path png = entry.path() / "expected.png";
        if (!fs::is_regular_file(png)) continue;
        std::ifstream in(png, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const DecodedImage original = decoded(bytes);
        SCOPED_TRACE(png.string());
        expect_same_bytes_and_pixels(original.image, k_default_png_level);
        ++count;
    }
    EXPECT_GT(count, 50);
}

}  // namespace
}  // namespace mmm::imageio::detail

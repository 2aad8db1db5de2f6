// The row-by-row PNG writer (imageio::PngRowWriter): the file write_image writes for the same
// pixels, byte for byte, at the default and the extreme levels, fed in bands of any size; an
// unfinished picture or too many rows is an error that leaves the target as it was; and the
// float → 8-bit rounding that both sides use agrees with round(v · 255) where adding 0.5 did not.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "codecs.hpp"
#include "mmm/imageio/imageio.hpp"

namespace mmm::imageio {
namespace {

namespace fs = std::filesystem;

std::string file_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct TempDir {
    fs::path path = fs::temp_directory_path() / ("mmm_png_rows_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                 "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    TempDir() { fs::create_directories(path); }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

/// 8-bit values from a fixed generator with runs, and the same image as floats v / 255.
std::vector<std::uint8_t> pattern(int width, int height) {
    std::vector<std::uint8_t> bytes(std::size_t(width) * std::size_t(height) * 4);
    std::uint32_t state = 777;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        if (i % 5 == 0) state = state * 1664525u + 1013904223u;
        bytes[i] = static_cast<std::uint8_t>(state >> 24);
    }
    return bytes;
}

core::Image as_floats(const std::vector<std::uint8_t>& bytes, int width, int height) {
    core::Image image{width, height, std::vector<float>(bytes.size())};
    for (std::size_t i = 0; i < bytes.size(); ++i) image.rgba[i] = static_cast<float>(bytes[i]) / 255.0f;
    return image;
}

TEST(PngRows, SameFileAsWriteImageInAnyBands) {
    TempDir dir;
    const int width = 97, height = 150;
    const std::vector<std::uint8_t> bytes = pattern(width, height);
    for (int level : {-1, 0, 9}) {
        WriteImageOptions options;
        options.png_compression = level;
        ASSERT_EQ(write_image(dir.path / "whole.png", as_floats(bytes, width, height), options), "");
        const std::string expected = file_bytes(dir.path / "whole.png");
        for (int band : {1, 64, 150}) {
            PngRowWriter writer(dir.path / "rows.png", width, height, level);
            for (int y = 0; y < height; y += band) {
                ASSERT_TRUE(writer.add_rows(bytes.data() + std::size_t(y) * width * 4, std::min(band, height - y)));
            }
            EXPECT_GT(writer.encoded_bytes(), 0u);
            ASSERT_EQ(writer.finish(), "");
            EXPECT_EQ(file_bytes(dir.path / "rows.png"), expected) << "level " << level << ", bands of " << band;
        }
    }
}

TEST(PngRows, UnfinishedPictureLeavesTheTargetAsItWas) {
    TempDir dir;
    const fs::path target = dir.path / "kept.png";
    { std::ofstream(target) << "the old file"; }
    const std::vector<std::uint8_t> bytes = pattern(10, 10);
    const std::string named = "cannot write " + target.string() + ": ";
    {
        PngRowWriter short_one(target, 10, 10);
        ASSERT_TRUE(short_one.add_rows(bytes.data(), 9));
        // While it is written, the rows are in a temporary beside the target, not in it.
        EXPECT_EQ(file_bytes(target), "the old file");
        EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 2);
        EXPECT_EQ(short_one.finish(), named + "cannot encode PNG: the picture is unfinished");
    }
    PngRowWriter long_one(target, 10, 10);
    EXPECT_FALSE(long_one.add_rows(bytes.data(), 11));
    EXPECT_EQ(long_one.error(), named + "cannot encode PNG: more rows than the image has");
    EXPECT_FALSE(long_one.add_rows(bytes.data(), 1));  // stays failed
    EXPECT_EQ(long_one.finish(), named + "cannot encode PNG: more rows than the image has");
    EXPECT_EQ(file_bytes(target), "the old file");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);  // no temporary left
}

TEST(PngRows, AWriterDestroyedUnfinishedLeavesNoTemporary) {
    TempDir dir;
    const std::vector<std::uint8_t> bytes = pattern(64, 64);
    {
        PngRowWriter writer(dir.path / "never.png", 64, 64, 0);
        ASSERT_TRUE(writer.add_rows(bytes.data(), 32));
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 0);
}

TEST(PngRows, TheCompressedFileIsNotHeldInMemory) {
    // Level 0 stores: the file is about the size of the pixels (4 MiB), far more than is held.
    TempDir dir;
    const int side = 1024;
    const std::vector<std::uint8_t> bytes = pattern(side, side);
    PngRowWriter writer(dir.path / "big.png", side, side, 0);
    std::size_t most_held = 0;
    for (int y = 0; y < side; y += 64) {
        ASSERT_TRUE(writer.add_rows(bytes.data() + std::size_t(y) * side * 4, 64));
        most_held = std::max(most_held, writer.held_bytes());
    }
    ASSERT_EQ(writer.finish(), "");
    const auto file_size = static_cast<std::size_t>(fs::file_size(dir.path / "big.png"));
    EXPECT_GT(file_size, std::size_t{4} << 20);
    EXPECT_LT(most_held, std::size_t{1} << 20);
    EXPECT_EQ(writer.encoded_bytes(), file_size);
}

TEST(PngRows, ATargetThatCannotBeWrittenIsRefusedBeforeAnyRow) {
    TempDir dir;
    PngRowWriter writer(dir.path, 4, 4);  // a directory
    EXPECT_EQ(writer.error(), "is a directory");
    const std::vector<std::uint8_t> bytes = pattern(4, 4);
    EXPECT_FALSE(writer.add_rows(bytes.data(), 4));
    EXPECT_EQ(writer.finish(), "is a directory");
}

TEST(PngRows, EightBitRoundingIsRoundOfTheFloatProduct) {
    // 0x1.0101p-9 · 255 rounds to the float just below 0.5: round gives 0, where adding 0.5 in
    // float (the sum rounds up to 1) gave 1.
    const float just_below_half = 0x1.0101p-9f;
    ASSERT_LT(just_below_half * 255.0f, 0.5f);
    EXPECT_EQ(detail::to_unorm8(just_below_half), 0);
    EXPECT_EQ(detail::to_unorm8(0.5f / 255.0f), 1);
    EXPECT_EQ(detail::to_unorm8(127.5f / 255.0f), 128);
    EXPECT_EQ(detail::to_unorm8(-0.0f), 0);
    EXPECT_EQ(detail::to_unorm8(std::nanf("")), 0);
    EXPECT_EQ(detail::to_unorm8(2.0f), 255);
    for (int v = 0; v <= 255; ++v) EXPECT_EQ(detail::to_unorm8(static_cast<float>(v) / 255.0f), v);
}

}  // namespace
}  // namespace mmm::imageio

// The row-by-row PNG writer (imageio::PngRowWriter): the file write_image writes for the same
// pixels, byte for byte, at the default and the extreme levels, fed in bands of any size and
// deflated on any number of threads, read back by libpng and by OpenImageIO; an unfinished
// picture, too many rows or a write that fails on a helper thread is an error that leaves the
// target as it was; and the float → 8-bit rounding that both sides use agrees with round(v · 255)
// where adding 0.5 did not.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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
#include "oiio_module.hpp"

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

std::size_t chunks_named(const std::string& png, const char* type) {
    std::size_t count = 0;
    for (std::size_t at = 8; at + 8 <= png.size();) {
        const auto byte = [&](std::size_t k) { return static_cast<std::size_t>(static_cast<unsigned char>(png[at + k])); };
        const std::size_t size = byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
        if (png.compare(at + 4, 4, type) == 0) ++count;
        at += 12 + size;
    }
    return count;
}

float* grow(void* context, std::size_t floats) {
    auto* rgba = static_cast<std::vector<float>*>(context);
    rgba->resize(floats);
    return rgba->data();
}

/// The pixels OpenImageIO's own PNG reader (through the mmm_oiio module) finds in `png`.
std::vector<float> read_by_openimageio(const std::string& png, int& width, int& height) {
    std::string why;
    const detail::OiioModule* module = detail::oiio_module(why);
    EXPECT_NE(module, nullptr) << why;
    std::vector<float> rgba;
    if (module == nullptr) return rgba;
    int channels = 0;
    char format[64] = "";
    char error[512] = "";
    EXPECT_EQ(module->read_memory(png.data(), png.size(), "png", std::uint64_t{1} << 28, grow, &rgba, &width, &height,
                                  &channels, format, sizeof format, error, sizeof error),
              0)
        << error;
    EXPECT_EQ(channels, 4);
    EXPECT_STREQ(format, "png");
    return rgba;
}

TEST(PngRows, ManyBandsOnAnyThreadsAreWriteImagesFileReadByLibpngAndOpenImageIO) {
    TempDir dir;
    const int width = 333, height = 1003;  // several bands of the encoder, and a short last one
    ASSERT_NE(height % detail::png_band_rows(width, height), 0);
    const std::vector<std::uint8_t> bytes = pattern(width, height);
    const core::Image floats = as_floats(bytes, width, height);
    for (int level : {-1, 1, 6}) {
        WriteImageOptions options;
        options.png_compression = level;
        ASSERT_EQ(write_image(dir.path / "whole.png", floats, options), "");
        const std::string expected = file_bytes(dir.path / "whole.png");
        EXPECT_GT(chunks_named(expected, "IDAT"), 3u) << "level " << level;  // a chunk per band
        for (int threads : {1, 2, 3, 8}) {
            for (int band : {1, 7, 64, height}) {
                PngRowWriter writer(dir.path / "rows.png", width, height, level, {}, threads);
                for (int y = 0; y < height; y += band)
                    ASSERT_TRUE(writer.add_rows(bytes.data() + std::size_t(y) * width * 4, std::min(band, height - y)));
                ASSERT_EQ(writer.finish(), "");
                EXPECT_EQ(writer.encoded_bytes(), expected.size());
                EXPECT_EQ(file_bytes(dir.path / "rows.png"), expected)
                    << "level " << level << ", " << threads << " threads, rows in calls of " << band;
            }
        }
        detail::DecodedImage by_libpng;
        ASSERT_EQ(detail::decode_png(expected, std::uint64_t{1} << 28, by_libpng).status, detail::DecodeStatus::ok);
        EXPECT_TRUE(by_libpng.image.rgba == floats.rgba) << "level " << level;
        int w = 0, h = 0;
        EXPECT_TRUE(read_by_openimageio(expected, w, h) == floats.rgba) << "level " << level;
        EXPECT_EQ(w, width);
        EXPECT_EQ(h, height);
    }
}

TEST(PngRows, AFileWriteFailingWhileBandsAreDeflatedOnTwoThreadsFailsThePictureAndLeavesNoTemporary) {
    TempDir dir;
    const fs::path target = dir.path / "limited.png";
    { std::ofstream(target) << "the old file"; }
    const int side = 512;
    const std::vector<std::uint8_t> bytes = pattern(side, side);  // far more than 64 KiB deflated
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        struct rlimit limit {};
        limit.rlim_cur = limit.rlim_max = 64 << 10;
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(2);
        PngRowWriter writer(target, side, side, -1, {}, 2);
        bool refused = false;
        for (int y = 0; y < side && !refused; y += 64) refused = !writer.add_rows(bytes.data() + std::size_t(y) * side * 4, 64);
        const std::string error = writer.finish();
        ::_exit(error == "cannot write " + target.string() + ": File too large" ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
    EXPECT_EQ(file_bytes(target), "the old file");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);  // no temporary left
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

// write_image / read_image round trips, GL's 8-bit conversion, EXR with a Z channel, and the
// atomic write (no temporary left behind, nothing written on failure).
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "mmm/loaders/image.hpp"

namespace mmm::loaders {
namespace {

namespace fs = std::filesystem;

/// A fresh empty folder per test, removed at the end.
class ImageIo : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("mmm_image_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::size_t file_count() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
    }
    fs::path dir_;
};

Image gradient(int w, int h) {
    Image image;
    image.width = w;
    image.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (float v : {float(x) / float(w - 1), float(y) / float(h - 1), 0.25f, 1.0f - float(x) / float(w - 1)})
                image.rgba.push_back(v);
    return image;
}

TEST_F(ImageIo, PngStoresRoundOfValueTimes255AndReadsBackValueOver255) {
    Image image;
    image.width = 4;
    image.height = 1;
    // -1 and 2 clamp; 0.5 * 255 = 127.5 rounds up to 128; 0.1 * 255 = 25.5 → 26 (GL: round(c * (2^8 - 1))).
    image.rgba = {-1, 2, 0.5f, 0.1f, 0, 1, 1.0f / 255, 254.5f / 255, 0.2f, 0.4f, 0.6f, 0.8f, 1, 1, 1, 0};
    const fs::path path = dir_ / "a.png";
    ASSERT_EQ(write_image(path, image), "");
    const ImageResult back = read_image(path);
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back.image.width, 4);
    ASSERT_EQ(back.image.height, 1);
    const std::vector<int> expected = {0, 255, 128, 26, 0, 255, 1, 255, 51, 102, 153, 204, 255, 255, 255, 0};
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_EQ(back.image.rgba[i], float(expected[i]) / 255.0f) << "channel " << i;
    EXPECT_EQ(file_count(), 1u);  // no temporary left behind
}

TEST_F(ImageIo, PngAlphaIsNotPremultipliedOnRead) {
    Image image;
    image.width = 1;
    image.height = 1;
    image.rgba = {1, 0.5f, 0, 0.2f};
    ASSERT_EQ(write_image(dir_ / "alpha.png", image), "");
    const ImageResult back = read_image(dir_ / "alpha.png");
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.image.rgba, (std::vector<float>{1, 128 / 255.0f, 0, 51 / 255.0f}));
}

TEST_F(ImageIo, ExrFloatRoundTripIsExactAndZStaysFloat) {
    Image image = gradient(5, 3);
    image.rgba[0] = 1.0f / 3.0f;  // not representable in half
    WriteImageOptions options;
    options.pixel_type = PixelType::float32;
    for (int i = 0; i < 15; ++i) options.extra_channel.push_back(1.0f + float(i) / 7.0f);
    ASSERT_EQ(write_image(dir_ / "f.exr", image, options), "");
    const ImageResult back = read_image(dir_ / "f.exr");
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.image.rgba, image.rgba);

    options.pixel_type = PixelType::uint8;  // EXR: uint8 means half
    ASSERT_EQ(write_image(dir_ / "h.exr", image, options), "");
    const ImageResult half = read_image(dir_ / "h.exr");
    ASSERT_TRUE(half.ok());
    EXPECT_EQ(half.image.rgba[0], 0.333251953125f);  // 1/3 rounded to half (11 significant bits)
    EXPECT_EQ(half.image.rgba[4], 0.25f);
}

TEST_F(ImageIo, BottomUpFormatsStillGiveTheTopRowFirst) {
    // TGA and BMP store rows bottom-up; OpenImageIO turns them around, so every format reads
    // back exactly what was written, row 0 first.
    Image image = gradient(7, 5);
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 1.0f;  // BMP keeps no alpha
    for (const char* name : {"g.tga", "g.bmp", "g.png", "g.tif"}) {
        ASSERT_EQ(write_image(dir_ / name, image), "") << name;
        const ImageResult back = read_image(dir_ / name);
        ASSERT_TRUE(back.ok()) << name;
        ASSERT_EQ(back.image.rgba.size(), image.rgba.size()) << name;
        for (std::size_t i = 0; i < image.rgba.size(); ++i)
            ASSERT_EQ(back.image.rgba[i], std::floor(image.rgba[i] * 255.0f + 0.5f) / 255.0f) << name << " value " << i;
    }
}

TEST_F(ImageIo, MissingAndUndecodableFilesAreDiagnostics) {
    const ImageResult missing = read_image(dir_ / "nope.png");
    ASSERT_EQ(missing.diagnostics.size(), 1u);
    EXPECT_EQ(missing.diagnostics[0].code, DiagCode::file_unreadable);
    std::ofstream(dir_ / "bad.png") << "this is not a png";
    const ImageResult bad = read_image(dir_ / "bad.png");
    ASSERT_EQ(bad.diagnostics.size(), 1u);
    EXPECT_EQ(bad.diagnostics[0].code, DiagCode::wrong_format);
    EXPECT_EQ(format_diagnostic(bad.diagnostics[0]), (dir_ / "bad.png").string() + ": error: not a PNG file [wrong-format]");
}

TEST_F(ImageIo, FailedWritesLeaveNothing) {
    Image image = gradient(2, 2);
    image.rgba.pop_back();
    EXPECT_NE(write_image(dir_ / "short.png", image), "");
    EXPECT_NE(write_image(dir_ / "no_such_folder" / "x.png", gradient(2, 2)), "");
    EXPECT_NE(write_image(dir_ / "x.unknownformat", gradient(2, 2)), "");
    EXPECT_EQ(file_count(), 0u);
}

TEST_F(ImageIo, WriteFileAtomicallyReplacesTheWholeFile) {
    const fs::path path = dir_ / "out.txt";
    ASSERT_EQ(write_file_atomically(path, "first version, longer"), "");
    ASSERT_EQ(write_file_atomically(path, "second"), "");
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "second");
    EXPECT_EQ(file_count(), 1u);
    EXPECT_NE(write_file_atomically(dir_ / "missing_dir" / "f.txt", "x"), "");
}

}  // namespace
}  // namespace mmm::loaders

// write_image / read_image round trips, GL's 8-bit conversion, EXR with a Z channel, and the
// atomic write (no temporary left behind, nothing written on failure). The PNG and EXR codecs:
// every PNG colour type and bit depth libpng's transforms expand (built here byte by byte),
// compression levels, and files that lie: wrong magic, truncation, headers claiming more pixels
// than the file could hold.
#include <sys/resource.h>
#include <unistd.h>
#include <zlib.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "codecs.hpp"
#include "mmm/imageio/imageio.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MMM_HAS_ASAN 1
#endif
#endif
#ifndef MMM_HAS_ASAN
#define MMM_HAS_ASAN 0
#endif

namespace mmm::imageio {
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

core::Image gradient(int w, int h) {
    core::Image image;
    image.width = w;
    image.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (float v : {float(x) / float(w - 1), float(y) / float(h - 1), 0.25f, 1.0f - float(x) / float(w - 1)})
                image.rgba.push_back(v);
    return image;
}

TEST_F(ImageIo, WriteRgba8GivesTheSameBytesBackFromPng) {
    // Every byte value, in a 16 x 16 image (1024 values, each of the 256 four times).
    std::vector<std::uint8_t> rgba(16 * 16 * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>((i * 7) % 256);
    const fs::path png = dir_ / "rgba8.png";
    ASSERT_EQ(write_rgba8(png, 16, 16, rgba), "");
    const ImageResult back = read_image(png);
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back.image.width, 16);
    ASSERT_EQ(back.image.height, 16);
    ASSERT_EQ(back.image.rgba.size(), rgba.size());
    for (std::size_t i = 0; i < rgba.size(); ++i)
        ASSERT_EQ(back.image.rgba[i], static_cast<float>(rgba[i]) / 255.0f) << "value " << i;
    EXPECT_EQ(image_from_rgba8(16, 16, rgba).rgba, back.image.rgba);
}

TEST_F(ImageIo, WriteRgba8RefusesAPixelCountThatDoesNotMatch) {
    const std::vector<std::uint8_t> rgba(4 * 4 * 4 - 1);
    EXPECT_EQ(write_rgba8(dir_ / "short.png", 4, 4, rgba),
              "cannot write " + (dir_ / "short.png").string() + ": the pixels are not width x height x 4 bytes");
    EXPECT_EQ(file_count(), 0u);
    EXPECT_TRUE(image_from_rgba8(4, 4, rgba).rgba.empty());
    EXPECT_TRUE(image_from_rgba8(-1, 4, std::vector<std::uint8_t>(16)).rgba.empty());
}

TEST_F(ImageIo, PngStoresRoundOfValueTimes255AndReadsBackValueOver255) {
    core::Image image;
    image.width = 4;
    image.height = 1;
    // -1 and 2 clamp; 0.5 * 255 = 127.5 rounds up to 128; 0.1 * 255 = 25.5 → 26 (GL: round(c * (2^8 - 1))).
    image.rgba = {-1, 2, 0.5f, 0.1f, 0, 1, 1.0f / 255, 254.5f / 255, 0.2f, 0.4f, 0.6f, 0.8f, 1, 1, 1, 0};
    const fs::path path = dir_ / "a.png";
    ASSERT_EQ(imageio::write_image(path, image), "");
    const imageio::ImageResult back = imageio::read_image(path);
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back.image.width, 4);
    ASSERT_EQ(back.image.height, 1);
    const std::vector<int> expected = {0, 255, 128, 26, 0, 255, 1, 255, 51, 102, 153, 204, 255, 255, 255, 0};
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_EQ(back.image.rgba[i], float(expected[i]) / 255.0f) << "channel " << i;
    EXPECT_EQ(file_count(), 1u);  // no temporary left behind
}

TEST_F(ImageIo, PngAlphaIsNotPremultipliedOnRead) {
    core::Image image;
    image.width = 1;
    image.height = 1;
    image.rgba = {1, 0.5f, 0, 0.2f};
    ASSERT_EQ(imageio::write_image(dir_ / "alpha.png", image), "");
    const imageio::ImageResult back = imageio::read_image(dir_ / "alpha.png");
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.image.rgba, (std::vector<float>{1, 128 / 255.0f, 0, 51 / 255.0f}));
}

TEST_F(ImageIo, ExrFloatRoundTripIsExactAndZStaysFloat) {
    core::Image image = gradient(5, 3);
    image.rgba[0] = 1.0f / 3.0f;  // not representable in half
    imageio::WriteImageOptions options;
    options.pixel_type = core::PixelType::float32;
    for (int i = 0; i < 15; ++i) options.extra_channel.push_back(1.0f + float(i) / 7.0f);
    ASSERT_EQ(imageio::write_image(dir_ / "f.exr", image, options), "");
    const imageio::ImageResult back = imageio::read_image(dir_ / "f.exr");
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.image.rgba, image.rgba);

    options.pixel_type = core::PixelType::uint8;  // EXR: uint8 means half
    ASSERT_EQ(imageio::write_image(dir_ / "h.exr", image, options), "");
    const imageio::ImageResult half = imageio::read_image(dir_ / "h.exr");
    ASSERT_TRUE(half.ok());
    EXPECT_EQ(half.image.rgba[0], 0.333251953125f);  // 1/3 rounded to half (11 significant bits)
    EXPECT_EQ(half.image.rgba[4], 0.25f);
}

TEST_F(ImageIo, BottomUpFormatsStillGiveTheTopRowFirst) {
    // TGA and BMP store rows bottom-up; OpenImageIO turns them around, so every format reads
    // back exactly what was written, row 0 first.
    core::Image image = gradient(7, 5);
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 1.0f;  // BMP keeps no alpha
    for (const char* name : {"g.tga", "g.bmp", "g.png", "g.tif"}) {
        ASSERT_EQ(imageio::write_image(dir_ / name, image), "") << name;
        const imageio::ImageResult back = imageio::read_image(dir_ / name);
        ASSERT_TRUE(back.ok()) << name;
        ASSERT_EQ(back.image.rgba.size(), image.rgba.size()) << name;
        for (std::size_t i = 0; i < image.rgba.size(); ++i)
            ASSERT_EQ(back.image.rgba[i], std::floor(image.rgba[i] * 255.0f + 0.5f) / 255.0f) << name << " value " << i;
    }
}

TEST_F(ImageIo, MissingAndUndecodableFilesAreDiagnostics) {
    const imageio::ImageResult missing = imageio::read_image(dir_ / "nope.png");
    ASSERT_EQ(missing.diagnostics.size(), 1u);
    EXPECT_EQ(missing.diagnostics[0].code, core::DiagCode::file_unreadable);
    std::ofstream(dir_ / "bad.png") << "this is not a png";
    const imageio::ImageResult bad = imageio::read_image(dir_ / "bad.png");
    ASSERT_EQ(bad.diagnostics.size(), 1u);
    EXPECT_EQ(bad.diagnostics[0].code, core::DiagCode::wrong_format);
    EXPECT_EQ(core::format_diagnostic(bad.diagnostics[0]), (dir_ / "bad.png").string() + ": error: not a PNG file [wrong-format]");
}

TEST_F(ImageIo, FailedWritesLeaveNothing) {
    core::Image image = gradient(2, 2);
    image.rgba.pop_back();
    EXPECT_NE(imageio::write_image(dir_ / "short.png", image), "");
    EXPECT_NE(imageio::write_image(dir_ / "no_such_folder" / "x.png", gradient(2, 2)), "");
    EXPECT_NE(imageio::write_image(dir_ / "x.unknownformat", gradient(2, 2)), "");
    EXPECT_EQ(imageio::write_image(dir_ / "noext", gradient(2, 2)),
              "cannot write " + (dir_ / "noext").string() + ": no image format: the name has no extension");
    EXPECT_EQ(file_count(), 0u);
}

TEST_F(ImageIo, WriteFileAtomicallyReplacesTheWholeFile) {
    const fs::path path = dir_ / "out.txt";
    ASSERT_EQ(core::write_file_atomically(path, "first version, longer"), "");
    ASSERT_EQ(core::write_file_atomically(path, "second"), "");
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "second");
    EXPECT_EQ(file_count(), 1u);
    EXPECT_NE(core::write_file_atomically(dir_ / "missing_dir" / "f.txt", "x"), "");
}

// ---- PNG built by hand -------------------------------------------------------------------

std::string be32(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
    const std::string body = type + data;
    const auto crc = static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
    return be32(static_cast<std::uint32_t>(data.size())) + body + be32(crc);
}

std::string deflate(const std::string& raw) {
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::string out(size, '\0');
    compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 9);
    out.resize(size);
    return out;
}

/// A PNG of `scanlines` (filter byte 0 + packed samples per row, already in Adam7 pass order for
/// an interlaced file) with the chunks in `extra` between IHDR and IDAT.
std::string make_png(std::uint32_t w, std::uint32_t h, int depth, int colour, int interlace, const std::string& scanlines,
                     const std::string& extra = "") {
    const std::string ihdr = be32(w) + be32(h) + char(depth) + char(colour) + '\0' + '\0' + char(interlace);
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + extra + chunk("IDAT", deflate(scanlines)) + chunk("IEND", "");
}

std::vector<float> rgba_over_255(std::initializer_list<int> values) {
    std::vector<float> out;
    for (int v : values) out.push_back(float(v) / 255.0f);
    return out;
}

TEST_F(ImageIo, PngPaletteAndTrnsExpandToTheirColours) {
    // 2 x 2 with a 2-bit palette of four entries.
    const std::string plte = chunk("PLTE", std::string("\x0a\x14\x1e\x28\x32\x3c\x46\x50\x5a\x64\x6e\x78", 12));
    // 2 bits per index: row 0 holds 0, 1 (0b00'01'0000), row 1 holds 2, 3 (0b10'11'0000).
    std::ofstream(dir_ / "p.png", std::ios::binary) << make_png(2, 2, 2, 3, 0, std::string("\x00\x10\x00\xb0", 4), plte);
    const imageio::ImageResult p = imageio::read_image(dir_ / "p.png");
    ASSERT_TRUE(p.ok()) << p.diagnostics[0].message;
    EXPECT_EQ(p.channels, 3);
    EXPECT_EQ(p.image.rgba, rgba_over_255({10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 100, 110, 120, 255}));
    // tRNS gives the first two entries alpha 0 and 128; the others stay opaque.
    const std::string trns = plte + chunk("tRNS", std::string("\x00\x80", 2));
    std::ofstream(dir_ / "t.png", std::ios::binary) << make_png(2, 2, 2, 3, 0, std::string("\x00\x10\x00\xb0", 4), trns);
    const imageio::ImageResult t = imageio::read_image(dir_ / "t.png");
    ASSERT_TRUE(t.ok());
    EXPECT_EQ(t.channels, 4);
    EXPECT_EQ(t.image.rgba, rgba_over_255({10, 20, 30, 0, 40, 50, 60, 128, 70, 80, 90, 255, 100, 110, 120, 255}));
}

TEST_F(ImageIo, PngLowBitGreyTrnsAnd16BitGrey) {
    // 1-bit grey scales 1 to 255; grey tRNS (value 0) makes those pixels transparent.
    std::ofstream(dir_ / "g1.png", std::ios::binary)
        << make_png(3, 1, 1, 0, 0, std::string("\x00\xa0", 2), chunk("tRNS", std::string("\x00\x00", 2)));
    const imageio::ImageResult g1 = imageio::read_image(dir_ / "g1.png");
    ASSERT_TRUE(g1.ok());
    EXPECT_EQ(g1.channels, 2);
    EXPECT_EQ(g1.image.rgba, rgba_over_255({255, 255, 255, 255, 0, 0, 0, 0, 255, 255, 255, 255}));
    // 16-bit grey: v / 65535 with the low byte kept.
    std::ofstream(dir_ / "g16.png", std::ios::binary) << make_png(2, 1, 16, 0, 0, std::string("\x00\x12\x34\xff\xff", 5));
    const imageio::ImageResult g16 = imageio::read_image(dir_ / "g16.png");
    ASSERT_TRUE(g16.ok());
    EXPECT_EQ(g16.channels, 1);
    const float v = float(0x1234) / 65535.0f;
    EXPECT_EQ(g16.image.rgba, (std::vector<float>{v, v, v, 1, 1, 1, 1, 1}));
}

TEST_F(ImageIo, InterlacedPngGivesTheSamePixelsAsItsPlainTwin) {
    // 3 x 3 8-bit grey, pixel (x, y) = 10 * (3y + x) + 5. Adam7 on 3 x 3: pass 1 has (0,0), pass
    // 4 (2,0), pass 5 (0,2), (2,2), pass 6 (1,0), (1,2), pass 7 the whole of row 1.
    const auto px = [](int x, int y) { return char(10 * (3 * y + x) + 5); };
    std::string plain;
    for (int y = 0; y < 3; ++y) plain += std::string(1, '\0') + px(0, y) + px(1, y) + px(2, y);
    std::string adam7;
    adam7 += std::string(1, '\0') + px(0, 0);                               // pass 1
    adam7 += std::string(1, '\0') + px(2, 0);                               // pass 4
    adam7 += std::string(1, '\0') + px(0, 2) + px(2, 2);                    // pass 5
    adam7 += std::string(1, '\0') + px(1, 0) + std::string(1, '\0') + px(1, 2);  // pass 6
    adam7 += std::string(1, '\0') + px(0, 1) + px(1, 1) + px(2, 1);         // pass 7
    std::ofstream(dir_ / "plain.png", std::ios::binary) << make_png(3, 3, 8, 0, 0, plain);
    std::ofstream(dir_ / "adam7.png", std::ios::binary) << make_png(3, 3, 8, 0, 1, adam7);
    const imageio::ImageResult a = imageio::read_image(dir_ / "plain.png");
    const imageio::ImageResult b = imageio::read_image(dir_ / "adam7.png");
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE(b.ok()) << b.diagnostics[0].message;
    EXPECT_EQ(a.image.rgba, b.image.rgba);
    EXPECT_EQ(b.image.rgba[4 * 4], 45.0f / 255.0f);  // the centre
}

/// read_texture gives an 8-bit PNG's bytes, each the v of read_image's v / 255 (image.rgba left
/// empty), and any other file as read_image reads it; decode_texture likewise from memory.
void expect_texture_reads_as_image(const fs::path& path, bool eight_bit) {
    const imageio::ImageResult image = imageio::read_image(path);
    ASSERT_TRUE(image.ok()) << path;
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const imageio::ImageResult& texture : {imageio::read_texture(path), imageio::decode_texture(bytes, path.string())}) {
        ASSERT_TRUE(texture.ok()) << path;
        EXPECT_EQ(texture.image.width, image.image.width) << path;
        EXPECT_EQ(texture.image.height, image.image.height) << path;
        EXPECT_EQ(texture.channels, image.channels) << path;
        EXPECT_EQ(texture.rgba8.empty(), !eight_bit) << path;
        if (!eight_bit) {
            EXPECT_EQ(texture.image.rgba, image.image.rgba) << path;
            continue;
        }
        EXPECT_TRUE(texture.image.rgba.empty()) << path;
        ASSERT_EQ(texture.rgba8.size(), image.image.rgba.size()) << path;
        for (std::size_t i = 0; i < texture.rgba8.size(); ++i)
            ASSERT_EQ(float(texture.rgba8[i]) / 255.0f, image.image.rgba[i]) << path << ", value " << i;
    }
}

TEST_F(ImageIo, TexturesOf8BitPngsAreTheirBytes) {
    const std::string plte = chunk("PLTE", std::string("\x0a\x14\x1e\x28\x32\x3c\x46\x50\x5a\x64\x6e\x78", 12));
    std::ofstream(dir_ / "p.png", std::ios::binary) << make_png(2, 2, 2, 3, 0, std::string("\x00\x10\x00\xb0", 4), plte);
    std::ofstream(dir_ / "t.png", std::ios::binary)
        << make_png(2, 2, 2, 3, 0, std::string("\x00\x10\x00\xb0", 4), plte + chunk("tRNS", std::string("\x00\x80", 2)));
    std::ofstream(dir_ / "g1.png", std::ios::binary)
        << make_png(3, 1, 1, 0, 0, std::string("\x00\xa0", 2), chunk("tRNS", std::string("\x00\x00", 2)));
    std::ofstream(dir_ / "g16.png", std::ios::binary) << make_png(2, 1, 16, 0, 0, std::string("\x00\x12\x34\xff\xff", 5));
    // 3 x 3 8-bit grey, interlaced, as in the twin test above: each pass's rows, filter byte 0.
    const auto px = [](int x, int y) { return char(10 * (3 * y + x) + 5); };
    const std::string none(1, '\0');
    const std::string adam7 = none + px(0, 0) + none + px(2, 0) + none + px(0, 2) + px(2, 2) + none + px(1, 0) + none +
                              px(1, 2) + none + px(0, 1) + px(1, 1) + px(2, 1);
    std::ofstream(dir_ / "adam7.png", std::ios::binary) << make_png(3, 3, 8, 0, 1, adam7);
    for (const char* name : {"p.png", "t.png", "g1.png", "adam7.png"}) expect_texture_reads_as_image(dir_ / name, true);
    expect_texture_reads_as_image(dir_ / "g16.png", false);
    const fs::path textures = MMM_TEXTURE_TEST_DATA;
    for (const char* name : {"marker.png", "marker_grey.png", "marker_grey_alpha.png", "flat.png"})
        expect_texture_reads_as_image(textures / name, true);
    expect_texture_reads_as_image(textures / "marker_rgba16.png", false);
    expect_texture_reads_as_image(textures / "marker_rgb_half.exr", false);
}

TEST_F(ImageIo, PngCompressionLevelsKeepThePixels) {
    const core::Image image = gradient(61, 37);
    std::vector<std::uintmax_t> sizes;
    for (int level : {0, 1, 2, 6, 9, -1}) {
        imageio::WriteImageOptions options;
        options.png_compression = level;
        const fs::path path = dir_ / ("l" + std::to_string(level) + ".png");
        ASSERT_EQ(imageio::write_image(path, image, options), "") << level;
        const imageio::ImageResult back = imageio::read_image(path);
        ASSERT_TRUE(back.ok());
        for (std::size_t i = 0; i < image.rgba.size(); ++i)
            ASSERT_EQ(back.image.rgba[i], std::floor(image.rgba[i] * 255.0f + 0.5f) / 255.0f) << level << " " << i;
        sizes.push_back(fs::file_size(path));
    }
    EXPECT_GT(sizes[0], 61u * 37u * 4u);  // stored
    EXPECT_LT(sizes[4], sizes[2]);        // 9 is smaller than the default level
    imageio::WriteImageOptions bad;
    bad.png_compression = 10;
    EXPECT_EQ(imageio::write_image(dir_ / "bad.png", image, bad), "PNG compression level must be 0..9 (or -1)");
    EXPECT_FALSE(fs::exists(dir_ / "bad.png"));
}

/// Reads `bytes` saved as NAME; expects exactly one error and returns it.
core::Diagnostic read_one_error(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    const imageio::ImageResult r = imageio::read_image(path);
    EXPECT_TRUE(r.image.rgba.empty());
    if (r.diagnostics.size() != 1) {
        ADD_FAILURE() << r.diagnostics.size() << " diagnostics";
        return {};
    }
    return r.diagnostics[0];
}

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// 8192 x 8192 8-bit RGBA (256 MiB of samples, 1 GiB as floats: within the pixel limit, so only
/// the file's size can refuse it) in a 74-byte file.
std::string png_bomb() {
    const std::string ihdr = be32(8192) + be32(8192) + std::string("\x08\x06\x00\x00\x00", 5);
    const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", std::string(17, 'x')) +
                            chunk("IEND", "");
    EXPECT_EQ(png.size(), 74u);
    return png;
}

TEST_F(ImageIo, PngHeaderClaimingMoreThanTheFileHoldsIsRefusedBeforeAllocating) {
    const core::Diagnostic d = read_one_error(dir_ / "bomb.png", png_bomb());
    EXPECT_EQ(d.code, core::DiagCode::image_unreadable);
    EXPECT_EQ(d.message, "cannot decode PNG: the header's 8192 x 8192 pixels cannot come from a file of 74 bytes "
                         "(truncated or corrupt)");
    // The same in a child with 512 MiB of address space: any allocation of the image would fail.
    // (Not under AddressSanitizer, whose shadow memory needs terabytes of address space.)
#if !defined(__SANITIZE_ADDRESS__) && !MMM_HAS_ASAN
    // "threadsafe": the child is a fresh run of this test, not a fork of a process whose other
    // threads (OpenImageIO's, after the TGA tests) may hold locks.
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const fs::path path = dir_ / "bomb.png";
    const auto child = [&] {
            const rlimit limit{512u << 20, 512u << 20};
            setrlimit(RLIMIT_AS, &limit);
            const imageio::ImageResult r = imageio::read_image(path);
            std::exit(r.diagnostics.size() == 1 && r.diagnostics[0].code == core::DiagCode::image_unreadable ? 0 : 1);
    };
    EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
#endif
    // Over the pixel limit: too large, whatever the file holds.
    EXPECT_EQ(read_one_error(dir_ / "huge.png", make_png(65536, 65536, 1, 0, 0, std::string(9, '\0'))).code, core::DiagCode::too_large);
}

TEST_F(ImageIo, APngSignatureFollowedByZerosFailsAtTheFirstChunkHeader) {
    // 400 MB, sparse: the signature, then a chunk header of zeros. Refused from the first 33
    // bytes, before the file is read whole (the message is mmm's, not libpng's after a read).
    const fs::path path = dir_ / "zeros.png";
    std::ofstream(path, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8);
    fs::resize_file(path, 400u << 20);
    const imageio::ImageResult r = imageio::read_image(path);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(core::format_diagnostic(r.diagnostics[0]), path.string() + ": error: cannot decode PNG: invalid chunk type [image-unreadable]");
    // A first chunk that is not IHDR.
    EXPECT_EQ(read_one_error(dir_ / "text.png", std::string("\x89PNG\r\n\x1a\n", 8) + chunk("tEXt", "a")).message,
              "cannot decode PNG: the first chunk is tEXt, not IHDR");
}

TEST_F(ImageIo, AValidPngHeaderFollowedByMoreThanItsPixelsCanFillIsRefusedBeforeReading) {
    // 1 x 1 8-bit grey: 2 bytes of rows, so at most 4 + 16 MiB of file; this one is 100 MiB.
    const fs::path path = dir_ / "tail.png";
    std::ofstream(path, std::ios::binary) << make_png(1, 1, 8, 0, 0, std::string(2, '\0'));
    fs::resize_file(path, 100u << 20);
    const imageio::ImageResult r = imageio::read_image(path);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].message, "cannot decode PNG: a file of 104857600 bytes is more than its 1 x 1 pixels can "
                                        "fill (at most 16777220 bytes)");
}

TEST_F(ImageIo, APngOfTwoToThe31PixelsIsTooLargeLikeAny) {
    // 46341 x 46341 > 2^31 and 2^31 - 1 wide: too-large from IHDR, before libpng sizes its row
    // buffers (it said "Out of memory" for these, where 30000 x 30000 was too-large).
    for (const std::uint32_t side : {46341u, 30000u}) {
        const core::Diagnostic d = read_one_error(dir_ / "big.png", make_png(side, side, 8, 6, 0, std::string(9, '\0')));
        EXPECT_EQ(d.code, core::DiagCode::too_large);
        EXPECT_EQ(d.message, "image too large: " + std::to_string(side) + " x " + std::to_string(side) + " pixels");
    }
    const core::Diagnostic wide = read_one_error(dir_ / "wide.png", make_png(0x7fffffffu, 1, 16, 6, 0, std::string(9, '\0')));
    EXPECT_EQ(wide.code, core::DiagCode::too_large);
    EXPECT_EQ(wide.message, "image too large: 2147483647 x 1 pixels");
}

TEST_F(ImageIo, APcxHeaderClaimingMoreThanItsFileCanHoldIsRefusedBeforeDecoding) {
    // 3 planes of 4000 x 4000 in a 200-byte file: runs give at most 32 bytes per file byte.
    std::string pcx(200, '\0');
    pcx[0] = 0x0A, pcx[1] = 5, pcx[2] = 1, pcx[3] = 8;
    const auto put16 = [&](std::size_t at, unsigned v) { pcx[at] = char(v & 0xff), pcx[at + 1] = char(v >> 8); };
    put16(8, 3999), put16(10, 3999), put16(66, 4000);
    pcx[65] = 3;
    const core::Diagnostic d = read_one_error(dir_ / "claim.pcx", pcx);
    EXPECT_EQ(d.code, core::DiagCode::image_unreadable);
    EXPECT_EQ(d.message, "cannot decode PCX: byte 4: 4000 x 4000 pixels cannot come from a file of 200 bytes");
}

TEST_F(ImageIo, ATgaHeaderClaimingMorePixelsThanItsFileCanHoldIsTooLargeBeforeDecoding) {
    // 8192 x 8192 (the pixel limit itself) in an 18-byte TGA header: formats read through
    // OpenImageIO hold at most 4096 pixels per file byte.
    std::string tga(18, '\0');
    tga[2] = 2;                        // uncompressed true colour
    tga[13] = 0x20, tga[15] = 0x20;    // width and height 8192, little-endian
    tga[16] = 32, tga[17] = 8;         // 32 bits per pixel, 8 of them alpha
    const core::Diagnostic d = read_one_error(dir_ / "claim.tga", tga);
    EXPECT_EQ(d.code, core::DiagCode::too_large);
    EXPECT_NE(d.message.find(", more than a file of 18 bytes can hold (4096 pixels per byte)"), std::string::npos) << d.message;
}

TEST_F(ImageIo, AZeroFilledPngIsWrongFormatWithoutBeingRead) {
    // 400 MB, sparse: only the first bytes are looked at.
    const fs::path path = dir_ / "zeros.png";
    std::ofstream(path).close();
    fs::resize_file(path, 400u << 20);
    const imageio::ImageResult r = imageio::read_image(path);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(core::format_diagnostic(r.diagnostics[0]), path.string() + ": error: not a PNG file [wrong-format]");
    // And an EXR's bytes named .png, a PNG's named .exr.
    std::ofstream(dir_ / "exr.png", std::ios::binary) << read_bytes(MMM_TEXTURE_TEST_DATA "/marker_rgb_half.exr");
    EXPECT_EQ(imageio::read_image(dir_ / "exr.png").diagnostics.at(0).code, core::DiagCode::wrong_format);
    std::ofstream(dir_ / "png.exr", std::ios::binary) << read_bytes(MMM_TEXTURE_TEST_DATA "/marker.png");
    EXPECT_EQ(imageio::read_image(dir_ / "png.exr").diagnostics.at(0).message, "not an OpenEXR file");
}

TEST_F(ImageIo, EveryTruncatedPngIsOneError) {
    ASSERT_EQ(imageio::write_image(dir_ / "whole.png", gradient(9, 7)), "");
    const std::string whole = read_bytes(dir_ / "whole.png");
    for (std::size_t n = 0; n < whole.size(); ++n) {
        const core::Diagnostic d = read_one_error(dir_ / "cut.png", whole.substr(0, n));
        ASSERT_EQ(d.code, n < 8 ? core::DiagCode::wrong_format : core::DiagCode::image_unreadable) << n << ": " << d.message;
    }
    EXPECT_EQ(read_one_error(dir_ / "cut.png", whole.substr(0, 40)).message, "cannot decode PNG: the file is truncated");
    // A damaged IDAT is libpng's error, in the diagnostic (never printed by libpng itself).
    std::string damaged = whole;
    damaged[damaged.size() - 20] ^= 0x55;
    EXPECT_EQ(read_one_error(dir_ / "cut.png", damaged).code, core::DiagCode::image_unreadable);
}

TEST_F(ImageIo, EveryTruncatedExrIsOneError) {
    imageio::WriteImageOptions options;
    options.extra_channel.assign(9 * 7, 0.5f);
    ASSERT_EQ(imageio::write_image(dir_ / "whole.exr", gradient(9, 7), options), "");
    const std::string whole = read_bytes(dir_ / "whole.exr");
    for (std::size_t n = 0; n < whole.size(); ++n) {
        const core::Diagnostic d = read_one_error(dir_ / "cut.exr", whole.substr(0, n));
        ASSERT_EQ(d.code, n < 4 ? core::DiagCode::wrong_format : core::DiagCode::image_unreadable) << n << ": " << d.message;
    }
}

/// `exr` with its dataWindow attribute's four ints replaced.
std::string with_data_window(std::string exr, int min_x, int min_y, int max_x, int max_y) {
    const std::string key("dataWindow\0box2i\0", 17);
    const std::size_t at = exr.find(key);
    EXPECT_NE(at, std::string::npos);
    const int box[4] = {min_x, min_y, max_x, max_y};
    std::memcpy(exr.data() + at + key.size() + 4, box, sizeof box);  // after the 4-byte size
    return exr;
}

TEST_F(ImageIo, ExrDataWindowLiesAreRefusedBeforeAllocating) {
    ASSERT_EQ(imageio::write_image(dir_ / "whole.exr", gradient(9, 7)), "");
    const std::string whole = read_bytes(dir_ / "whole.exr");
    const core::Diagnostic big = read_one_error(dir_ / "big.exr", with_data_window(whole, 0, 0, 8191, 8191));
    EXPECT_EQ(big.code, core::DiagCode::image_unreadable);
    EXPECT_NE(big.message.find("8192 x 8192 pixels cannot come from a file of"), std::string::npos) << big.message;
    const core::Diagnostic overflow = read_one_error(dir_ / "overflow.exr", with_data_window(whole, INT_MIN, 0, INT_MAX, 6));
    EXPECT_EQ(overflow.message, "cannot decode OpenEXR: the data window is empty or overflows");
    EXPECT_EQ(read_one_error(dir_ / "empty.exr", with_data_window(whole, 5, 0, 4, 6)).code, core::DiagCode::image_unreadable);
    EXPECT_EQ(read_one_error(dir_ / "huge.exr", with_data_window(whole, 0, 0, 65535, 65535)).code, core::DiagCode::too_large);
    // An attribute claiming 2 GiB (OpenEXR would allocate it) is refused from the header walk.
    std::string claims = whole;
    const std::string key("compression\0compression\0", 24);
    const std::size_t at = claims.find(key);
    ASSERT_NE(at, std::string::npos);
    std::memcpy(claims.data() + at + key.size(), "\xff\xff\xff\x7f", 4);
    EXPECT_EQ(read_one_error(dir_ / "claims.exr", claims).message,
              "cannot decode OpenEXR: attribute compression claims 2147483647 bytes, more than the file holds");
}

TEST_F(ImageIo, ExrOffsetDataWindowAndHalfRoundTrip) {
    // A data window that does not start at x = 0 reads as its own size, the same pixels.
    ASSERT_EQ(imageio::write_image(dir_ / "w.exr", gradient(9, 7)), "");
    std::ofstream(dir_ / "m.exr", std::ios::binary) << with_data_window(read_bytes(dir_ / "w.exr"), 100, 0, 108, 6);
    const imageio::ImageResult a = imageio::read_image(dir_ / "w.exr");
    const imageio::ImageResult b = imageio::read_image(dir_ / "m.exr");
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE(b.ok()) << b.diagnostics[0].message;
    EXPECT_EQ(b.image.width, 9);
    EXPECT_EQ(b.image.height, 7);
    EXPECT_EQ(a.image.rgba, b.image.rgba);
    EXPECT_EQ(a.channels, 4);
    EXPECT_EQ(a.format, "openexr");
}

TEST_F(ImageIo, DecodeImageFromMemoryGivesWhatReadImageGivesTheFile) {
    for (const char* name : {"m.png", "m.exr", "m.jpg"}) {
        ASSERT_EQ(imageio::write_image(dir_ / name, gradient(5, 3)), "");
        std::ifstream in(dir_ / name, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const imageio::ImageResult file = imageio::read_image(dir_ / name);
        const imageio::ImageResult memory = imageio::decode_image(bytes, "embedded");
        ASSERT_TRUE(file.ok() && memory.ok()) << name;
        EXPECT_EQ(memory.image.rgba, file.image.rgba) << name;
        EXPECT_EQ(memory.format, file.format) << name;
        EXPECT_EQ(memory.channels, file.channels) << name;
    }
    const imageio::ImageResult cut = imageio::decode_image(std::string("\xff\xd8\xff\xe0", 4), "x.gltf");  // a JPEG's first bytes only
    ASSERT_EQ(cut.diagnostics.size(), 1u);
    EXPECT_EQ(cut.diagnostics[0].code, core::DiagCode::image_unreadable);
    EXPECT_EQ(cut.diagnostics[0].message.rfind("cannot decode: ", 0), 0u) << cut.diagnostics[0].message;
    const imageio::ImageResult gif = imageio::decode_image(std::string("GIF89a\x01\x00\x01\x00", 10), "x.gltf");
    ASSERT_EQ(gif.diagnostics.size(), 1u);
    EXPECT_EQ(core::format_diagnostic(gif.diagnostics[0]),
              "x.gltf: error: an image in memory is read as PNG, JPEG or OpenEXR only [format-unavailable]");
    core::Limits small;
    small.max_texture_pixels = 14;
    std::ifstream in(dir_ / "m.png", std::ios::binary);
    const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const imageio::ImageResult big = imageio::decode_image(png, "x.gltf", small);
    ASSERT_EQ(big.diagnostics.size(), 1u);
    EXPECT_EQ(big.diagnostics[0].code, core::DiagCode::too_large);
}

}  // namespace
}  // namespace mmm::imageio

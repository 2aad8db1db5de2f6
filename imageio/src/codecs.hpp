#pragma once
// Internal: mmm's PNG codec (libpng) and OpenEXR codec (OpenEXR), both from and to memory, so
// that the fuzz targets decode exactly what read_image decodes and every write goes out through
// write_file_atomically. The values follow image.hpp's conventions.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mmm/core/limits.hpp"
#include "mmm/imageio/imageio.hpp"

namespace mmm::imageio::detail {

/// unavailable: this build has no decoder for the format (mmm built without OpenEXR).
enum class DecodeStatus { ok, corrupt, too_large, unavailable };

struct DecodeResult {
    DecodeStatus status = DecodeStatus::ok;
    std::string message;  ///< why, when not ok
};

/// A decoded file: RGBA floats (image.hpp's rules) and the channel count the file stores. From
/// decode_png_8bit, an 8-bit PNG's RGBA bytes in `rgba8` instead (image.rgba empty).
struct DecodedImage {
    core::Image image;
    std::vector<std::uint8_t> rgba8;
    int channels = 0;
};

/// The zlib limit on how far deflate can expand: no stream of N bytes inflates to more than about
/// 1032 * N bytes. A header that claims more pixel data than its file could hold is a lie (or a
/// truncated file), and is refused before anything is allocated for it.
constexpr std::uint64_t k_max_deflate_ratio = core::Limits::k_deflate_bytes_per_byte;

bool is_png(std::string_view bytes);

/// The PNG checks that need only the file's first 33 bytes (`head`: the signature, the first
/// chunk's header and IHDR) and its size: the first chunk is IHDR (a type of four letters, or
/// `invalid chunk type`), its pixels within `max_pixels` (`too_large`), and a file of `file_bytes`
/// no bigger than those pixels can fill (Limits::k_png_extra_bytes). Made before the file is read
/// whole, so that a signature followed by 400 MB of zeros fails after 33 bytes.
[[nodiscard]] DecodeResult check_png_head(std::string_view head, std::uint64_t file_bytes, std::uint64_t max_pixels);

/// Decodes a whole PNG held in memory: palette and tRNS expanded, 1/2/4-bit grey scaled to 8 bits,
/// 16 bits kept, no gamma or colour-space conversion; alpha as stored. Refuses (`too_large`) more
/// than `max_pixels` pixels, and (`corrupt`) a header whose pixel data cannot fit the file's size
/// at deflate's best ratio, before allocating. Rows are converted as they are decoded, into room
/// reserved but not touched, so a truncated file uses memory only for the rows it has.
/// libpng's own errors and warnings never print: errors become `message`, warnings are dropped.
[[nodiscard]] DecodeResult decode_png(std::string_view bytes, std::uint64_t max_pixels, DecodedImage& out);

/// decode_png, but a PNG of 8 bits a sample (after the expansions) keeps them: RGBA bytes in
/// out.rgba8, the bytes v of decode_png's values v / 255, a quarter of the floats' memory. A
/// 16-bit PNG decodes to floats as with decode_png.
[[nodiscard]] DecodeResult decode_png_8bit(std::string_view bytes, std::uint64_t max_pixels, DecodedImage& out);

/// zlib level used when WriteImageOptions::png_compression is -1 (see imageio/README.md, "PNG
/// output", for the measurements behind it).
constexpr int k_default_png_level = 2;

/// Whether `level` (0..9) is written by the banded encoder (1 to 6) rather than by libpng row by
/// row (0 stores; 7 to 9 keep libpng's adaptive filter choice, for files kept in a repository).
constexpr bool png_level_is_banded(int level) { return level >= 1 && level <= 6; }

/// Encodes RGBA floats as an 8-bit RGBA PNG (each value through to_unorm8) into `bytes`. `level`
/// is zlib's 0..9 or -1 for k_default_png_level: encode_png_bands for the banded levels (on up
/// to png_threads() threads), else encode_png_libpng. Returns an empty string on success, else
/// the error.
[[nodiscard]] std::string encode_png(const core::Image& image, int level, std::string& bytes);

/// libpng's encoder, one row at a time (besides the output, one 8-bit row and zlib's state):
/// SUB on every row for levels 1 to 6, libpng's adaptive choice for 7 to 9, none for 0.
[[nodiscard]] std::string encode_png_libpng(const core::Image& image, int level, std::string& bytes);

/// The threads encode_png deflates on: the cores, at most 4 (never changes the bytes).
int png_threads();

/// The rows of one band of encode_png_bands (the last band may have fewer): the image cut into
/// equal bands of at least 256 KiB of scanlines (one band below that), at least one row each.
/// A function of the size alone, the same on every machine.
int png_band_rows(int width, int height);

/// The PNG of levels 1 to 6: SUB filter on every row, bands of png_band_rows rows deflated
/// independently on up to `threads` threads and joined into one zlib stream (png_bands.cpp). The
/// bytes depend on the image and the level only, never on `threads`, and are the bytes
/// PngBandStream writes for the same pixels. Holds, besides the output, each band's scanlines
/// and deflated bytes while it is compressed.
[[nodiscard]] std::string encode_png_bands(const core::Image& image, int level, int threads, std::string& bytes);

/// encode_png_bands' file made from 8-bit RGBA rows as they come, for a picture never held whole
/// (PngRowWriter's levels 1 to 6). Each full band is deflated on one of `threads` threads: the
/// caller's (always at the end, and whenever more bands wait than there are helpers) or one of
/// `threads - 1` helpers; the finished bands go to `sink` in order, in pieces of about 256 KiB,
/// one call at a time, on whichever thread finished the band that completed the order. Holds a
/// few bands (their scanlines and deflated bytes), never the file. Not thread-safe: one caller.
class PngBandStream {
public:
    /// Receives the next bytes of the file; returns "" or why they could not be written.
    using Sink = std::function<std::string(std::string_view)>;
    PngBandStream(int width, int height, int level, int threads, Sink sink);
    ~PngBandStream();  ///< stops and joins the helpers, even unfinished
    PngBandStream(const PngBandStream&) = delete;
    PngBandStream& operator=(const PngBandStream&) = delete;
    /// Appends `rows` rows of width × 4 bytes (the caller checks the count). False once anything
    /// failed (error() says what).
    bool add_rows(const std::uint8_t* rgba8, int rows);
    /// Waits for every band, then hands over the file's end. False on failure. Every row must
    /// have come.
    bool finish();
    /// Stops and joins the helpers now: once it returns, the sink is not called again.
    void stop();
    /// The failure: "cannot encode PNG: ..." (zlib), or the sink's message as it gave it.
    [[nodiscard]] std::string error() const;
    /// Whether the failure came from zlib (the sink's messages name their file themselves).
    [[nodiscard]] bool encoder_failed() const;
    /// The file's bytes so far: handed to the sink, and those still held for it.
    [[nodiscard]] std::size_t encoded_bytes() const;
    [[nodiscard]] std::size_t held_bytes() const;

private:
    struct Shared;
    std::unique_ptr<Shared> shared_;
};

bool is_exr(std::string_view bytes);

/// Decodes a whole OpenEXR file held in memory (part 0, scanline or tiled): half and float as
/// stored (as floats), the data window's size, R G B A (or Y, Y A) expanded to RGBA. Refuses
/// (`too_large`) a data window of more than `max_pixels` pixels and (`corrupt`) one that overflows
/// or whose samples cannot fit the file at any compression ratio OpenEXR's lossless codecs reach.
[[nodiscard]] DecodeResult decode_exr(std::string_view bytes, std::uint64_t max_pixels, DecodedImage& out);

/// Encodes RGBA (half or float) and, when `extra` is not null, one more float channel named
/// `extra_name`, ZIP-compressed, into `bytes`. Returns an empty string on success, else the error.
[[nodiscard]] std::string encode_exr(const core::Image& image, bool half, const float* extra, const std::string& extra_name,
                                     std::string& bytes);

/// GL's float → 8-bit conversion: clamp to [0, 1], then round(v * 255), the product rounded to
/// float and halves away from zero: raster's Framebuffer::to_rgba8 to the bit (checked for every
/// float), so a PNG streamed from the renderer's 8-bit rows and one encoded from its float colours
/// are the same file. (Adding 0.5 before truncating would round 0x1.0101p-9 · 255 up to 1: the sum
/// is rounded to float.) NaN becomes 0.
inline std::uint8_t to_unorm8(float v) {
    if (!(v > 0.0f)) return 0;
    if (v >= 1.0f) return 255;
    const float x = v * 255.0f;
    const int whole = static_cast<int>(x);
    // x - whole is exact (whole ≤ x < whole + 1, both floats).
    return static_cast<std::uint8_t>(whole + (x - static_cast<float>(whole) >= 0.5f ? 1 : 0));
}

}  // namespace mmm::imageio::detail

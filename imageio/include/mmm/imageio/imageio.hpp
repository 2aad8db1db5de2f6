#pragma once
// Image file I/O. PNG (libpng), OpenEXR (OpenEXR) and Softimage PIC (mmm's own decoder, see
// src/softimage_pic.hpp) are built in; every other format goes through OpenImageIO in the
// optional mmm_oiio module, loaded only when such a file is read or written (imageio/README.md).
//
// Conventions (OpenGL 1.x semantics): 8-bit values become v / 255 exactly as stored (16-bit:
// v / 65535), with no colour-space conversion and alpha never premultiplied; float formats (EXR)
// are kept as stored. Row 0 of `Image` is the *top* row of the picture (bottom-up TGA and BMP are
// turned around, PIC stores the top row first; JPEG EXIF orientation is not applied); OBJ's
// v = 0 is the bottom row, so the sampler flips v. Channels are expanded to RGBA (grey → RGB,
// alpha 1 when absent). Images over Limits::k_default_texture_pixels (limits.hpp) are refused (`too_large`).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/image.hpp"
#include "mmm/core/limits.hpp"
#include "mmm/core/output.hpp"

namespace mmm::imageio {

struct ImageResult {
    core::Image image;
    /// From read_texture / decode_texture, an 8-bit PNG's RGBA bytes (4 a pixel, top row first),
    /// with image.rgba empty (image.width and image.height set): the bytes v of the values v / 255
    /// read_image gives. Empty otherwise.
    std::vector<std::uint8_t> rgba8;
    std::vector<core::Diagnostic> diagnostics;
    int channels = 0;    ///< channels the file stores (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA), before expansion
    std::string format;  ///< the decoder's name: "png", "openexr", "softimage", or OpenImageIO's ("targa", "bmp", "jpeg", ...)
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// Reads PNG, OpenEXR and Softimage PIC itself, and any other format OpenImageIO reads (JPEG, TGA,
/// BMP, TIFF, HDR, GIF, ...) through the mmm_oiio module. A file is taken as PIC by its magic
/// number, whatever its extension; otherwise the extension alone picks the reader, and no other
/// reader is tried: a .png or .exr whose bytes are not that format is `wrong_format`, a format
/// whose module is not installed `format_unavailable`. The formats and encodings proven value for
/// value are listed in imageio/README.md.
/// `limits.max_texture_pixels` bounds width x height (checked from the header, before any pixel
/// is allocated; over it: `too_large`).
[[nodiscard]] ImageResult read_image(const std::filesystem::path& path, const core::Limits& limits = {});

/// Decodes an image held in memory (a glTF image's embedded bytes) with read_image's decoders,
/// values and limits: PNG, OpenEXR and (through the OpenImageIO module) JPEG, told apart by their
/// signatures, the formats a glTF file may embed. Anything else is `format_unavailable`. `name`
/// is used in diagnostics.
[[nodiscard]] ImageResult decode_image(std::string_view bytes, const std::string& name, const core::Limits& limits = {});

/// read_image and decode_image for a texture, which keeps 8-bit values as they are
/// (raster::Texture::rgba8): an 8-bit PNG comes back as its bytes in ImageResult::rgba8, never as
/// floats, so reading it touches 4 bytes a texel instead of 16 (and 20 at the peak). Every other
/// file comes back as read_image reads it.
[[nodiscard]] ImageResult read_texture(const std::filesystem::path& path, const core::Limits& limits = {});
[[nodiscard]] ImageResult decode_texture(std::string_view bytes, const std::string& name, const core::Limits& limits = {});

struct WriteImageOptions {
    /// uint8 for PNG/JPEG/...; EXR defaults to half when left at uint8 (see write_image).
    core::PixelType pixel_type = core::PixelType::uint8;
    /// Extra single channel written after RGBA (e.g. depth as "Z" in EXR, always float32 there);
    /// empty = none.
    std::vector<float> extra_channel;
    std::string extra_channel_name = "Z";
    /// PNG only: zlib's level 0 (store) .. 9 (smallest), or -1 for the default, a fast level
    /// (imageio/README.md, "PNG output"). The decoded pixels are the same at every level.
    int png_compression = -1;
    /// How the file reaches its target (see output.hpp).
    core::OutputOptions output;
};

/// Writes RGBA float pixels (top row first). The extension picks the format: PNG is 8-bit RGBA
/// (the extra channel is not kept), EXR is ZIP-compressed half or float with the extra channel in
/// float, others go through the mmm_oiio module. For 8-bit formats each value is clamped to 0..1
/// and rounded as round(v * 255) (GL's conversion, §2.14.9). The file is encoded in memory and
/// written by write_file_atomically(path, bytes, options.output): a failed write leaves nothing.
/// Returns an empty string on success, else the error message.
[[nodiscard]] std::string write_image(const std::filesystem::path& path, const core::Image& image,
                                      const WriteImageOptions& options = {});

/// An 8-bit RGBA PNG made row by row, for a picture that is never held whole (a render streamed
/// band by band, raster::render_bands). At the banded levels (1 to 6, the default among them)
/// the rows are SUB-filtered into bands of a size fixed by the image's size, and each full band is
/// deflated on one of `threads` threads (the caller's or a helper the writer starts) while the
/// caller goes on; at 0 and 7 to 9 each row is deflated at once by libpng. The compressed bytes go
/// straight into the temporary file of a core::AtomicFile, a few hundred KiB at a time, in order,
/// so the writer holds a few bands, zlib's states and that much of the file, never the file.
/// finish() renames the temporary over `path`: a failed or unfinished picture leaves the target
/// as it was (and no temporary). The bytes are write_image's for the same pixels and
/// png_compression, whatever `threads` and however the rows are cut into add_rows calls.
class PngRowWriter {
public:
    /// `png_compression`: WriteImageOptions::png_compression's 0..9, or -1 for the default.
    /// `threads`: how many threads may deflate bands, the caller's included; 0 = the cores (at
    /// most 4). A target write_file_atomically would refuse is an error() at once.
    PngRowWriter(const std::filesystem::path& path, int width, int height, int png_compression = -1,
                 const core::OutputOptions& options = {}, int threads = 0);
    ~PngRowWriter();
    PngRowWriter(const PngRowWriter&) = delete;
    PngRowWriter& operator=(const PngRowWriter&) = delete;

    /// Appends `rows` rows of width × 4 bytes (RGBA), top row first. False once anything failed
    /// (error() says what); the later calls do nothing.
    bool add_rows(const std::uint8_t* rgba8, int rows);
    /// Ends the file (every row must have come) and puts it at the path. "" on success, else the
    /// error message.
    [[nodiscard]] std::string finish();
    [[nodiscard]] const std::string& error() const;
    /// The compressed bytes so far, written to the file or still held.
    [[nodiscard]] std::size_t encoded_bytes() const;
    /// The compressed bytes held in memory for the file, not yet written to it (at most a few
    /// hundred KiB; the bands being deflated are not counted).
    [[nodiscard]] std::size_t held_bytes() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

/// 8-bit RGBA pixels (4 bytes a pixel, top row first: what raster::Framebuffer::to_rgba8 gives)
/// as an Image of the values v / 255, the values read_image gives for the PNG of those pixels.
/// An empty Image (0 x 0) when `rgba` does not hold width x height x 4 bytes.
[[nodiscard]] core::Image image_from_rgba8(int width, int height, std::span<const std::uint8_t> rgba);

/// Writes 8-bit RGBA pixels (as image_from_rgba8 takes them) to `path` with write_image: an 8-bit
/// format gets the very bytes back, e.g. a framebuffer as `mmm render` writes it:
///   write_rgba8("out.png", fb.width, fb.height, fb.to_rgba8());
/// Returns an empty string on success, else the error message (also for a wrong pixel count).
[[nodiscard]] std::string write_rgba8(const std::filesystem::path& path, int width, int height,
                                      std::span<const std::uint8_t> rgba, const WriteImageOptions& options = {});

}  // namespace mmm::imageio

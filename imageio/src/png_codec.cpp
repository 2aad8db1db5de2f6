// PNG through libpng, from and to memory (codecs.hpp gives the contract).
//
// libpng reports errors by longjmp. Each function that calls setjmp below holds no C++ object
// that is constructed after the setjmp, and the callbacks libpng calls hold none while they call
// png_error, so the jump never skips a destructor. Buffers are made between the phases.
#include <png.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <vector>

#include "codecs.hpp"

namespace mmm::imageio::detail {

namespace {

/// What libpng's callbacks share: the input or the output, and the last error's text.
struct PngContext {
    std::string_view input;
    std::size_t position = 0;
    std::string* output = nullptr;
    char message[200] = "";
};

void on_error(png_structp png, png_const_charp text) {
    auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
    std::snprintf(context->message, sizeof context->message, "%s", text);
    png_longjmp(png, 1);
}

/// Warnings are about ancillary chunks (a bad CRC, an odd iCCP profile), which mmm does not use.
void on_warning(png_structp, png_const_charp) {}

void on_read(png_structp png, png_bytep data, std::size_t size) {
    auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
    if (size > context->input.size() - context->position) png_error(png, "the file is truncated");
    std::memcpy(data, context->input.data() + context->position, size);
    context->position += size;
}

void on_write(png_structp png, png_bytep data, std::size_t size) {
    auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
    context->output->append(reinterpret_cast<const char*>(data), size);
}

void on_flush(png_structp) {}

/// libpng's read state, destroyed on every path.
struct PngReader {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngReader() { png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr); }
};

struct PngHeader {
    png_uint_32 width = 0, height = 0;
    int bit_depth = 0, color_type = 0, interlace = 0;
    int file_bit_depth = 0;  ///< before the transforms
    int file_channels = 0;   ///< before the transforms
    int channels = 0;       ///< after them: 1..4
    int passes = 1;
    std::size_t rowbytes = 0;
};

/// Reads up to the first IDAT and sets the transforms. False with `context.message` on error.
bool read_header(PngReader& r, PngContext& context, PngHeader& h) {
    if (setjmp(png_jmpbuf(r.png))) return false;
    png_set_read_fn(r.png, &context, on_read);
    // Dimensions are checked against mmm's pixel limit instead of libpng's 1e6-per-side default.
    png_set_user_limits(r.png, 0x7fffffff, 0x7fffffff);
    png_read_info(r.png, r.info);
    png_get_IHDR(r.png, r.info, &h.width, &h.height, &h.bit_depth, &h.color_type, &h.interlace, nullptr, nullptr);
    h.file_bit_depth = h.bit_depth;
    h.file_channels = png_get_channels(r.png, r.info);
    // The same expansions as OpenImageIO's PNG reader: values, never colour, change.
    if (h.color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(r.png);
    if (h.color_type == PNG_COLOR_TYPE_GRAY && h.bit_depth < 8) png_set_expand_gray_1_2_4_to_8(r.png);
    if (png_get_valid(r.png, r.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(r.png);
    h.passes = png_set_interlace_handling(r.png);
    png_read_update_info(r.png, r.info);
    h.channels = png_get_channels(r.png, r.info);
    h.bit_depth = png_get_bit_depth(r.png, r.info);
    h.rowbytes = png_get_rowbytes(r.png, r.info);
    return true;
}

/// The `c` (1..4) values of one pixel as RGBA at `d`: grey into all three colours, `opaque` as
/// the alpha of a file without one.
template <class T>
void put_rgba(const T* v, std::size_t c, T opaque, T* d) {
    if (c <= 2) {
        d[0] = d[1] = d[2] = v[0];
        d[3] = c == 2 ? v[1] : opaque;
    } else {
        d[0] = v[0], d[1] = v[1], d[2] = v[2];
        d[3] = c == 4 ? v[3] : opaque;
    }
}

/// One decoded row (8 or 16 bits, big-endian, 1..4 channels) → RGBA floats appended to `rgba`.
void append_row(const png_byte* row, const PngHeader& h, std::vector<float>& rgba) {
    const std::size_t start = rgba.size();
    rgba.resize(start + std::size_t(h.width) * 4);
    float* d = rgba.data() + start;
    const auto c = static_cast<std::size_t>(h.channels);
    float v[4] = {0, 0, 0, 1};
    for (std::size_t x = 0; x < h.width; ++x, d += 4) {
        for (std::size_t i = 0; i < c; ++i) {
            v[i] = h.bit_depth == 16 ? float((row[(x * c + i) * 2] << 8) | row[(x * c + i) * 2 + 1]) / 65535.0f
                                     : float(row[x * c + i]) / 255.0f;
        }
        put_rgba(v, c, 1.0f, d);
    }
}

/// One decoded 8-bit row (1..4 channels) → RGBA bytes appended to `rgba8`: the bytes v of
/// append_row's v / 255.
void append_row8(const png_byte* row, const PngHeader& h, std::vector<std::uint8_t>& rgba8) {
    const std::size_t start = rgba8.size();
    rgba8.resize(start + std::size_t(h.width) * 4);
    std::uint8_t* d = rgba8.data() + start;
    const auto c = static_cast<std::size_t>(h.channels);
    for (std::size_t x = 0; x < h.width; ++x, d += 4) put_rgba<std::uint8_t>(row + x * c, c, 255, d);
}

/// Where decoded rows go: RGBA floats, or with `rgba8` non-null the 8-bit image's RGBA bytes.
struct RowSink {
    std::vector<float>* rgba = nullptr;
    std::vector<std::uint8_t>* rgba8 = nullptr;
    void add(const png_byte* row, const PngHeader& h) const {
        if (rgba8 != nullptr) return append_row8(row, h, *rgba8);
        append_row(row, h, *rgba);
    }
};

/// Non-interlaced: decodes row by row into `row`, converting each. Interlaced: every pass over
/// `rows` (the whole 8/16-bit image, which Adam7 needs), converted at the end by the caller.
bool read_pixels(PngReader& r, const PngHeader& h, png_byte* row, png_byte* rows, const RowSink& sink) {
    if (setjmp(png_jmpbuf(r.png))) return false;
    if (h.passes == 1) {
        for (png_uint_32 y = 0; y < h.height; ++y) {
            png_read_row(r.png, row, nullptr);
            sink.add(row, h);
        }
    } else {
        for (int pass = 0; pass < h.passes; ++pass)
            for (png_uint_32 y = 0; y < h.height; ++y) png_read_row(r.png, rows + std::size_t(y) * h.rowbytes, nullptr);
    }
    png_read_end(r.png, nullptr);
    return true;
}

DecodeResult corrupt(const char* what) { return {DecodeStatus::corrupt, what}; }

}  // namespace

bool is_png(std::string_view bytes) { return bytes.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0; }

namespace {

std::uint32_t big_endian_u32(std::string_view bytes, std::size_t at) {
    const auto b = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + k])); };
    return b(0) << 24 | b(1) << 16 | b(2) << 8 | b(3);
}

/// Samples per pixel of a PNG colour type (0 for a type PNG does not define).
std::uint64_t png_channels(unsigned color_type) {
    switch (color_type) {
        case 0: case 3: return 1;
        case 2: return 3;
        case 4: return 2;
        case 6: return 4;
        default: return 0;
    }
}

}  // namespace

DecodeResult check_png_head(std::string_view head, std::uint64_t file_bytes, std::uint64_t max_pixels) {
    if (head.size() < 16) return {};  // libpng names what is missing
    for (std::size_t k = 12; k < 16; ++k) {
        const char c = head[k];
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'))) return corrupt("cannot decode PNG: invalid chunk type");
    }
    if (head.substr(12, 4) != "IHDR")
        return {DecodeStatus::corrupt, "cannot decode PNG: the first chunk is " + std::string(head.substr(12, 4)) +
                                           ", not IHDR"};
    if (head.size() < 26) return {};
    const std::uint64_t width = big_endian_u32(head, 16), height = big_endian_u32(head, 20);
    // libpng would allocate its row buffers from these before mmm sees them: checked first.
    if (width * height > max_pixels)
        return {DecodeStatus::too_large, "image too large: " + std::to_string(width) + " x " + std::to_string(height) + " pixels"};
    const std::uint64_t bits = static_cast<unsigned char>(head[24]);
    const std::uint64_t channels = png_channels(static_cast<unsigned char>(head[25]));
    if (channels == 0 || bits == 0 || bits > 16) return {};  // libpng's IHDR check names it
    const std::uint64_t rows = ((width * channels * bits + 7) / 8 + 1) * height;
    const std::uint64_t most = 2 * rows + core::Limits::k_png_extra_bytes;
    if (file_bytes > most)
        return {DecodeStatus::corrupt, "cannot decode PNG: a file of " + std::to_string(file_bytes) +
                                           " bytes is more than its " + std::to_string(width) + " x " +
                                           std::to_string(height) + " pixels can fill (at most " +
                                           std::to_string(most) + " bytes)"};
    return {};
}

namespace {

DecodeResult decode_png_into(std::string_view bytes, std::uint64_t max_pixels, bool keep_8bit, DecodedImage& out) {
    out = {};
    if (!is_png(bytes)) return corrupt("not a PNG file");
    if (DecodeResult head = check_png_head(bytes.substr(0, 33), bytes.size(), max_pixels);
        head.status != DecodeStatus::ok)
        return head;
    PngContext context;
    context.input = bytes;
    PngReader r;
    r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &context, on_error, on_warning);
    if (r.png == nullptr) return corrupt("cannot start libpng");
    r.info = png_create_info_struct(r.png);
    if (r.info == nullptr) return corrupt("cannot start libpng");
    PngHeader h;
    if (!read_header(r, context, h)) return {DecodeStatus::corrupt, std::string("cannot decode PNG: ") + context.message};
    const std::uint64_t pixels = std::uint64_t(h.width) * h.height;
    if (pixels > max_pixels)
        return {DecodeStatus::too_large, "image too large: " + std::to_string(h.width) + " x " + std::to_string(h.height) + " pixels"};
    // Every row's filter byte and packed samples come out of the IDAT data, which is inside the file.
    const std::uint64_t file_rowbytes = (std::uint64_t(h.width) * h.file_channels * h.file_bit_depth + 7) / 8;
    const std::uint64_t raw = (file_rowbytes + 1) * h.height;
    if (raw > k_max_deflate_ratio * bytes.size())
        return {DecodeStatus::corrupt, "cannot decode PNG: the header's " + std::to_string(h.width) + " x " +
                                           std::to_string(h.height) + " pixels cannot come from a file of " +
                                           std::to_string(bytes.size()) + " bytes (truncated or corrupt)"};
    std::vector<png_byte> row;
    std::vector<png_byte> rows;
    const RowSink sink{&out.image.rgba, keep_8bit && h.bit_depth == 8 ? &out.rgba8 : nullptr};
    try {
        row.resize(h.passes == 1 ? h.rowbytes : 0);
        rows.resize(h.passes == 1 ? 0 : h.rowbytes * h.height);
        // Reserved, touched as rows arrive.
        if (sink.rgba8 != nullptr) out.rgba8.reserve(static_cast<std::size_t>(pixels) * 4);
        else out.image.rgba.reserve(static_cast<std::size_t>(pixels) * 4);
    } catch (const std::bad_alloc&) {
        return {DecodeStatus::too_large, "cannot allocate " + std::to_string(pixels) + " pixels"};
    }
    if (!read_pixels(r, h, row.data(), rows.data(), sink)) {
        out = {};
        return {DecodeStatus::corrupt, std::string("cannot decode PNG: ") + context.message};
    }
    if (h.passes > 1)
        for (std::size_t y = 0; y < h.height; ++y) sink.add(rows.data() + y * h.rowbytes, h);
    out.image.width = static_cast<int>(h.width);
    out.image.height = static_cast<int>(h.height);
    out.channels = h.channels;
    return {};
}

}  // namespace

DecodeResult decode_png(std::string_view bytes, std::uint64_t max_pixels, DecodedImage& out) {
    return decode_png_into(bytes, max_pixels, false, out);
}

DecodeResult decode_png_8bit(std::string_view bytes, std::uint64_t max_pixels, DecodedImage& out) {
    return decode_png_into(bytes, max_pixels, true, out);
}

namespace {

struct PngWriter {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngWriter() { png_destroy_write_struct(&png, info != nullptr ? &info : nullptr); }
};

/// The header and the settings every 8-bit RGBA PNG of mmm is written with.
bool start_rgba8(PngWriter& w, PngContext& context, int width, int height, int level) {
    if (setjmp(png_jmpbuf(w.png))) return false;
    png_set_write_fn(w.png, &context, on_write, on_flush);
    png_set_IHDR(w.png, w.info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(w.png, level);
    // Fast levels use one cheap filter (SUB) for every row; libpng's default tries all five per
    // row, which only pays at the slow, small levels (imageio/README.md, "PNG output").
    png_set_filter(w.png, PNG_FILTER_TYPE_BASE, level == 0 ? PNG_FILTER_NONE : level < 7 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
    png_write_info(w.png, w.info);
    return true;
}

/// `count` rows of `row_bytes` bytes each, top first.
bool put_rows(PngWriter& w, const std::uint8_t* rows, int count, std::size_t row_bytes) {
    if (setjmp(png_jmpbuf(w.png))) return false;
    for (int y = 0; y < count; ++y) png_write_row(w.png, rows + std::size_t(y) * row_bytes);
    return true;
}

bool end_png(PngWriter& w) {
    if (setjmp(png_jmpbuf(w.png))) return false;
    png_write_end(w.png, nullptr);
    return true;
}

bool write_rows(PngWriter& w, PngContext& context, const core::Image& image, int level, png_byte* row) {
    if (!start_rgba8(w, context, image.width, image.height, level)) return false;
    const std::size_t values = std::size_t(image.width) * 4;
    for (int y = 0; y < image.height; ++y) {
        const float* src = image.rgba.data() + std::size_t(y) * values;
        for (std::size_t i = 0; i < values; ++i) row[i] = to_unorm8(src[i]);
        if (!put_rows(w, row, 1, values)) return false;
    }
    return end_png(w);
}

}  // namespace

std::string encode_png(const core::Image& image, int level, std::string& bytes) {
    const int chosen = level < 0 ? k_default_png_level : level;
    if (png_level_is_banded(chosen)) return encode_png_bands(image, chosen, png_threads(), bytes);
    return encode_png_libpng(image, chosen, bytes);
}

std::string encode_png_libpng(const core::Image& image, int level, std::string& bytes) {
    bytes.clear();
    PngContext context;
    context.output = &bytes;
    PngWriter w;
    w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, on_error, on_warning);
    if (w.png == nullptr) return "cannot start libpng";
    w.info = png_create_info_struct(w.png);
    if (w.info == nullptr) return "cannot start libpng";
    std::vector<png_byte> row(std::size_t(image.width) * 4);
    if (!write_rows(w, context, image, level < 0 ? k_default_png_level : level, row.data())) {
        bytes.clear();
        return std::string("cannot encode PNG: ") + context.message;
    }
    return {};
}

}  // namespace mmm::imageio::detail

namespace mmm::imageio {

namespace {
/// The compressed bytes held before they go to the file: few write(2) calls, little memory.
constexpr std::size_t k_flush_bytes = std::size_t{256} << 10;
}  // namespace

// Levels 1 to 6 go through detail::PngBandStream (bands deflated on `threads` threads, the bytes
// encode_png writes); 0 and 7 to 9 through libpng row by row (png_write_row), as encode_png does.
struct PngRowWriter::State {
    core::AtomicFile file;
    std::string error;
    std::filesystem::path path;
    int width = 0;
    int height = 0;
    int rows = 0;  ///< added so far
    std::unique_ptr<detail::PngBandStream> bands;
    // libpng's levels:
    detail::PngContext context;
    detail::PngWriter w;
    std::string bytes;  ///< encoded, not yet written to the file
    std::size_t written = 0;

    /// An encoder's error, named as write_image's are: "cannot write PATH: cannot encode PNG: ...".
    /// No temporary outlives a failed picture; the band helpers are stopped first, so none is
    /// writing to it.
    bool fail(const std::string& what) { return fail_as("cannot write " + path.string() + ": " + what); }
    bool fail_as(std::string message) {
        if (bands) bands->stop();
        error = std::move(message);
        file.abandon();
        return false;
    }
    bool fail_encoding() { return fail(std::string("cannot encode PNG: ") + context.message); }
    /// The band stream's failure: zlib's is named as an encoder's, the file's as the file gave it.
    bool fail_bands() { return bands->encoder_failed() ? fail(bands->error()) : fail_as(bands->error()); }

    /// Hands the held bytes to the file (outside libpng's calls: no longjmp over this).
    bool flush() {
        if (bytes.empty()) return true;
        if (std::string failed = file.write(bytes); !failed.empty()) return fail_as(std::move(failed));
        written += bytes.size();
        bytes.clear();
        return true;
    }
};

PngRowWriter::PngRowWriter(const std::filesystem::path& path, int width, int height, int png_compression,
                           const core::OutputOptions& options, int threads)
    : state_(std::make_unique<State>()) {
    State& s = *state_;
    s.width = width;
    s.height = height;
    s.path = path;
    s.context.output = &s.bytes;
    if (std::string refused = s.file.open(path, options); !refused.empty()) {
        s.error = std::move(refused);
        return;
    }
    const int level = png_compression < 0 ? detail::k_default_png_level : png_compression;
    if (detail::png_level_is_banded(level)) {
        // The sink runs on whichever thread hands the next bands over, one at a time; nothing
        // else touches the file until the stream has stopped.
        s.bands = std::make_unique<detail::PngBandStream>(width, height, level, threads > 0 ? threads : detail::png_threads(),
                                                          [&file = s.file](std::string_view bytes) { return file.write(bytes); });
        return;
    }
    s.w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s.context, detail::on_error, detail::on_warning);
    if (s.w.png != nullptr) s.w.info = png_create_info_struct(s.w.png);
    if (s.w.png == nullptr || s.w.info == nullptr) {
        s.fail("cannot start libpng");
        return;
    }
    if (!detail::start_rgba8(s.w, s.context, width, height, level)) s.fail_encoding();
}

PngRowWriter::~PngRowWriter() = default;

bool PngRowWriter::add_rows(const std::uint8_t* rgba8, int rows) {
    State& s = *state_;
    if (!s.error.empty()) return false;
    if (rows > s.height - s.rows) return s.fail("cannot encode PNG: more rows than the image has");
    if (s.bands) {
        if (!s.bands->add_rows(rgba8, rows)) return s.fail_bands();
        s.rows += rows;
        return true;
    }
    if (!detail::put_rows(s.w, rgba8, rows, std::size_t(s.width) * 4)) return s.fail_encoding();
    s.rows += rows;
    return s.bytes.size() < k_flush_bytes || s.flush();
}

std::string PngRowWriter::finish() {
    State& s = *state_;
    if (s.error.empty() && s.rows != s.height) s.fail("cannot encode PNG: the picture is unfinished");
    if (s.error.empty() && s.bands) {
        if (!s.bands->finish()) s.fail_bands();
    } else if (s.error.empty()) {
        if (!detail::end_png(s.w)) s.fail_encoding();
        else s.flush();
    }
    if (s.error.empty()) {
        if (std::string failed = s.file.commit(); !failed.empty()) s.error = std::move(failed);
    }
    return s.error;
}

const std::string& PngRowWriter::error() const { return state_->error; }

std::size_t PngRowWriter::encoded_bytes() const {
    return state_->bands ? state_->bands->encoded_bytes() : state_->written + state_->bytes.size();
}

std::size_t PngRowWriter::held_bytes() const { return state_->bands ? state_->bands->held_bytes() : state_->bytes.size(); }

}  // namespace mmm::imageio

// Image file I/O: the extension picks the codec. PNG (libpng), OpenEXR (OpenEXR), Softimage
// PIC and PCX (mmm's own) are decoded here; every other format goes through the mmm_oiio module, which
// is loaded only when such a file is met (oiio_module.hpp). Every write is encoded in memory and
// handed to write_file_atomically.
#include <algorithm>
#include <cstdint>
#include <fstream>

#include "codecs.hpp"
#include "expand_rgba.hpp"
#include "mmm/core/file_io.hpp"
#include "mmm/imageio/imageio.hpp"
#include "oiio_module.hpp"
#include "pcx.hpp"
#include "softimage_pic.hpp"

namespace mmm::imageio {

namespace {

/// The largest file read whole for a limit of `max_pixels` pixels (Limits::max_texture_pixels:
/// the header of a corrupt file must not decide how much memory we take): that many pixels of
/// 16-bit RGBA stored uncompressed, plus room for the headers, filter bytes and deflate's block
/// framing.
std::uint64_t max_file_bytes(std::uint64_t max_pixels) {
    return max_pixels * 9 + (std::uint64_t{1} << 24);
}

ImageResult failure(core::DiagCode code, const std::filesystem::path& path, std::string message) {
    ImageResult result;
    result.diagnostics.push_back(core::Diagnostic{core::Severity::error, code, core::SourceLoc{path.string(), 0, 0}, std::move(message)});
    return result;
}

/// The first `bytes` bytes of the file (fewer if it is shorter), to check the magic number (and
/// a PNG's first chunk) before reading the rest: a file that is not what its name says is refused
/// without reading it.
std::string file_head(const std::filesystem::path& path, std::size_t bytes = 8) {
    std::ifstream in(path, std::ios::binary);
    std::string head(bytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(bytes));
    head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    return head;
}

std::string lowercase_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return ext;
}

/// "TGA" for ".tga": how messages name a format.
std::string format_label(const std::string& ext) {
    std::string label = ext.substr(1);
    for (char& c : label) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
    return label;
}

/// Softimage PIC through mmm's own decoder (softimage_pic.hpp says why not OpenImageIO's).
/// Samples become floats by the same rule as every other 8/16-bit format: v / 255, v / 65535.
ImageResult read_softimage_pic(const std::filesystem::path& path, std::uint64_t max_pixels) {
    // The largest possible PIC: max_pixels pixels, 4 channels of 16 bits, uncompressed, plus headers.
    const std::uint64_t max_bytes = max_pixels * 8 + 4096;
    std::string bytes;
    std::string message;
    const core::ReadStatus status = core::read_whole_file(path, max_bytes, bytes, message);
    if (status == core::ReadStatus::too_large) return failure(core::DiagCode::too_large, path, message);
    if (status != core::ReadStatus::ok) return failure(core::DiagCode::file_unreadable, path, message);
    detail::PicImage pic;
    const detail::PicResult decoded = detail::decode_softimage_pic(bytes, max_pixels, pic);
    if (decoded.status == detail::PicStatus::too_large) return failure(core::DiagCode::too_large, path, decoded.message);
    if (decoded.status != detail::PicStatus::ok)
        return failure(core::DiagCode::image_unreadable, path, "cannot decode Softimage PIC: " + decoded.message);
    const float max = pic.bits == 8 ? 255.0f : 65535.0f;
    std::vector<float> values(pic.samples.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(pic.samples[i]) / max;
    ImageResult result;
    result.image.width = pic.width;
    result.image.height = pic.height;
    result.channels = pic.channels;
    result.format = "softimage";
    const std::size_t pixels = std::size_t(pic.width) * std::size_t(pic.height);
    result.image.rgba.resize(pixels * 4);
    detail::expand_to_rgba(values.data(), static_cast<std::size_t>(pic.channels), pixels, result.image.rgba.data());
    return result;
}

/// PCX (Quake II skins) through mmm's own decoder: OpenImageIO has no PCX reader. Samples are
/// v / 255, as for every 8-bit format.
ImageResult read_pcx(const std::filesystem::path& path, std::uint64_t max_pixels) {
    std::string bytes;
    std::string message;
    const core::ReadStatus status = core::read_whole_file(path, max_file_bytes(max_pixels), bytes, message);
    if (status == core::ReadStatus::too_large) return failure(core::DiagCode::too_large, path, message);
    if (status != core::ReadStatus::ok) return failure(core::DiagCode::file_unreadable, path, message);
    detail::PcxImage pcx;
    const detail::PcxResult decoded = detail::decode_pcx(bytes, max_pixels, pcx);
    if (decoded.status == detail::PcxStatus::too_large) return failure(core::DiagCode::too_large, path, decoded.message);
    if (decoded.status != detail::PcxStatus::ok)
        return failure(core::DiagCode::image_unreadable, path, "cannot decode PCX: " + decoded.message);
    std::vector<float> values(pcx.rgb.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(pcx.rgb[i]) / 255.0f;
    ImageResult result;
    result.image.width = pcx.width;
    result.image.height = pcx.height;
    result.channels = 3;
    result.format = "pcx";
    const std::size_t pixels = std::size_t(pcx.width) * std::size_t(pcx.height);
    result.image.rgba.resize(pixels * 4);
    detail::expand_to_rgba(values.data(), 3, pixels, result.image.rgba.data());
    return result;
}

using Decoder = detail::DecodeResult (*)(std::string_view, std::uint64_t, detail::DecodedImage&);

/// PNG and EXR: the whole file in memory, then the codec.
ImageResult read_with(Decoder decode, const char* format, const std::filesystem::path& path, std::uint64_t max_pixels) {
    std::string bytes;
    std::string message;
    const core::ReadStatus status = core::read_whole_file(path, max_file_bytes(max_pixels), bytes, message);
    if (status == core::ReadStatus::too_large) return failure(core::DiagCode::too_large, path, message);
    if (status != core::ReadStatus::ok) return failure(core::DiagCode::file_unreadable, path, message);
    detail::DecodedImage decoded;
    const detail::DecodeResult r = decode(bytes, max_pixels, decoded);
    if (r.status == detail::DecodeStatus::too_large) return failure(core::DiagCode::too_large, path, r.message);
    if (r.status == detail::DecodeStatus::unavailable) return failure(core::DiagCode::format_unavailable, path, r.message);
    if (r.status != detail::DecodeStatus::ok) return failure(core::DiagCode::image_unreadable, path, r.message);
    ImageResult result;
    result.image = std::move(decoded.image);
    result.rgba8 = std::move(decoded.rgba8);
    result.channels = decoded.channels;
    result.format = format;
    return result;
}

float* grow_floats(void* context, std::size_t floats) {
    try {
        auto* rgba = static_cast<std::vector<float>*>(context);
        rgba->resize(floats);
        return rgba->data();
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}

/// Every other format, through the module, with the reader the extension names.
ImageResult read_with_module(const std::filesystem::path& path, const std::string& ext, std::uint64_t max_pixels) {
    std::string why;
    const detail::OiioModule* module = detail::oiio_module(why);
    if (module == nullptr)
        return failure(core::DiagCode::format_unavailable, path,
                       "reading " + format_label(ext) + " files needs the OpenImageIO module (" + why + ")");
    // A bound per file byte as well as the pixel limit, so a header of a few bytes claiming
    // millions of pixels allocates nothing (Limits::k_module_pixels_per_byte).
    std::error_code ec;
    const std::uint64_t file_bytes = std::filesystem::file_size(path, ec);
    const std::uint64_t by_size = ec ? max_pixels : file_bytes * core::Limits::k_module_pixels_per_byte;
    const std::uint64_t bound = std::min(max_pixels, by_size);
    ImageResult result;
    char name[64] = "";
    char error[1024] = "";
    const int status = module->read(path.c_str(), ext.c_str() + 1, bound, grow_floats,
                                    &result.image.rgba, &result.image.width, &result.image.height, &result.channels,
                                    name, sizeof name, error, sizeof error);
    if (status == 2 && bound < max_pixels)
        return failure(core::DiagCode::too_large, path,
                       std::string(error) + ", more than a file of " + std::to_string(file_bytes) + " bytes can hold (" +
                           std::to_string(core::Limits::k_module_pixels_per_byte) + " pixels per byte)");
    if (status == 2) return failure(core::DiagCode::too_large, path, error);
    if (status == 3) return failure(core::DiagCode::image_unreadable, path, "no reader for " + format_label(ext) + " files: " + error);
    if (status != 0) return failure(core::DiagCode::image_unreadable, path, std::string("cannot decode: ") + error);
    result.format = name;
    return result;
}

int append_bytes(void* context, const void* bytes, std::size_t size) {
    try {
        static_cast<std::string*>(context)->append(static_cast<const char*>(bytes), size);
        return 1;
    } catch (const std::bad_alloc&) {
        return 0;
    }
}

/// Encodes through the module into `bytes`: 8-bit values converted here (GL's rounding, not
/// OpenImageIO's), floats passed as they are when there is no extra channel to interleave.
std::string encode_with_module(const std::string& ext, const core::Image& image, core::PixelType type,
                               const WriteImageOptions& options, std::string& bytes) {
    std::string why;
    const detail::OiioModule* module = detail::oiio_module(why);
    if (module == nullptr) return "writing " + format_label(ext) + " files needs the OpenImageIO module (" + why + ")";
    const bool extra = !options.extra_channel.empty();
    const std::size_t channels = extra ? 5 : 4;
    const std::size_t pixels = image.rgba.size() / 4;
    const auto value = [&](std::size_t p, std::size_t c) { return c < 4 ? image.rgba[p * 4 + c] : options.extra_channel[p]; };
    std::vector<std::uint8_t> unorm8;
    std::vector<float> interleaved;
    const void* data = image.rgba.data();
    if (type == core::PixelType::uint8) {
        unorm8.resize(pixels * channels);
        for (std::size_t p = 0; p < pixels; ++p)
            for (std::size_t c = 0; c < channels; ++c) unorm8[p * channels + c] = detail::to_unorm8(value(p, c));
        data = unorm8.data();
    } else if (extra) {
        interleaved.resize(pixels * channels);
        for (std::size_t p = 0; p < pixels; ++p)
            for (std::size_t c = 0; c < channels; ++c) interleaved[p * channels + c] = value(p, c);
        data = interleaved.data();
    }
    const int file_type = type == core::PixelType::uint8 ? 0 : type == core::PixelType::half ? 1 : 2;
    char error[1024] = "";
    const int status = module->write(ext.c_str() + 1, image.width, image.height, static_cast<int>(channels),
                                     data, type == core::PixelType::uint8, file_type, options.extra_channel_name.c_str(),
                                     append_bytes, &bytes, error, sizeof error);
    if (status == 3) return std::string("no image writer for ") + format_label(ext) + " files: " + error;
    if (status != 0) return std::string("cannot encode ") + format_label(ext) + ": " + error;
    return {};
}

/// read_image, or with `keep_8bit` read_texture.
ImageResult read_image_file(const std::filesystem::path& path, const core::Limits& limits, bool keep_8bit) {
    const std::uint64_t max_pixels = limits.max_texture_pixels;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return failure(core::DiagCode::file_unreadable, path, "no such image file");
    const std::string head = file_head(path);
    if (detail::is_softimage_pic(head)) return read_softimage_pic(path, max_pixels);
    const std::string ext = lowercase_extension(path);
    if (ext == ".png") {
        if (!detail::is_png(head)) return failure(core::DiagCode::wrong_format, path, "not a PNG file");
        const detail::DecodeResult checked = detail::check_png_head(file_head(path, 33), std::filesystem::file_size(path, ec), max_pixels);
        if (checked.status == detail::DecodeStatus::too_large) return failure(core::DiagCode::too_large, path, checked.message);
        if (checked.status == detail::DecodeStatus::unavailable)
            return failure(core::DiagCode::format_unavailable, path, checked.message);
        if (checked.status != detail::DecodeStatus::ok) return failure(core::DiagCode::image_unreadable, path, checked.message);
        return read_with(keep_8bit ? detail::decode_png_8bit : detail::decode_png, "png", path, max_pixels);
    }
    if (ext == ".exr") {
        if (!detail::is_exr(head)) return failure(core::DiagCode::wrong_format, path, "not an OpenEXR file");
        return read_with(detail::decode_exr, "openexr", path, max_pixels);
    }
    if (ext == ".pic") return failure(core::DiagCode::wrong_format, path, "not a Softimage PIC file");
    if (ext == ".pcx") {
        if (!detail::is_pcx(head)) return failure(core::DiagCode::wrong_format, path, "not a PCX file");
        return read_pcx(path, max_pixels);
    }
    if (ext.size() < 2) return failure(core::DiagCode::image_unreadable, path, "no image format: the name has no extension");
    return read_with_module(path, ext, max_pixels);
}

/// JPEG's start-of-image marker and the first byte of the next marker.
bool is_jpeg(std::string_view bytes) { return bytes.size() >= 3 && bytes.substr(0, 3) == "\xFF\xD8\xFF"; }

/// An encoded JPEG in memory, through the module (as read_with_module reads a file).
ImageResult decode_jpeg_with_module(std::string_view bytes, const std::string& name, std::uint64_t max_pixels) {
    std::string why;
    const detail::OiioModule* module = detail::oiio_module(why);
    if (module == nullptr)
        return failure(core::DiagCode::format_unavailable, name, "reading JPEG images needs the OpenImageIO module (" + why + ")");
    ImageResult result;
    char format[64] = "";
    char error[1024] = "";
    const int status = module->read_memory(bytes.data(), bytes.size(), "jpg", max_pixels, grow_floats, &result.image.rgba,
                                           &result.image.width, &result.image.height, &result.channels, format,
                                           sizeof format, error, sizeof error);
    if (status == 2) return failure(core::DiagCode::too_large, name, error);
    if (status != 0) return failure(core::DiagCode::image_unreadable, name, std::string("cannot decode: ") + error);
    result.format = format;
    return result;
}

/// decode_image, or with `keep_8bit` decode_texture.
ImageResult decode_image_bytes(std::string_view bytes, const std::string& name, const core::Limits& limits, bool keep_8bit) {
    if (is_jpeg(bytes)) return decode_jpeg_with_module(bytes, name, limits.max_texture_pixels);
    const bool png = detail::is_png(bytes);
    if (!png && !detail::is_exr(bytes))
        return failure(core::DiagCode::format_unavailable, name, "an image in memory is read as PNG, JPEG or OpenEXR only");
    detail::DecodedImage decoded;
    const detail::DecodeResult r = !png      ? detail::decode_exr(bytes, limits.max_texture_pixels, decoded)
                                   : keep_8bit ? detail::decode_png_8bit(bytes, limits.max_texture_pixels, decoded)
                                               : detail::decode_png(bytes, limits.max_texture_pixels, decoded);
    if (r.status == detail::DecodeStatus::too_large) return failure(core::DiagCode::too_large, name, r.message);
    if (r.status == detail::DecodeStatus::unavailable) return failure(core::DiagCode::format_unavailable, name, r.message);
    if (r.status != detail::DecodeStatus::ok) return failure(core::DiagCode::image_unreadable, name, r.message);
    ImageResult result;
    result.image = std::move(decoded.image);
    result.rgba8 = std::move(decoded.rgba8);
    result.channels = decoded.channels;
    result.format = png ? "png" : "openexr";
    return result;
}

}  // namespace

ImageResult read_image(const std::filesystem::path& path, const core::Limits& limits) {
    return read_image_file(path, limits, false);
}

ImageResult read_texture(const std::filesystem::path& path, const core::Limits& limits) {
    return read_image_file(path, limits, true);
}

ImageResult decode_image(std::string_view bytes, const std::string& name, const core::Limits& limits) {
    return decode_image_bytes(bytes, name, limits, false);
}

ImageResult decode_texture(std::string_view bytes, const std::string& name, const core::Limits& limits) {
    return decode_image_bytes(bytes, name, limits, true);
}

std::string write_image(const std::filesystem::path& path, const core::Image& image, const WriteImageOptions& options) {
    const auto pixels = static_cast<std::size_t>(std::max(image.width, 0)) * static_cast<std::size_t>(std::max(image.height, 0));
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != pixels * 4)
        return "image size does not match its pixel array";
    const bool extra = !options.extra_channel.empty();
    if (extra && options.extra_channel.size() != pixels) return "extra channel size does not match the image";
    if (options.png_compression < -1 || options.png_compression > 9) return "PNG compression level must be 0..9 (or -1)";
    const std::string ext = lowercase_extension(path);
    std::string bytes;
    std::string error;
    if (ext == ".png") {
        // PNG keeps 8-bit RGBA whatever the pixel type, and no extra channel (as OpenImageIO did).
        error = detail::encode_png(image, options.png_compression, bytes);
    } else if (ext == ".exr") {
        // uint8 means "the format's default", which for EXR is half.
        error = detail::encode_exr(image, options.pixel_type != core::PixelType::float32,
                                   extra ? options.extra_channel.data() : nullptr, options.extra_channel_name, bytes);
    } else if (ext.size() < 2) {
        error = "no image format: the name has no extension";
    } else {
        error = encode_with_module(ext, image, options.pixel_type, options, bytes);
    }
    if (!error.empty()) return "cannot write " + path.string() + ": " + error;
    return core::write_file_atomically(path, bytes, options.output);
}

core::Image image_from_rgba8(int width, int height, std::span<const std::uint8_t> rgba) {
    if (width <= 0 || height <= 0) return {};
    const std::size_t values = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    if (rgba.size() != values) return {};
    core::Image image{width, height, {}};
    image.rgba.reserve(values);
    // v / 255 is the value an 8-bit file stands for; the writers' round(v * 255) gives v back.
    for (const std::uint8_t v : rgba) image.rgba.push_back(static_cast<float>(v) / 255.0f);
    return image;
}

std::string write_rgba8(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba,
                        const WriteImageOptions& options) {
    const core::Image image = image_from_rgba8(width, height, rgba);
    if (image.rgba.empty()) return "cannot write " + path.string() + ": the pixels are not width x height x 4 bytes";
    return write_image(path, image, options);
}

}  // namespace mmm::imageio

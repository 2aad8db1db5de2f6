// Image file I/O through OpenImageIO: the only file in mmm that includes it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>

#include <OpenImageIO/imageio.h>

#include "file_io.hpp"
#include "mmm/loaders/image.hpp"
#include "softimage_pic.hpp"

namespace mmm::loaders {

namespace {

namespace OIIO = OIIO_NAMESPACE;

/// Textures larger than this many pixels are refused instead of allocated (limits.hpp). The
/// header of a corrupt file must not decide how much memory we take.
constexpr std::uint64_t k_max_pixels = Limits::k_default_texture_pixels;

ImageResult failure(DiagCode code, const std::filesystem::path& path, std::string message) {
    ImageResult result;
    result.diagnostics.push_back(Diagnostic{Severity::error, code, SourceLoc{path.string(), 0, 0}, std::move(message)});
    return result;
}

/// Reads all channels as `T` and maps them to floats with `scale`: v * (1 / max) is *not* used,
/// v / max is (one correctly rounded division, so 255 → exactly 1 and 128 → 128/255).
template <typename T>
bool read_scaled(OIIO::ImageInput& in, int channels, float max, std::vector<float>& out) {
    std::vector<T> raw(out.size());
    if (!in.read_image(0, 0, 0, channels, OIIO::TypeDesc(OIIO::BaseTypeFromC<T>::value), raw.data())) return false;
    for (std::size_t i = 0; i < raw.size(); ++i) out[i] = static_cast<float>(raw[i]) / max;
    return true;
}

/// grey → (g, g, g, 1), grey+alpha → (g, g, g, a), RGB → (r, g, b, 1), more → the first four.
void expand_to_rgba(const std::vector<float>& in, int channels, std::size_t pixels, std::vector<float>& rgba) {
    rgba.resize(pixels * 4);
    const auto c = static_cast<std::size_t>(channels);
    for (std::size_t p = 0; p < pixels; ++p) {
        const float* s = &in[p * c];
        float* d = &rgba[p * 4];
        if (c <= 2) {
            d[0] = d[1] = d[2] = s[0];
            d[3] = c == 2 ? s[1] : 1.0f;
        } else {
            d[0] = s[0], d[1] = s[1], d[2] = s[2];
            d[3] = c >= 4 ? s[3] : 1.0f;
        }
    }
}

/// GL's float → 8-bit conversion: clamp to [0, 1], then round(v * 255). NaN becomes 0.
std::uint8_t to_unorm8(float v) {
    const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
    return static_cast<std::uint8_t>(std::floor(clamped * 255.0f + 0.5f));
}

/// The first four bytes of the file (fewer if it is shorter), to pick the decoder.
std::string file_head(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string head(4, '\0');
    in.read(head.data(), 4);
    head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    return head;
}

/// Softimage PIC through mmm's own decoder (softimage_pic.hpp says why not OpenImageIO's).
/// Samples become floats by the same rule as every other 8/16-bit format: v / 255, v / 65535.
ImageResult read_softimage_pic(const std::filesystem::path& path) {
    // The largest possible PIC: k_max_pixels pixels, 4 channels of 16 bits, uncompressed, plus headers.
    constexpr std::uint64_t max_bytes = k_max_pixels * 8 + 4096;
    std::string bytes;
    std::string message;
    const detail::ReadStatus status = detail::read_whole_file(path, max_bytes, bytes, message);
    if (status == detail::ReadStatus::too_large) return failure(DiagCode::too_large, path, message);
    if (status != detail::ReadStatus::ok) return failure(DiagCode::file_unreadable, path, message);
    detail::PicImage pic;
    const detail::PicResult decoded = detail::decode_softimage_pic(bytes, k_max_pixels, pic);
    if (decoded.status == detail::PicStatus::too_large) return failure(DiagCode::too_large, path, decoded.message);
    if (decoded.status != detail::PicStatus::ok)
        return failure(DiagCode::image_unreadable, path, "cannot decode Softimage PIC: " + decoded.message);
    const float max = pic.bits == 8 ? 255.0f : 65535.0f;
    std::vector<float> values(pic.samples.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(pic.samples[i]) / max;
    ImageResult result;
    result.image.width = pic.width;
    result.image.height = pic.height;
    result.channels = pic.channels;
    result.format = "softimage";
    const std::size_t pixels = std::size_t(pic.width) * std::size_t(pic.height);
    expand_to_rgba(values, pic.channels, pixels, result.image.rgba);
    return result;
}

std::string lowercase_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return ext;
}

}  // namespace

ImageResult read_image(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return failure(DiagCode::file_unreadable, path, "no such image file");
    if (detail::is_softimage_pic(file_head(path))) return read_softimage_pic(path);
    // Values as stored: PNG/TGA alpha is unassociated and must not be premultiplied on read.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) return failure(DiagCode::image_unreadable, path, "cannot decode: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const std::uint64_t pixels = std::uint64_t(std::max(spec.width, 0)) * std::uint64_t(std::max(spec.height, 0));
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1)
        return failure(DiagCode::image_unreadable, path, "not a 2D image");
    if (pixels > k_max_pixels) return failure(DiagCode::too_large, path, "image too large: " + std::to_string(pixels) + " pixels");
    const int channels = spec.nchannels;
    std::vector<float> values(static_cast<std::size_t>(pixels) * static_cast<std::size_t>(channels));
    bool ok = false;
    if (spec.format == OIIO::TypeDesc::UINT8 && spec.channelformats.empty()) {
        ok = read_scaled<std::uint8_t>(*in, channels, 255.0f, values);
    } else if (spec.format == OIIO::TypeDesc::UINT16 && spec.channelformats.empty()) {
        ok = read_scaled<std::uint16_t>(*in, channels, 65535.0f, values);
    } else {  // float, half, and anything else OpenImageIO converts to float itself
        ok = in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, values.data());
    }
    if (!ok) return failure(DiagCode::image_unreadable, path, "cannot decode pixels: " + in->geterror());
    in->close();
    ImageResult result;
    result.image.width = spec.width;
    result.image.height = spec.height;
    result.channels = channels;
    result.format = in->format_name();
    expand_to_rgba(values, channels, static_cast<std::size_t>(pixels), result.image.rgba);
    return result;
}

std::string write_image(const std::filesystem::path& path, const Image& image, const WriteImageOptions& options) {
    const auto pixels = static_cast<std::size_t>(std::max(image.width, 0)) * static_cast<std::size_t>(std::max(image.height, 0));
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != pixels * 4)
        return "image size does not match its pixel array";
    const bool extra = !options.extra_channel.empty();
    if (extra && options.extra_channel.size() != pixels) return "extra channel size does not match the image";
    const bool exr = lowercase_extension(path) == ".exr";
    PixelType type = options.pixel_type;
    if (exr && type == PixelType::uint8) type = PixelType::half;

    const int channels = extra ? 5 : 4;
    const OIIO::TypeDesc file_type = type == PixelType::uint8 ? OIIO::TypeDesc::UINT8
                                     : type == PixelType::half ? OIIO::TypeDesc::HALF
                                                               : OIIO::TypeDesc::FLOAT;
    OIIO::ImageSpec spec(image.width, image.height, channels, file_type);
    spec.channelnames = {"R", "G", "B", "A"};
    spec.alpha_channel = 3;
    if (extra) {
        spec.channelnames.push_back(options.extra_channel_name);
        if (options.extra_channel_name == "Z") spec.z_channel = 4;
        // Depth in half precision would lose most of its bits: EXR keeps the extra channel float.
        if (exr) spec.channelformats = {file_type, file_type, file_type, file_type, OIIO::TypeDesc::FLOAT};
    }
    // Our RGBA is straight (unassociated) alpha, as GL stores it: without this the PNG writer
    // would divide colour by alpha.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (exr) spec.attribute("compression", "zip");  // explicit: the default differs between versions

    // Interleave RGBA and the extra channel.
    std::vector<float> interleaved(pixels * static_cast<std::size_t>(channels));
    for (std::size_t p = 0; p < pixels; ++p) {
        for (std::size_t c = 0; c < 4; ++c) interleaved[p * channels + c] = image.rgba[p * 4 + c];
        if (extra) interleaved[p * channels + 4] = options.extra_channel[p];
    }

    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) return "no image writer for " + path.string() + ": " + OIIO::geterror();
    const std::filesystem::path tmp = detail::temporary_sibling(path);
    if (!out->open(tmp.string(), spec)) return "cannot create " + tmp.string() + ": " + out->geterror();
    bool ok = false;
    if (file_type == OIIO::TypeDesc::UINT8) {
        // Our own conversion (GL's), not OpenImageIO's, so the rounding is the documented one.
        std::vector<std::uint8_t> bytes(interleaved.size());
        std::transform(interleaved.begin(), interleaved.end(), bytes.begin(), to_unorm8);
        ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    } else {
        ok = out->write_image(OIIO::TypeDesc::FLOAT, interleaved.data());
    }
    const std::string why = ok ? std::string() : out->geterror();
    ok = out->close() && ok;
    if (!ok) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        return "cannot write " + path.string() + ": " + why;
    }
    return detail::commit_temporary(tmp, path, options.output);
}

}  // namespace mmm::loaders

#pragma once
// The checks every PNG and OpenEXR fuzz input goes through (fuzz_png, fuzz_exr and the corpus
// replay): decode with the codecs read_image uses (imageio/src/codecs.hpp), then verify their
// promises. A violated invariant aborts, so libFuzzer saves the input.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "codecs.hpp"

namespace mmm::loaders::fuzz {

inline void require_image(bool condition, const char* what) {
    if (condition) return;
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
    std::abort();
}

/// A small pixel budget: a header over it must come back as too_large, never as a huge allocation.
constexpr std::uint64_t k_fuzz_max_pixels = std::uint64_t{1} << 18;

/// The shape every decoded image must have; false when decoding failed (with a message).
inline bool check_decoded(const imageio::detail::DecodeResult& r, const imageio::detail::DecodedImage& image) {
    if (r.status != imageio::detail::DecodeStatus::ok) {
        require_image(!r.message.empty(), "an error without a message");
        require_image(image.image.rgba.empty(), "pixels left after an error");
        return false;
    }
    require_image(r.message.empty(), "a message on success");
    const core::Image& i = image.image;
    require_image(i.width > 0 && i.height > 0, "empty image decoded as ok");
    require_image(std::uint64_t(i.width) * std::uint64_t(i.height) <= k_fuzz_max_pixels, "more pixels than the budget");
    require_image(i.rgba.size() == std::size_t(i.width) * std::size_t(i.height) * 4, "rgba is not width * height * 4");
    require_image(image.channels >= 1, "no channels");
    return true;
}

/// decode_png_8bit must fail where decode_png fails and otherwise give its values: as bytes v of
/// v / 255 for an 8-bit file, as the same floats for a 16-bit one.
inline void check_png_8bit(std::string_view bytes, const imageio::detail::DecodedImage& floats, bool decoded) {
    imageio::detail::DecodedImage kept;
    const bool ok = imageio::detail::decode_png_8bit(bytes, k_fuzz_max_pixels, kept).status == imageio::detail::DecodeStatus::ok;
    require_image(ok == decoded, "decode_png_8bit and decode_png disagree on success");
    if (!ok) return;
    require_image(kept.image.width == floats.image.width && kept.image.height == floats.image.height, "8-bit size differs");
    if (kept.rgba8.empty()) {
        require_image(kept.image.rgba == floats.image.rgba, "a 16-bit PNG decodes to other floats");
        return;
    }
    require_image(kept.image.rgba.empty() && kept.rgba8.size() == floats.image.rgba.size(), "8-bit length differs");
    for (std::size_t i = 0; i < kept.rgba8.size(); ++i)
        require_image(float(kept.rgba8[i]) / 255.0f == floats.image.rgba[i], "an 8-bit value is not decode_png's");
}

inline void check_png(std::string_view bytes) {
    imageio::detail::DecodedImage image;
    const bool decoded = check_decoded(imageio::detail::decode_png(bytes, k_fuzz_max_pixels, image), image);
    check_png_8bit(bytes, image, decoded);
    if (!decoded) return;
    require_image(imageio::detail::is_png(bytes), "decoded without the signature");
    require_image(image.channels <= 4, "more than four PNG channels");
    for (const float v : image.image.rgba) require_image(v >= 0.0f && v <= 1.0f, "a PNG value outside 0..1");
    // What we write, we read back: 8-bit values survive exactly (16-bit ones are rounded once).
    std::string encoded;
    require_image(imageio::detail::encode_png(image.image, 1, encoded).empty(), "cannot re-encode a decoded image");
    imageio::detail::DecodedImage again;
    require_image(imageio::detail::decode_png(encoded, k_fuzz_max_pixels, again).status == imageio::detail::DecodeStatus::ok,
                  "cannot decode our own encoding");
    require_image(again.image.rgba.size() == image.image.rgba.size(), "re-decoded size differs");
    for (std::size_t i = 0; i < again.image.rgba.size(); ++i)
        require_image(again.image.rgba[i] == float(imageio::detail::to_unorm8(image.image.rgba[i])) / 255.0f, "re-decoded value differs");
}

inline void check_exr(std::string_view bytes) {
    imageio::detail::DecodedImage image;
    if (!check_decoded(imageio::detail::decode_exr(bytes, k_fuzz_max_pixels, image), image)) return;
    require_image(imageio::detail::is_exr(bytes), "decoded without the magic number");
}

}  // namespace mmm::loaders::fuzz

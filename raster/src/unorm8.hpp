#pragma once
// GL 1.5 §2.14.9 (colour conversion to fixed point): c ↦ round(c · (2^8 - 1)), for the 8-bit
// plane a tile is stored into and for Framebuffer::to_rgba8, which must agree to the bit.
#include <cstdint>

#include <glm/vec4.hpp>

namespace mmm::raster::detail {

/// The product is rounded to float first, then halves round away from zero; NaN gives 0.
/// round(x) is taken as the integer part plus one when the rest is at least a half (x - whole
/// is exact: whole ≤ x < whole + 1, both floats), which is std::round's value for every float
/// (checked for all 2^32 bit patterns) without a libm call per channel.
inline std::uint8_t to_byte(float c)
{
    if (!(c > 0.0f)) return 0;
    if (c >= 1.0f) return 255;
    const float x = c * 255.0f;
    const int whole = static_cast<int>(x);
    return static_cast<std::uint8_t>(whole + (x - static_cast<float>(whole) >= 0.5f ? 1 : 0));
}

inline void store_rgba8(const glm::vec4& c, std::uint8_t* out)
{
    out[0] = to_byte(c.r);
    out[1] = to_byte(c.g);
    out[2] = to_byte(c.b);
    out[3] = to_byte(c.a);
}

}  // namespace mmm::raster::detail

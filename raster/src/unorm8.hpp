#pragma once
// GL 1.5 §2.14.9 (colour conversion to fixed point): c ↦ round(c · (2^8 - 1)), for the 8-bit
// plane a tile is stored into and for Framebuffer::to_rgba8, which must agree to the bit.
#include <cmath>
#include <cstdint>

#include <glm/vec4.hpp>

namespace mmm::raster::detail {

/// The product is rounded to float first, then halves round away from zero (std::round is
/// exact); NaN gives 0.
inline std::uint8_t to_byte(float c)
{
    if (!(c > 0.0f)) return 0;
    if (c >= 1.0f) return 255;
    return static_cast<std::uint8_t>(std::round(c * 255.0f));
}

inline void store_rgba8(const glm::vec4& c, std::uint8_t* out)
{
    out[0] = to_byte(c.r);
    out[1] = to_byte(c.g);
    out[2] = to_byte(c.b);
    out[3] = to_byte(c.a);
}

}  // namespace mmm::raster::detail

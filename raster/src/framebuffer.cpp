// Stage 9: the framebuffer: float RGBA colour and float depth, row 0 = the top of the image.
#include <algorithm>
#include <cmath>

#include "mmm/raster/raster.hpp"

namespace mmm::raster {

void Framebuffer::resize(int w, int h)
{
    width = std::max(w, 0);
    height = std::max(h, 0);
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    color.assign(pixels, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    depth.assign(pixels, 1.0f);  // glClearDepth's default
}

namespace {

// GL 1.5 §2.14.9 (colour conversion to fixed point): c ↦ round(c · (2^8 - 1)). The product is
// rounded to float first, then halves round away from zero (std::round is exact); NaN gives 0.
std::uint8_t to_byte(float c)
{
    if (!(c > 0.0f)) return 0;
    if (c >= 1.0f) return 255;
    return static_cast<std::uint8_t>(std::round(c * 255.0f));
}

}  // namespace

std::vector<std::uint8_t> Framebuffer::to_rgba8() const
{
    std::vector<std::uint8_t> bytes(color.size() * 4);
    for (std::size_t p = 0; p < color.size(); ++p) {
        bytes[4 * p + 0] = to_byte(color[p].r);
        bytes[4 * p + 1] = to_byte(color[p].g);
        bytes[4 * p + 2] = to_byte(color[p].b);
        bytes[4 * p + 3] = to_byte(color[p].a);
    }
    return bytes;
}

}  // namespace mmm::raster

// Stage 9: the framebuffer: the planes a caller keeps (float RGBA colour, float depth, 8-bit
// RGBA), row 0 = the top of the image.
#include <algorithm>

#include "mmm/raster/raster.hpp"
#include "unorm8.hpp"

namespace mmm::raster {

namespace {

template <typename T>
void assign_or_release(std::vector<T>& plane, bool kept, std::size_t pixels, const T& value)
{
    if (kept) {
        plane.assign(pixels, value);
    } else {
        std::vector<T>().swap(plane);
    }
}

}  // namespace

void Framebuffer::resize(int w, int h)
{
    width = std::max(w, 0);
    height = std::max(h, 0);
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    assign_or_release(color, keep.color, pixels, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    assign_or_release(depth, keep.depth, pixels, 1.0f);  // glClearDepth's default
    if (keep.rgba8) {
        rgba8.resize(pixels * 4);
        for (std::size_t p = 0; p < pixels; ++p) detail::store_rgba8(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), &rgba8[4 * p]);
    } else {
        std::vector<std::uint8_t>().swap(rgba8);
    }
}

std::vector<std::uint8_t> Framebuffer::to_rgba8() const
{
    if (keep.rgba8) return rgba8;
    std::vector<std::uint8_t> bytes(color.size() * 4);
    for (std::size_t p = 0; p < color.size(); ++p) detail::store_rgba8(color[p], &bytes[4 * p]);
    return bytes;
}

}  // namespace mmm::raster

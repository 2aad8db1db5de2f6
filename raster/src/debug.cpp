// Stage 9: debug views for teaching: what the pipeline computed, made visible.
//
// Views that replace the colour of each visible fragment (normals, uv, triangle id, the
// wireframe overlay) are decided in fragment.cpp; the views made from counts and depths
// (coverage and overdraw, per tile; depth, once the whole frame is drawn) are here.
#include <algorithm>
#include <limits>

#include "stages.hpp"

namespace mmm::raster {

namespace {

// Triangle ids are scrambled by an odd multiplier so neighbours get very different colours;
// multiplication by an odd number is a bijection modulo 2^24, so the id can be read back.
constexpr std::uint32_t k_id_multiplier = 2654435761u;  // Knuth's golden-ratio constant, odd
constexpr std::uint32_t k_id_mask = 0xFFFFFFu;

constexpr std::uint32_t inverse_mod_2_32(std::uint32_t odd)
{
    // Newton's iteration x ← x (2 - a x) doubles the correct low bits each step (3, 6, 12,
    // 24, 48): five steps give the inverse modulo 2^32.
    std::uint32_t x = odd;
    for (int i = 0; i < 5; ++i) x *= 2u - odd * x;
    return x;
}
static_assert(k_id_multiplier * inverse_mod_2_32(k_id_multiplier) == 1u);

}  // namespace

glm::vec4 triangle_id_color(std::uint32_t triangle_id)
{
    const std::uint32_t h = ((triangle_id + 1u) * k_id_multiplier) & k_id_mask;
    const auto channel = [h](int shift) { return static_cast<float>((h >> shift) & 0xFFu) / 255.0f; };
    return glm::vec4(channel(16), channel(8), channel(0), 1.0f);
}

std::uint32_t triangle_id_from_rgb8(std::uint8_t r, std::uint8_t g, std::uint8_t b)
{
    const std::uint32_t h = (std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | b;
    const std::uint32_t id_plus_one = (h * inverse_mod_2_32(k_id_multiplier)) & k_id_mask;
    return id_plus_one - 1u;  // h = 0 (no triangle) gives 0xFFFFFFFF
}

namespace detail {

glm::vec4 count_view_color(DebugView view, std::uint32_t count, const glm::vec4& color)
{
    if (count == 0) return color;
    if (view == DebugView::coverage) return glm::vec4(1.0f);
    if (view != DebugView::overdraw) return color;
    const float level = static_cast<float>(count) / static_cast<float>(k_overdraw_per_unit);
    return glm::vec4(level, level, level, 1.0f);
}

DepthRange depth_range(const float* depth, std::size_t pixels)
{
    // Window z crowds towards 1 under a perspective projection (z_w is affine in 1/z_eye),
    // so the visible range [min, max] is stretched to white (near) .. black (far).
    DepthRange range{std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
    for (std::size_t p = 0; p < pixels; ++p) {
        const float z = depth[p];
        if (z >= 1.0f) continue;
        range.nearest = std::min(range.nearest, z);
        range.farthest = std::max(range.farthest, z);
    }
    return range;
}

glm::vec4 depth_view_color(float z, const DepthRange& range, const glm::vec4& color)
{
    if (z >= 1.0f) return color;
    const float span = range.farthest - range.nearest;
    const float gray = span > 0.0f ? 1.0f - (z - range.nearest) / span : 1.0f;
    return glm::vec4(gray, gray, gray, 1.0f);
}

}  // namespace detail
}  // namespace mmm::raster

// Texture sampling as GL 1.5 §3.8.7 (wrap modes), §3.8.8 (minification) and §3.8.9 (magnification),
// and the box-filtered mip chain.
//
// Coordinates: u = s * width, v = t * height in texels of the level being sampled, v measured
// from the bottom row (GL's image row 0 is the bottom one; mmm stores the top row first, so a
// texel (i, j) lives in row height-1-j of Texture::texels).
//
// Wrap modes are applied to integer texel indices, the formulation of the GL 3.0+ specs' wrap
// table, for the same three modes GL 1.5 defines on coordinates; the two agree:
//  - REPEAT:          i mod size ("only the fractional part of s is used").
//  - CLAMP_TO_EDGE:   clamp(i, 0, size-1) (s clamped to [1/2N, 1 - 1/2N], so a linear filter
//                     never reaches past the edge texels).
//  - MIRRORED_REPEAT: i mod 2size, reflected into 0..size-1 for the odd periods, so texel 0 and
//                     texel size-1 appear twice at the mirror lines (s' = 1 - frac(s) for odd
//                     floor(s), then clamped as CLAMP_TO_EDGE).
//
// All arithmetic is float, in the order written; per fragment there is no allocation and no
// library call (only det_log2 for the level of detail). The four channels of a texel are one
// Float4 (float4.hpp): each lane is the scalar operation on that channel.
#include "texture.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <optional>

#include "detmath.hpp"

namespace mmm::raster::detail {
namespace {

// Coordinates are clamped to ±2^24 texels before the float→int conversion: beyond that a float
// has no fraction left and the conversion of a larger value (or NaN) would be undefined.
// A NaN fails both comparisons and becomes -2^24 (deterministically some texel).
constexpr float k_max_texel_coordinate = 16777216.0f;

// floor(x) as an int, exactly, for |x| <= 2^24: truncation towards zero, one less for negative
// non-integers. The index is what is needed, and both conversions are exact in this range.
int floor_to_int(float x)
{
    const int truncated = static_cast<int>(x);
    return static_cast<float>(truncated) > x ? truncated - 1 : truncated;
}

// Sample positions in texels: (u, v) = (s · width, t · height) − offset in lanes 0 and 1, and
// for a second texture in lanes 2 and 3, each clamped to ±2^24, with their floors and
// fractions, all computed at once by the very operations floor_to_int performs on one value.
// The fraction is exact: a float minus its floor is representable.
struct TexelPosition {
    Int4 floor;
    Float4 fraction;
};

TexelPosition texel_positions(Float4 st, Float4 size, float offset)
{
    const Float4 limit = splat(k_max_texel_coordinate);
    Float4 uv = st * size - offset;
    uv = uv > -limit ? uv : -limit;  // also NaN
    uv = uv < limit ? uv : limit;
    const Int4 truncated = __builtin_convertvector(uv, Int4);
    const Int4 floor = truncated + (__builtin_convertvector(truncated, Float4) > uv);  // true is -1
    return {floor, uv - __builtin_convertvector(floor, Float4)};
}

Float4 size_of(const Texture& level)
{
    return Float4{static_cast<float>(level.width), static_cast<float>(level.height), 0.0f, 0.0f};
}

int wrap_index(int i, int size, Wrap mode)
{
    if (static_cast<unsigned>(i) < static_cast<unsigned>(size))
        return i;  // inside the texture: every mode leaves it alone (the common case, no division)
    switch (mode) {
    case Wrap::repeat: {
        const int r = i % size;
        return r < 0 ? r + size : r;
    }
    case Wrap::clamp_to_edge:
        return std::clamp(i, 0, size - 1);
    case Wrap::mirrored_repeat: {
        const int period = 2 * size;
        int m = i % period;
        if (m < 0)
            m += period;
        return m < size ? m : period - 1 - m;
    }
    }
    return 0;
}

// Texel k of either storage (raster.hpp, Texture): the float, or the 8-bit value v as
// float(v) / 255.0f in each lane. v converts to float exactly and the lanes divide as IEEE
// division does, so an 8-bit texel reads as the very float read_image decodes it to.
[[gnu::always_inline]] inline Float4 texel_at(const Texture& level, std::size_t k)
{
    if (!level.texels.empty()) return to_float4(level.texels[k]);
    const std::uint8_t* v = level.rgba8.data() + 4 * k;
    const Int4 bytes{v[0], v[1], v[2], v[3]};
    return __builtin_convertvector(bytes, Float4) / splat(255.0f);
}

// Texel (i, j) with j counted from the bottom row, indices already wrapped.
[[gnu::always_inline]] inline Float4 texel(const Texture& level, int i, int j)
{
    const auto row = static_cast<std::size_t>(level.height - 1 - j);
    return texel_at(level, row * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(i));
}

// The linear filter's two neighbours along one axis, i and i + 1, wrapped. Both inside the
// texture is the common case and needs no wrapping at all.
struct Neighbours {
    int first;
    int second;
};

Neighbours wrap_neighbours(int i, int size, Wrap mode)
{
    if (static_cast<unsigned>(i) < static_cast<unsigned>(size - 1)) [[likely]]
        return {i, i + 1};
    return {wrap_index(i, size, mode), wrap_index(i + 1, size, mode)};
}

// GL_NEAREST (§3.8.8): the texel whose square contains (u, v): i = floor(u), j = floor(v).
Float4 sample_nearest(const Texture& level, const Sampler& sampler, glm::vec2 st)
{
    const Int4 floor = texel_positions(Float4{st.x, st.y, 0.0f, 0.0f}, size_of(level), 0.0f).floor;
    const int i = wrap_index(floor[0], level.width, sampler.wrap_s);
    const int j = wrap_index(floor[1], level.height, sampler.wrap_t);
    return texel(level, i, j);
}

// GL_LINEAR (§3.8.8): the 2x2 texels around (u, v) with texel centres at +1/2,
// i0 = floor(u - 1/2), α = frac(u - 1/2), likewise j0 and β from v, weighted
//   (1-α)(1-β) τ_i0j0 + α(1-β) τ_i1j0 + (1-α)β τ_i0j1 + αβ τ_i1j1,
// summed in that order; the four weights are one product of (1-α, α, 1-α, α) and
// (1-β, 1-β, β, β). The position is the one in lanes L and L + 1 of `at`.
template <int L>
[[gnu::always_inline]] inline Float4 filter_bilinear(const Texture& level, const Sampler& sampler, const TexelPosition& at)
{
    const auto [i0, i1] = wrap_neighbours(at.floor[L], level.width, sampler.wrap_s);
    const auto [j0, j1] = wrap_neighbours(at.floor[L + 1], level.height, sampler.wrap_t);

    const Float4 complement = splat(1.0f) - at.fraction;  // 1-α, 1-β in lanes L, L + 1
    const Float4 across = __builtin_shufflevector(complement, at.fraction, L, L + 4, L, L + 4);
    const Float4 down = __builtin_shufflevector(complement, at.fraction, L + 1, L + 1, L + 5, L + 5);
    const Float4 w = across * down;
    const Float4 t00 = texel(level, i0, j0);
    const Float4 t10 = texel(level, i1, j0);
    const Float4 t01 = texel(level, i0, j1);
    const Float4 t11 = texel(level, i1, j1);
    return ((t00 * w[0] + t10 * w[1]) + t01 * w[2]) + t11 * w[3];
}

// Inlined: it is the common filter, and the call would cost a fifth of its own work.
[[gnu::always_inline]] inline Float4 sample_bilinear(const Texture& level, const Sampler& sampler, glm::vec2 st)
{
    return filter_bilinear<0>(level, sampler, texel_positions(Float4{st.x, st.y, 0.0f, 0.0f}, size_of(level), 0.5f));
}

const Texture& mip_level(const Texture& texture, int level)
{
    return level == 0 ? texture : texture.mips[static_cast<std::size_t>(level - 1)];
}

// GL_LINEAR_MIPMAP_LINEAR (§3.8.8, "Mipmapping"): λ <= 0 is magnification (level 0, LINEAR);
// λ >= q uses the last level q alone; otherwise the levels d1 = floor(λ) and d1 + 1 are
// sampled with LINEAR and mixed by frac(λ): (1 - frac) τ1 + frac τ2.
/// The levels LINEAR_MIPMAP_LINEAR reads at λ for a texture with q levels after level 0, and
/// their shares (§3.8.8): level 0 alone for λ ≤ 0 (or NaN), level q alone for λ ≥ q, else
/// levels ⌊λ⌋ and ⌊λ⌋ + 1 with 1 − f and f, f = λ − ⌊λ⌋. The one place the choice is made:
/// sampling and the trace's footprint both ask here.
struct TrilinearLevels {
    int count;
    int level[2];
    float weight[2];
};

TrilinearLevels trilinear_levels(int q, float lambda)
{
    if (!(lambda > 0.0f))  // also NaN
        return {1, {0, 0}, {1.0f, 0.0f}};
    if (!(lambda < static_cast<float>(q)))
        return {1, {q, q}, {1.0f, 0.0f}};
    const int level = floor_to_int(lambda);  // 0 < λ < q here
    const float f = lambda - static_cast<float>(level);
    return {2, {level, level + 1}, {1.0f - f, f}};
}

Float4 sample_trilinear(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda)
{
    const TrilinearLevels levels = trilinear_levels(static_cast<int>(texture.mips.size()), lambda);
    const Float4 tau1 = sample_bilinear(mip_level(texture, levels.level[0]), sampler, st);
    if (levels.count == 1)
        return tau1;
    const Float4 tau2 = sample_bilinear(mip_level(texture, levels.level[1]), sampler, st);
    return tau1 * levels.weight[0] + tau2 * levels.weight[1];
}

// The source texels that one texel of the next level averages, along one axis: texels 2x and
// 2x+1; a size-1 axis is not halved (one texel); for an odd size the leftover last texel joins
// the last pair (so that no texel is dropped and each source texel feeds exactly one texel of
// the next level). Mesa's mipmap generator drops that texel instead: a cross-check against
// Mesa with odd-sized textures must upload mmm's levels explicitly.
struct Footprint {
    int first;
    int count;
};

Footprint footprint(int x, int source_size, int level_size)
{
    if (source_size == 1)
        return {0, 1};
    const bool takes_leftover = x == level_size - 1 && source_size % 2 == 1;
    return {2 * x, takes_leftover ? 3 : 2};
}

// One level of the chain: sizes max(1, floor(w/2)) x max(1, floor(h/2)) (GL's sizes, §3.8.8 "Mipmapping"),
// each texel the plain average of its footprint (2x2, or 2x3, 3x2, 3x3, 1x2, 2x1, 1x3, 3x1 at
// odd edges and thin levels), summed bottom row first, left to right, then divided by the count.
Texture half_size(const Texture& source)
{
    Texture level;
    level.width = std::max(1, source.width / 2);
    level.height = std::max(1, source.height / 2);
    level.texels.resize(static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height));
    for (int y = 0; y < level.height; ++y) {
        const Footprint rows = footprint(y, source.height, level.height);
        for (int x = 0; x < level.width; ++x) {
            const Footprint columns = footprint(x, source.width, level.width);
            glm::vec4 sum(0.0f);
            for (int j = rows.first; j < rows.first + rows.count; ++j)
                for (int i = columns.first; i < columns.first + columns.count; ++i)
                    sum += to_vec4(texel(source, i, j));
            const auto count = static_cast<float>(rows.count * columns.count);
            const auto row = static_cast<std::size_t>(level.height - 1 - y);
            level.texels[row * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(x)] = sum / count;
        }
    }
    return level;
}

}  // namespace

Float4 sample4(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda)
{
    switch (sampler.filter) {
    case Filter::nearest:
        return sample_nearest(texture, sampler, st);
    case Filter::bilinear:
        return sample_bilinear(texture, sampler, st);
    case Filter::trilinear:
        return sample_trilinear(texture, sampler, st, lambda);
    }
    return Float4{};
}

TexelPair sample_bilinear_pair(const Texture& texture0, const Sampler& sampler0, glm::vec2 st0, const Texture& texture1,
                               const Sampler& sampler1, glm::vec2 st1)
{
    const Float4 sizes{static_cast<float>(texture0.width), static_cast<float>(texture0.height),
                       static_cast<float>(texture1.width), static_cast<float>(texture1.height)};
    const TexelPosition at = texel_positions(Float4{st0.x, st0.y, st1.x, st1.y}, sizes, 0.5f);
    return {filter_bilinear<0>(texture0, sampler0, at), filter_bilinear<2>(texture1, sampler1, at)};
}

glm::vec4 sample(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda)
{
    return to_vec4(sample4(texture, sampler, st, lambda));
}

float level_of_detail(const Texture& texture, glm::vec2 dst_dx, glm::vec2 dst_dy)
{
    // ρ = max(sqrt(u_x² + v_x²), sqrt(u_y² + v_y²)) (eq. 3.17) and λ = log2 ρ (§3.8.8; no bias).
    // sqrt is monotonic and correctly rounded, so the max may be taken on the squares, and
    // log2(sqrt(m)) = log2(m) / 2 saves the square root. In double: the squares of texel-space
    // derivatives neither overflow nor lose the digits that decide the mip level.
    const double width = static_cast<double>(texture.width);
    const double height = static_cast<double>(texture.height);
    const double u_x = static_cast<double>(dst_dx.x) * width;
    const double v_x = static_cast<double>(dst_dx.y) * height;
    const double u_y = static_cast<double>(dst_dy.x) * width;
    const double v_y = static_cast<double>(dst_dy.y) * height;
    const double rho_x_squared = u_x * u_x + v_x * v_x;
    const double rho_y_squared = u_y * u_y + v_y * v_y;
    const double rho_squared = rho_x_squared > rho_y_squared ? rho_x_squared : rho_y_squared;
    return static_cast<float>(0.5 * det_log2(rho_squared));
}

namespace {

FootprintLevel nearest_footprint(const Texture& level, const Sampler& sampler, glm::vec2 st)
{
    const Int4 floor = texel_positions(Float4{st.x, st.y, 0.0f, 0.0f}, size_of(level), 0.0f).floor;
    const int i = wrap_index(floor[0], level.width, sampler.wrap_s);
    const int j = wrap_index(floor[1], level.height, sampler.wrap_t);
    FootprintLevel out{};
    out.width = level.width;
    out.height = level.height;
    out.weight = 1.0f;
    out.count = 1;
    out.texels[0] = {i, j, 1.0f, to_vec4(texel(level, i, j))};
    return out;
}

// filter_bilinear's texels and weights: (1-α)(1-β), α(1-β), (1-α)β, αβ, in its sum order.
FootprintLevel bilinear_footprint(const Texture& level, const Sampler& sampler, glm::vec2 st)
{
    const TexelPosition at = texel_positions(Float4{st.x, st.y, 0.0f, 0.0f}, size_of(level), 0.5f);
    const auto [i0, i1] = wrap_neighbours(at.floor[0], level.width, sampler.wrap_s);
    const auto [j0, j1] = wrap_neighbours(at.floor[1], level.height, sampler.wrap_t);
    const float alpha = at.fraction[0], beta = at.fraction[1];
    const float keep_alpha = 1.0f - alpha, keep_beta = 1.0f - beta;
    FootprintLevel out{};
    out.width = level.width;
    out.height = level.height;
    out.weight = 1.0f;
    out.count = 4;
    out.texels[0] = {i0, j0, keep_alpha * keep_beta, to_vec4(texel(level, i0, j0))};
    out.texels[1] = {i1, j0, alpha * keep_beta, to_vec4(texel(level, i1, j0))};
    out.texels[2] = {i0, j1, keep_alpha * beta, to_vec4(texel(level, i0, j1))};
    out.texels[3] = {i1, j1, alpha * beta, to_vec4(texel(level, i1, j1))};
    return out;
}

FootprintLevel level_footprint(const Texture& texture, int level, const Sampler& sampler, glm::vec2 st, float weight)
{
    FootprintLevel out = bilinear_footprint(mip_level(texture, level), sampler, st);
    out.level = level;
    out.weight = weight;
    return out;
}

}  // namespace

// The levels of trilinear_levels (as sample_trilinear reads them), the texels of
// sample_nearest and filter_bilinear.
SampleFootprint sample_footprint(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda)
{
    SampleFootprint out{};
    out.count = 1;
    if (sampler.filter == Filter::nearest) {
        out.levels[0] = nearest_footprint(texture, sampler, st);
        return out;
    }
    if (sampler.filter == Filter::bilinear) {
        out.levels[0] = level_footprint(texture, 0, sampler, st, 1.0f);
        return out;
    }
    const TrilinearLevels levels = trilinear_levels(static_cast<int>(texture.mips.size()), lambda);
    out.count = levels.count;
    for (int k = 0; k < levels.count; ++k)
        out.levels[k] = level_footprint(texture, levels.level[k], sampler, st, levels.weight[k]);
    return out;
}

}  // namespace mmm::raster::detail

namespace mmm::raster {

Sampler unit_sampler(const Scene& scene, const Material* material, int unit)
{
    const Sampler& scene_sampler = unit == 0 ? scene.sampler0 : scene.sampler1;
    const std::optional<Sampler>* own = material == nullptr ? nullptr : unit == 0 ? &material->sampler0 : &material->sampler1;
    if (own == nullptr || !own->has_value()) return scene_sampler;
    const SamplerPrecedence& wins = unit == 0 ? scene.sampler0_wins : scene.sampler1_wins;
    Sampler sampler = **own;
    if (wins.filter) sampler.filter = scene_sampler.filter;
    if (wins.wrap) {
        sampler.wrap_s = scene_sampler.wrap_s;
        sampler.wrap_t = scene_sampler.wrap_t;
    }
    return sampler;
}

glm::vec4 Texture::texel(std::size_t index) const { return detail::to_vec4(detail::texel_at(*this, index)); }

Texture texture_from_rgba(int width, int height, std::span<const float> rgba)
{
    Texture texture;
    texture.width = width;
    texture.height = height;
    // 8-bit when every value is v / 255 exactly: the value's nearest v, divided back, is the value.
    std::vector<std::uint8_t> bytes(rgba.size());
    bool eight_bit = true;
    for (std::size_t i = 0; i < rgba.size() && eight_bit; ++i) {
        const float value = rgba[i];
        const float scaled = value * 255.0f;
        eight_bit = scaled >= 0.0f && scaled <= 255.0f;  // also false for NaN
        if (!eight_bit) break;
        bytes[i] = static_cast<std::uint8_t>(scaled + 0.5f);
        eight_bit = std::bit_cast<std::uint32_t>(static_cast<float>(bytes[i]) / 255.0f) == std::bit_cast<std::uint32_t>(value);
    }
    if (eight_bit) {
        texture.rgba8 = std::move(bytes);
        return texture;
    }
    texture.texels.resize(rgba.size() / 4);
    for (std::size_t i = 0; i < texture.texels.size(); ++i)
        texture.texels[i] = glm::vec4(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2], rgba[4 * i + 3]);
    return texture;
}

void prepare_mipmaps(Texture& texture)
{
    texture.mips.clear();
    const bool consistent = texture.width >= 1 && texture.height >= 1 &&
                            texture.texel_count() == static_cast<std::size_t>(texture.width) *
                                                         static_cast<std::size_t>(texture.height);
    if (!consistent)
        return;
    int levels = 0;
    for (int w = texture.width, h = texture.height; w > 1 || h > 1; w = std::max(1, w / 2), h = std::max(1, h / 2))
        ++levels;
    texture.mips.reserve(static_cast<std::size_t>(levels));  // no reallocation: `source` stays valid
    const Texture* source = &texture;
    for (int level = 1; level <= levels; ++level) {
        texture.mips.push_back(detail::half_size(*source));
        source = &texture.mips.back();
    }
}

}  // namespace mmm::raster

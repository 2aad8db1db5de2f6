#pragma once
// Texture sampling (GL 1.5 §3.8.7–§3.8.9) and the two-unit combine (§3.8.13,
// GL_COMBINE/GL_INTERPOLATE).
// Everything here runs per fragment: no allocation, no virtual call, no libm transcendental.
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "float4.hpp"
#include "mmm/raster/raster.hpp"

namespace mmm::raster::detail {

/// Samples `texture` at (s, t) (t = 0 is the bottom row) with level-of-detail `lambda`
/// (log2 of the scale factor ρ, §3.8.8; ignored unless filter is trilinear). With bilinear
/// or nearest, GL's magnification/minification switch at lambda 0 is not used: the filter
/// applies at every lambda (mmm's textures have no mipmaps unless trilinear is asked for).
/// Trilinear without prepare_mipmaps behaves as bilinear (the chain has one level, q = 0).
/// Precondition: width, height >= 1 and texel_count() == width * height (on every level).
/// Any s, t is accepted, NaN and huge values included (they pick some texel, deterministically).
glm::vec4 sample(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda);
/// The same sample as a Float4 (RGBA in lanes 0..3), for the fragment path.
Float4 sample4(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda);
/// Both texture units' samples, unit 0 at st0 and unit 1 at st1, when both filters are bilinear:
/// the same two values as sample4 on each, with the two texel positions computed side by side
/// in one Float4.
struct TexelPair {
    Float4 texel0;
    Float4 texel1;
};
TexelPair sample_bilinear_pair(const Texture& texture0, const Sampler& sampler0, glm::vec2 st0, const Texture& texture1,
                               const Sampler& sampler1, glm::vec2 st1);

/// For trace_pixel: which texels sample4 reads at (s, t, λ) and the weight of each (computed as
/// the filters compute them), level by level. The sampled value itself is sample4's.
struct FootprintTexel {
    int i, j;  ///< wrapped texel indices, j from the bottom row
    float weight;
    glm::vec4 value;
};
struct FootprintLevel {
    int level;
    int width, height;
    float weight;  ///< the level's share: 1, or (1 - f, f) between two trilinear levels
    int count;     ///< texels used: 1 (nearest) or 4 (bilinear)
    FootprintTexel texels[4];
};
struct SampleFootprint {
    int count;  ///< levels used: 1 or 2
    FootprintLevel levels[2];
};
SampleFootprint sample_footprint(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda);

/// λ = log2(ρ), ρ = max(|∂(u,v)/∂x|, |∂(u,v)/∂y|) in texel units of level 0 (GL's ρ formula,
/// eq. 3.17, with u = s * width, v = t * height), using mmm's deterministic log2.
/// ρ = 0 gives -inf (magnification).
float level_of_detail(const Texture& texture, glm::vec2 dst_dx, glm::vec2 dst_dy);

/// GL_MODULATE by the primary colour (clamped 0..1 as every texture unit's output, §3.8.13),
/// then the colour sum (§3.9): + secondary rgb (separate specular; pass zero otherwise; alpha
/// is not summed), clamped 0..1. The path for a single texture, and the tail of combine().
/// The Float4 forms are what the fragment path runs; the glm forms are the same functions.
inline Float4 modulate4(Float4 tex, Float4 primary, Float4 secondary)
{
    const Float4 modulated = clamp01(tex * primary);
    Float4 summed = clamp01(modulated + secondary);
    summed[3] = modulated[3];  // the colour sum leaves alpha alone
    return summed;
}
inline glm::vec4 modulate(const glm::vec4& tex, const glm::vec4& primary, const glm::vec4& secondary)
{
    return to_vec4(modulate4(to_float4(tex), to_float4(primary), to_float4(secondary)));
}

/// GL_COMBINE with GL_INTERPOLATE on unit 1: tex1 * blend + tex0 * (1 - blend), per channel,
/// clamped 0..1 (§3.8.13 clamps each unit's result), then GL_MODULATE by the primary color,
/// then + secondary (separate specular), clamped 0..1. Evaluated in float in exactly this order
/// (GL computes in float too but fixes no order): products first, tex1's term added to tex0's.
/// blend 0 gives tex0 and blend 1 gives tex1 exactly. (In a real GL this is unit 0 REPLACE,
/// unit 1 COMBINE/INTERPOLATE with the blend in TEXTURE_ENV_COLOR (CONSTANT), a third stage
/// MODULATE with PRIMARY_COLOR; the order matters: interpolating after modulating differs.)
inline Float4 combine4(Float4 tex0, Float4 tex1, float blend, Float4 primary, Float4 secondary)
{
    const float keep = 1.0f - blend;
    return modulate4(clamp01(tex1 * blend + tex0 * keep), primary, secondary);
}
inline glm::vec4 combine(const glm::vec4& tex0, const glm::vec4& tex1, float blend, const glm::vec4& primary,
                         const glm::vec4& secondary)
{
    return to_vec4(combine4(to_float4(tex0), to_float4(tex1), blend, to_float4(primary), to_float4(secondary)));
}

}  // namespace mmm::raster::detail

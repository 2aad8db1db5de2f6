#pragma once
// Texture sampling (GL 1.5 §3.8.8) and the two-unit combine (§3.8.13, GL_COMBINE/GL_INTERPOLATE).
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "mmm/raster/raster.hpp"

namespace mmm::raster::detail {

/// Samples `texture` at (s, t) (t = 0 is the bottom row) with level-of-detail `lambda`
/// (log2 of the scale factor ρ, §3.8.8; ignored unless filter is trilinear). With bilinear
/// or nearest, GL's magnification/minification switch at lambda 0 is not used: the filter
/// applies at every lambda (mmm's textures have no mipmaps unless trilinear is asked for).
glm::vec4 sample(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda);

/// λ = log2(ρ), ρ = max(|∂(u,v)/∂x|, |∂(u,v)/∂y|) in texel units (GL's ρ formula, eq. 3.17),
/// using mmm's deterministic log2.
float level_of_detail(const Texture& texture, glm::vec2 dst_dx, glm::vec2 dst_dy);

/// GL_COMBINE with GL_INTERPOLATE on unit 1: tex1 * blend + tex0 * (1 - blend), per channel,
/// then GL_MODULATE by the primary color, then + secondary (separate specular), clamped 0..1.
glm::vec4 combine(const glm::vec4& tex0, const glm::vec4& tex1, float blend,
                  const glm::vec4& primary, const glm::vec4& secondary);

}  // namespace mmm::raster::detail

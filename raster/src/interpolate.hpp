#pragma once
// Attribute interpolation across a triangle (GL 1.5 §3.5.1, equation 3.6).
//
// The edge functions e0, e1, e2 at a pixel centre are, divided by the triangle's doubled area,
// its *screen-space* barycentric coordinates: e_i / area is the weight of vertex i.
//
// Depth is interpolated linearly in screen space (GL: "z_w is interpolated with the
// barycentrics of the window coordinates": eq. 3.6 without the w terms), with the exact integer
// edge functions of the snapped positions that coverage tests (rasterize.cpp):
//     z = (e0 z0 + e1 z1 + e2 z2) / area.
//
// Every other attribute a is perspective-correct (eq. 3.6): a/w and 1/w are linear in screen
// space, a is not, so
//     a = (Σ e_i a_i / w_i) / (Σ e_i / w_i),
// where the area cancels. Here e_i are the edge functions of the *unsnapped* window positions
// (fragment.cpp), in double: coverage and depth use the snapped fixed-point positions, but the
// 1/512-pixel snapping error would move an attribute by its gradient times 1/512, which under
// heavy minification is a tenth of a texel. mmm computes the weights
// λ_i = (e_i / w_i) / Σ_j (e_j / w_j) once per fragment and then, for each attribute,
// a = a0 + λ1 (a1 - a0) + λ2 (a2 - a0): the same value as λ0 a0 + λ1 a1 + λ2 a2 in exact
// arithmetic (the λ sum to 1), but in floating point it gives a *constant* attribute back
// exactly (a flat-lit face stays one colour, to the bit), where the weighted sum would wobble
// by an ulp because λ0 + λ1 + λ2 is rarely exactly 1.
//
// Precision: the snapped e_i < 2^51 convert to double exactly; depth is computed in double and
// rounded to float once. The weights are computed in double and rounded to float: 24 bits are
// plenty for colours and UVs, and the fixed operation order (no FMA, no reassociation) makes
// them the same everywhere.
#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace mmm::raster::detail {

struct PerspectiveWeights {
    float l0, l1, l2;
};

/// λ_i = (e_i / w_i) / Σ_j (e_j / w_j), in double, rounded to float once, into `out`. Returns
/// whether the sum was positive and finite (for a pixel whose ray meets the triangle's plane in
/// front of the eye it is: Σ e_j / w_j is the area times the interpolated 1/w).
inline bool perspective_weights(double e0, double e1, double e2, float inv_w0, float inv_w1, float inv_w2,
                                PerspectiveWeights& out)
{
    const double f0 = e0 * static_cast<double>(inv_w0);
    const double f1 = e1 * static_cast<double>(inv_w1);
    const double f2 = e2 * static_cast<double>(inv_w2);
    const double sum = f0 + f1 + f2;
    const double inv_sum = 1.0 / sum;  // an IEEE division, never an approximation
    out = {static_cast<float>(f0 * inv_sum), static_cast<float>(f1 * inv_sum), static_cast<float>(f2 * inv_sum)};
    return sum > 0.0 && std::isfinite(inv_sum);
}

inline glm::vec4 interpolate(const PerspectiveWeights& w, const glm::vec4& a0, const glm::vec4& a1, const glm::vec4& a2)
{
    return a0 + (a1 - a0) * w.l1 + (a2 - a0) * w.l2;
}
inline glm::vec3 interpolate(const PerspectiveWeights& w, const glm::vec3& a0, const glm::vec3& a1, const glm::vec3& a2)
{
    return a0 + (a1 - a0) * w.l1 + (a2 - a0) * w.l2;
}

}  // namespace mmm::raster::detail

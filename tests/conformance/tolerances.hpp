#pragma once
// How far mmm may be from Mesa, per scene, and why. Every allowance names its cause; the causes
// are measured and explained in tests/conformance/README.md ("Systematic differences").
#include <cstddef>
#include <string>

#include "mmm/raster/raster.hpp"

namespace mmm::conformance {

struct Tolerance {
    double softpipe_fail_percent;  ///< pixels differing by more than 1/255 from softpipe, in %
    double llvmpipe_fail_percent;  ///< the same against llvmpipe
    const char* reason;
};

/// Whether a textured material of `scene` samples with GL_LINEAR_MIPMAP_LINEAR.
inline bool uses_trilinear(const raster::Scene& scene) {
    for (const raster::Material& m : scene.materials) {  // the material's own sampler, or the scene's
        if (m.texture0 >= 0 && raster::unit_sampler(scene, &m, 0).filter == raster::Filter::trilinear) return true;
        if (m.texture1 >= 0 && raster::unit_sampler(scene, &m, 1).filter == raster::Filter::trilinear) return true;
    }
    return false;
}

inline Tolerance tolerance_for(const std::string& /*name*/, const raster::Scene& scene) {
    if (uses_trilinear(scene))
        return {15.0, 8.0,
                "mip selection: Mesa computes one λ per 2x2 quad from forward differences, softpipe "
                "with f = max(m_u, m_v) (the lower bound GL 1.5 §3.8.8 allows after eq. 3.17, half a "
                "level sharper at 45°, see MipSelection tests) and a fast log2; mmm computes eq. "
                "3.17 exactly per pixel. softpipe and llvmpipe differ from each other by as much "
                "(11.7% on texture_trilinear). Measured at most 10.5% / 5.3%"};
    return {2.0, 2.0,
            "±1/255 between two correct orders of the same float maths (GL 1.5 §2.1.1), rounding "
            "ties of the 8-bit conversion, and edge pixels whose centre lies on an edge (fill-rule "
            "ties, §3.5.1): the envelope softpipe and llvmpipe agree within, about 2% of the pixels. "
            "Measured at most 0.06% (material_bands)"};
}

}  // namespace mmm::conformance

namespace mmm::conformance {

/// Lines and points (lines_points_test.cpp): coverage mismatches in pixels, colours in %.
struct LineTolerance {
    std::size_t softpipe_coverage_pixels;
    std::size_t llvmpipe_coverage_pixels;
    double softpipe_fail_percent;
    double llvmpipe_fail_percent;
    const char* reason;
};

/// Measured 2026-12-24 (Mesa 22.3.6): README "Lines and points". llvmpipe implements the
/// diamond-exit rule; its differences from mmm's exact evaluation are single pixels moved to
/// the neighbouring row or column where a segment passes within rounding of a diamond's corner,
/// and one end fragment (GL 1.5 §3.4.1 allows each: a fragment within one pixel of the rule's,
/// a count within one). softpipe steps its lines its own way and differs from llvmpipe by as
/// much as from mmm (thousands of pixels, the same ones), so only its colours on the common
/// pixels and a loose coverage bound are asserted.
inline LineTolerance line_tolerance_for(const std::string& name) {
    if (name == "random_points")  // measured 12 / 0 pixels, 0.018% / 0%
        return {30, 0, 0.1, 0.1, "points: llvmpipe exact; softpipe puts 12 of 2000 points in a neighbouring pixel"};
    if (name == "lit_wire_sphere")  // measured 3349 / 10 pixels, 5.7% / 0.04%
        return {4500, 24, 8.0, 0.5,
                "lines: llvmpipe differs on 5 pixels moved by one (corner ties); softpipe's own line stepping"};
    return {8000, 16, 20.0, 0.5,  // random_segments: measured 6429 / 5 pixels, 16.2% / 0.029%
            "lines: llvmpipe differs on 2 pixels moved by one (corner ties) and 1 end fragment; softpipe's own "
            "line stepping"};
}

}  // namespace mmm::conformance

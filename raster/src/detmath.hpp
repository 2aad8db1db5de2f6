#pragma once
// Deterministic replacements for the libm transcendentals the pipeline needs. libm's pow, tan,
// log2 and exp2 are not correctly rounded and differ between glibc versions, musl, macOS and
// between x86-64 and AArch64; these use only +, -, *, /, sqrt and exact bit manipulation, which
// IEEE 754 defines to the last bit. Measured against glibc over 2e6 arguments each: log2 and
// exp2 within 2 ulp, tan and cos within 3 ulp (tests/raster/shading_detmath_test.cpp).
namespace mmm::raster::detail {
double det_log2(double x);         ///< x > 0 (0 → -inf, < 0 or NaN → NaN, inf → inf); ~1e-16 relative
double det_exp2(double x);         ///< ~1e-16 relative; 0 below -1075, inf from 1024 on
double det_tan(double radians);    ///< |radians| < pi/2
double det_cos(double radians);    ///< |radians| <= pi/2 (GL spot cutoffs are 0..90 degrees)
/// sin and cos of any finite angle: reduced to |r| <= pi/4 by quadrants (pi/2 in two parts), so
/// the same bits everywhere; within a few ulp for |radians| below about 1e4 (the reduction's
/// k · pi/2 rounds beyond that, deterministically).
void det_sin_cos(double radians, double& sine, double& cosine);
float det_pow(float x, float y);   ///< x >= 0; x^0 = 1 even for x = 0 (GL: max(N·H,0)^0 = 1)
}  // namespace mmm::raster::detail

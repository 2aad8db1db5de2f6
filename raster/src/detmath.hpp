#pragma once
// Deterministic replacements for the libm transcendentals the pipeline needs. libm's pow, tan,
// log2 and exp2 are not correctly rounded and differ between glibc versions, musl, macOS and
// between x86-64 and AArch64; these use only +, -, *, /, sqrt and exact bit manipulation, which
// IEEE 754 defines to the last bit.
namespace mmm::raster::detail {
double det_log2(double x);         ///< x > 0; accurate to ~1e-15 relative
double det_exp2(double x);         ///< accurate to ~1e-15 relative; 0 below -1074, inf above 1024
double det_tan(double radians);    ///< |radians| < pi/2
float det_pow(float x, float y);   ///< x >= 0; 0^0 = 1 (GL: max(N·H,0)^0 = 1)
}  // namespace mmm::raster::detail

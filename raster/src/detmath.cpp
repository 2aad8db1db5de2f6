// Deterministic log2, exp2, tan and pow.
//
// Why not libm: IEEE 754 fixes the result of +, -, *, / and sqrt to the last bit, but not of
// log, exp, pow or tan; glibc, musl, macOS and the AArch64 ports give different last bits, and
// one ulp in the specular exponent is enough to change an 8-bit pixel after rounding. Every
// function here uses only the exactly-defined operations plus exponent moves (bit masks and
// multiplications by powers of two, which are exact), evaluated in a fixed order. With -ffp-contract=off no
// compiler may fuse a*b+c, so the bits are the same everywhere.
//
// The method is the classic one (Cody & Waite argument reduction, then a short series on a
// small interval; see J.-M. Muller, "Elementary Functions", ch. 11, and fdlibm's e_log.c for
// the log(1+f) rearrangement). Accuracy is measured against libm in
// tests/raster/shading_detmath_test.cpp: within 2 ulp for log2 and exp2, 3 ulp for tan and cos.
#include "detmath.hpp"

// Bits are reinterpreted with __builtin_bit_cast (GCC 11+, Clang 9+), the builtin behind
// std::bit_cast, so standard libraries without std::bit_cast (emscripten 3.1.6) build this too.
#include <cmath>
#include <cstdint>
#include <limits>

#include "mmm/raster/raster.hpp"

namespace mmm::raster::detail {
namespace {

constexpr double k_inv_ln2 = 1.4426950408889634;         // 1/ln 2, rounded to nearest
constexpr double k_sqrt_half = 0.7071067811865476;       // sqrt(1/2), rounded
constexpr double k_pi_over_2_hi = 1.5707963267948966;    // pi/2 rounded to a double ...
constexpr double k_pi_over_2_lo = 6.123233995736766e-17; // ... and what the rounding lost
constexpr double k_pi_over_4 = 0.7853981633974483;

// x = m * 2^e with m in [1/2, 1), for finite x > 0: std::frexp by moving bits (an inline mask
// instead of a library call; subnormals are first scaled by 2^54, exactly).
double split_exponent(double x, int& e)
{
    constexpr std::uint64_t k_mantissa_bits = (std::uint64_t{1} << 52) - 1;
    int bias = 1022;
    if (x < std::numeric_limits<double>::min()) {
        x *= 0x1p54;
        bias += 54;
    }
    const auto bits = __builtin_bit_cast(std::uint64_t, x);
    e = static_cast<int>(bits >> 52) - bias;
    return __builtin_bit_cast(double, (bits & k_mantissa_bits) | (std::uint64_t{1022} << 52));
}

// y * 2^n, rounded once (exactly when the result is a normal number).
double scale_by_power_of_two(double y, int n)
{
    if (n < -1022 || n > 1023)
        return std::ldexp(y, n);  // rare: subnormal or overflowing results
    return y * __builtin_bit_cast(double, static_cast<std::uint64_t>(n + 1023) << 52);
}

// ln(1 + f) for f in [sqrt(1/2) - 1, sqrt(2) - 1].
// With s = f / (2 + f), 1 + f = (1 + s) / (1 - s), so ln(1 + f) = 2 atanh(s)
// = 2s + 2s^3/3 + 2s^5/5 + ...; |s| <= 0.1716, s^2 <= 0.0295, and 11 terms of the series in
// s^2 are below 2^-60 relative. Since 2s = f - s*f (algebra on s's definition), the result is
// written f - s*(f - R): f is exact and the correction is at most 0.17*f, so its rounding error
// barely reaches the result (fdlibm's trick).
double log1p_reduced(double f)
{
    const double s = f / (2.0 + f);
    const double z = s * s;
    // R = 2z/3 + 2z^2/5 + ... + 2z^11/23, Horner from the smallest term.
    double r = 2.0 / 23.0;
    r = 2.0 / 21.0 + z * r;
    r = 2.0 / 19.0 + z * r;
    r = 2.0 / 17.0 + z * r;
    r = 2.0 / 15.0 + z * r;
    r = 2.0 / 13.0 + z * r;
    r = 2.0 / 11.0 + z * r;
    r = 2.0 / 9.0 + z * r;
    r = 2.0 / 7.0 + z * r;
    r = 2.0 / 5.0 + z * r;
    r = 2.0 / 3.0 + z * r;
    r = z * r;
    return f - s * (f - r);
}

// 2^r for |r| <= 1/2: the Taylor series of e^(r ln 2), coefficients (ln 2)^k / k! rounded to
// double (computed once with 200-bit arithmetic). 0.5^15 (ln 2)^15 / 15! < 2^-62: 15 terms.
double exp2_reduced(double r)
{
    double p = 3.1324367070884287e-15;  // k = 15
    p = 6.778726354822545e-14 + r * p;
    p = 1.3691488853904128e-12 + r * p;
    p = 2.5678435993488206e-11 + r * p;
    p = 4.4455382718708116e-10 + r * p;
    p = 7.054911620801123e-09 + r * p;
    p = 1.01780860092397e-07 + r * p;
    p = 1.321548679014431e-06 + r * p;
    p = 1.5252733804059841e-05 + r * p;
    p = 0.0001540353039338161 + r * p;
    p = 0.0013333558146428443 + r * p;
    p = 0.009618129107628477 + r * p;
    p = 0.05550410866482158 + r * p;
    p = 0.24022650695910072 + r * p;
    p = 0.6931471805599453 + r * p;  // k = 1: ln 2
    return 1.0 + r * p;              // the 1 last, so p's rounding is scaled down by |r|
}

// sin x and cos x for |x| <= pi/4 by their Taylor series in nested form,
// sin x = x (1 - x^2/(2*3) (1 - x^2/(4*5) (1 - ...))), cos x = 1 - x^2/(1*2) (1 - x^2/(3*4) ...):
// each level only divides by a small integer. Ten levels leave a remainder below 2^-60.
double sin_reduced(double x)
{
    const double x2 = x * x;
    double p = 1.0;
    for (int k = 20; k >= 2; k -= 2)
        p = 1.0 - x2 / static_cast<double>(k * (k + 1)) * p;
    return x * p;
}

double cos_reduced(double x)
{
    const double x2 = x * x;
    double p = 1.0;
    for (int k = 19; k >= 1; k -= 2)
        p = 1.0 - x2 / static_cast<double>(k * (k + 1)) * p;
    return p;
}

// The same two kernels, shortened for det_pow whose result is only a float: six terms of the
// atanh series (remainder below 2^-39 relative) and ten of the exp2 series (below 2^-42).
// About 40 % fewer dependent multiply-adds on the per-vertex specular path.
double log2_of_float(float x)  // finite x > 0: every float is a normal double
{
    int e = 0;
    double m = split_exponent(static_cast<double>(x), e);
    if (m < k_sqrt_half) {
        m *= 2.0;
        --e;
    }
    const double f = m - 1.0;
    const double s = f / (2.0 + f);
    const double z = s * s;
    double r = 2.0 / 13.0;
    r = 2.0 / 11.0 + z * r;
    r = 2.0 / 9.0 + z * r;
    r = 2.0 / 7.0 + z * r;
    r = 2.0 / 5.0 + z * r;
    r = 2.0 / 3.0 + z * r;
    r = z * r;
    return static_cast<double>(e) + (f - s * (f - r)) * k_inv_ln2;
}

double exp2_to_float_range(double x)  // 2^x where only its float rounding matters
{
    if (x >= 128.0)
        return std::numeric_limits<double>::infinity();  // beyond FLT_MAX
    if (x < -151.0)
        return 0.0;  // below half the smallest float subnormal: rounds to 0
    const double n = std::floor(x + 0.5);
    const double r = x - n;
    double p = 7.054911620801123e-09;  // k = 10
    p = 1.01780860092397e-07 + r * p;
    p = 1.321548679014431e-06 + r * p;
    p = 1.5252733804059841e-05 + r * p;
    p = 0.0001540353039338161 + r * p;
    p = 0.0013333558146428443 + r * p;
    p = 0.009618129107628477 + r * p;
    p = 0.05550410866482158 + r * p;
    p = 0.24022650695910072 + r * p;
    p = 0.6931471805599453 + r * p;
    return scale_by_power_of_two(1.0 + r * p, static_cast<int>(n));  // n in [-151, 128]: exact
}

}  // namespace

double det_log2(double x)
{
    if (std::isnan(x) || x < 0.0)
        return std::numeric_limits<double>::quiet_NaN();
    if (x == 0.0)
        return -std::numeric_limits<double>::infinity();
    if (std::isinf(x))
        return x;
    // x = m * 2^e exactly, m in [1/2, 1) (split_exponent normalises subnormals). Moving m into
    // [sqrt(1/2), sqrt(2)) centres the reduced argument on 1, so |log2 m| <= 1/2.
    int e = 0;
    double m = split_exponent(x, e);
    if (m < k_sqrt_half) {
        m *= 2.0;  // exact
        --e;
    }
    const double f = m - 1.0;  // exact: m is within a factor 2 of 1 (Sterbenz lemma)
    return static_cast<double>(e) + log1p_reduced(f) * k_inv_ln2;
}

double det_exp2(double x)
{
    if (std::isnan(x))
        return x;
    if (x >= 1024.0)
        return std::numeric_limits<double>::infinity();
    if (x < -1075.0)
        return 0.0;
    // x = n + r with n an integer and |r| <= 1/2; r = x - n is exact because n is x rounded to
    // an integer (both share x's exponent range, Sterbenz again). 2^x = 2^r * 2^n, and the
    // scaling by 2^n is exact except where the result is subnormal, where it rounds once.
    const double n = std::floor(x + 0.5);
    const double r = x - n;
    return scale_by_power_of_two(exp2_reduced(r), static_cast<int>(n));
}

double det_tan(double radians)
{
    const double a = std::fabs(radians);
    double t = 0.0;
    if (a <= k_pi_over_4) {
        t = sin_reduced(a) / cos_reduced(a);
    } else {
        // tan a = cot(pi/2 - a). pi/2 - a is computed from pi/2 split in two doubles: the
        // first subtraction is exact (a is within a factor 2 of pi/2), so the only rounding is
        // in adding the low part, and the complement keeps full relative precision near pi/2.
        const double c = (k_pi_over_2_hi - a) + k_pi_over_2_lo;
        t = cos_reduced(c) / sin_reduced(c);
    }
    return radians < 0.0 ? -t : t;
}

double det_cos(double radians)
{
    const double a = std::fabs(radians);
    if (a <= k_pi_over_4)
        return cos_reduced(a);
    // cos a = sin(pi/2 - a), with the complement taken as in det_tan.
    const double c = (k_pi_over_2_hi - a) + k_pi_over_2_lo;
    return sin_reduced(c);
}

void det_sin_cos(double radians, double& sine, double& cosine)
{
    // radians = k pi/2 + r with k the nearest integer, r = (radians - k hi) - k lo.
    const double k = std::floor(radians / k_pi_over_2_hi + 0.5);
    const double r = (radians - k * k_pi_over_2_hi) - k * k_pi_over_2_lo;
    const double s = sin_reduced(r), c = cos_reduced(r);
    const double quadrant = k - 4.0 * std::floor(k / 4.0);  // k mod 4, exact: 0, 1, 2 or 3
    if (quadrant == 0.0) { sine = s; cosine = c; }
    else if (quadrant == 1.0) { sine = c; cosine = -s; }
    else if (quadrant == 2.0) { sine = -s; cosine = -c; }
    else { sine = -c; cosine = s; }
}

float det_pow(float x, float y)
{
    // GL (§2.14.1) needs x^0 = 1 even for x = 0: a shininess of 0 gives a constant specular.
    if (y == 0.0f)
        return 1.0f;
    if (std::isnan(x) || std::isnan(y) || x < 0.0f)
        return std::numeric_limits<float>::quiet_NaN();
    if (x == 0.0f)
        return y > 0.0f ? 0.0f : std::numeric_limits<float>::infinity();
    if (x == 1.0f)
        return 1.0f;
    if (std::isinf(x))
        return y > 0.0f ? x : 0.0f;
    // x^y = 2^(y log2 x), in double with the float-accuracy kernels: their relative errors
    // below 2^-39 make an absolute error under 2^-31 in an exponent that is at most ~150 in
    // magnitude wherever the result is a nonzero float, i.e. a relative error of the result
    // about 2^7 times below float's half ulp; the final rounding to float is then nearly
    // always the correctly rounded x^y (measured in the tests against libm in double).
    const double exponent = static_cast<double>(y) * log2_of_float(x);
    return static_cast<float>(exp2_to_float_range(exponent));
}

}  // namespace mmm::raster::detail

namespace mmm::raster {

glm::mat3 texture_matrix_trs(glm::vec2 offset, float radians, glm::vec2 scale)
{
    // T · R · S on (s, t, 1): rows (c sx, -s sy, ox) and (s sx, c sy, oy), each entry computed in
    // double and rounded once. glm's mat3 is column-major: m[column][row].
    double sine = 0.0, cosine = 1.0;
    detail::det_sin_cos(static_cast<double>(radians), sine, cosine);
    const double sx = scale.x, sy = scale.y;
    glm::mat3 m(1.0f);
    m[0][0] = static_cast<float>(cosine * sx);
    m[1][0] = static_cast<float>(-sine * sy);
    m[2][0] = offset.x;
    m[0][1] = static_cast<float>(sine * sx);
    m[1][1] = static_cast<float>(cosine * sy);
    m[2][1] = offset.y;
    return m;
}

float pow_deterministic(float x, float y)
{
    return detail::det_pow(x, y);
}

}  // namespace mmm::raster

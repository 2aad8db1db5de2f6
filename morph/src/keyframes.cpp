// sample_keys: display frame f of an animation authored at S keys per second and played at D
// frames per second shows key time f·S/D. With integral rates that is a fraction p/q of
// integers, so the key index and the local t come from exact integer division: at 10 → 60 FPS
// frame 6k is key k with t = 0, never key k-1 with t = 0.99999994.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "mmm/morph/morph.hpp"

namespace mmm::morph {
namespace {

constexpr float k_largest_below_one = 1.0f - 0x1p-24f;

/// The float nearest to num / den (ties to even), for 0 ≤ num < den < 2^32: long division to
/// 24 significant bits, then round on the remainder. One rounding, like an IEEE division.
float correctly_rounded_ratio(std::uint64_t num, std::uint64_t den) {
    if (num == 0) return 0.0f;
    int shift = 0;  // smallest shift with num·2^shift ≥ den·2^23, so the quotient is in [2^23, 2^24)
    while ((num << shift) < (den << 23)) ++shift;
    const std::uint64_t scaled = num << shift;
    std::uint64_t quotient = scaled / den;
    const std::uint64_t remainder = scaled % den;
    // Round to nearest, ties to even. The quotient may become 2^24, which is still exact.
    if (2 * remainder > den || (2 * remainder == den && (quotient & 1) != 0)) ++quotient;
    return std::ldexp(static_cast<float>(quotient), -shift);  // exact power-of-two scaling
}

/// The floor of a key time, held as what the end modes need of it: `saturated` is its value
/// clamped to the int64 range (enough to clamp to the first or last key: a value past either end
/// stays past it), `modulo` its floor modulo the key count (enough to loop). The exact value can
/// need 63 + 31 bits, more than any integer type every compiler has (32-bit targets have no
/// __int128), so it is never formed.
struct WholeKeys {
    std::int64_t saturated = 0;
    std::uint64_t modulo = 0;
};

/// Turns a key position (whole keys + fraction t) into a sample, applying the end mode.
KeySample place(WholeKeys whole, float t, std::size_t key_count, EndMode end) {
    const std::size_t last = key_count - 1;
    if (end == EndMode::loop) {
        const auto k = static_cast<std::size_t>(whole.modulo);
        return {k, (k + 1) % key_count, t};
    }
    if (whole.saturated < 0) return {0, std::min<std::size_t>(1, last), 0.0f};
    if (static_cast<std::uint64_t>(whole.saturated) >= last) return {last, last, 0.0f};
    const auto k = static_cast<std::size_t>(whole.saturated);
    return {k, k + 1, t};
}

/// x modulo m, rounded towards minus infinity (so frame -1 is the end of a loop), for m ≥ 1.
std::uint64_t floor_modulo(std::int64_t x, std::uint64_t m) {
    if (x >= 0) return static_cast<std::uint64_t>(x) % m;
    // -(x + 1) is representable for every negative x, INT64_MIN included.
    const std::uint64_t below = static_cast<std::uint64_t>(-(x + 1)) % m;  // (-x - 1) mod m
    return m - 1 - below;
}

bool is_small_integer(double rate) {
    return rate == std::floor(rate) && rate < 2147483648.0;
}

KeySample sample_integral(std::int64_t frame, std::size_t key_count, std::uint64_t source,
                          std::uint64_t display, EndMode end) {
    const std::uint64_t common = std::gcd(source, display);
    const std::uint64_t p = source / common, q = display / common;  // key time = frame · p / q
    // frame = a·q + r with 0 ≤ r < q, so frame·p/q = a·p + (r·p)/q, and r·p < 2^62 fits.
    const auto signed_q = static_cast<std::int64_t>(q);
    std::int64_t a = frame / signed_q;
    if (frame % signed_q < 0) --a;  // C++ truncates toward zero; we want the floor
    const std::uint64_t r = static_cast<std::uint64_t>(frame - a * signed_q);
    const std::uint64_t b = r * p / q, remainder = r * p % q;  // 0 ≤ b < p, 0 ≤ remainder < q
    WholeKeys whole;
    std::int64_t ap = 0;
    if (__builtin_mul_overflow(a, static_cast<std::int64_t>(p), &ap) ||
        __builtin_add_overflow(ap, static_cast<std::int64_t>(b), &whole.saturated)) {
        whole.saturated = a < 0 ? INT64_MIN : INT64_MAX;  // far past one end: the clamp is the same
    }
    // (a·p + b) mod n from the parts: the product is below n · p < n · 2^31, which fits for any
    // key count up to 2^33 (more meshes than an address space holds).
    const std::uint64_t n = key_count;
    whole.modulo = (floor_modulo(a, n) * (p % n) % n + b % n) % n;
    // A remainder within 2^-25 of q rounds to 1.0f; the sample is still before the next key.
    const float t = std::min(correctly_rounded_ratio(remainder, q), k_largest_below_one);
    return place(whole, t, key_count, end);
}

KeySample sample_fractional(std::int64_t frame, std::size_t key_count, double source_fps, double display_fps,
                            EndMode end) {
    // (f · S) / D: two roundings, each ≤ 2^-53 relative, whatever the size of f.
    const double time = static_cast<double>(frame) * source_fps / display_fps;
    if (!std::isfinite(time)) return {};
    double whole = std::floor(time);
    double fraction = time - whole;  // exact: whole and time share their leading bits
    // 29.97 → 59.94 FPS and the like: a key time that is an integer up to rounding is one.
    const double nearest = std::round(time);
    if (std::fabs(time - nearest) <= std::fabs(time) * 0x1p-40) {
        whole = nearest;
        fraction = 0.0;
    }
    const float t = std::min(static_cast<float>(fraction), k_largest_below_one);
    if (std::fabs(whole) >= 0x1p62) return {};  // beyond any int64 frame count at sane rates
    const auto whole_keys = static_cast<std::int64_t>(whole);
    return place({whole_keys, floor_modulo(whole_keys, key_count)}, t, key_count, end);
}

}  // namespace

KeySample sample_keys(std::int64_t frame, std::size_t key_count, double source_fps, double display_fps,
                      EndMode end) {
    const bool rates_valid =
        std::isfinite(source_fps) && std::isfinite(display_fps) && source_fps > 0.0 && display_fps > 0.0;
    if (key_count == 0 || !rates_valid) return {};
    if (is_small_integer(source_fps) && is_small_integer(display_fps)) {
        return sample_integral(frame, key_count, static_cast<std::uint64_t>(source_fps),
                               static_cast<std::uint64_t>(display_fps), end);
    }
    return sample_fractional(frame, key_count, source_fps, display_fps, end);
}

}  // namespace mmm::morph

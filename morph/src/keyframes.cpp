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

__extension__ typedef __int128 Int128;  // frame · p needs up to 63 + 31 bits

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

/// Turns a key position (whole keys + fraction t) into a sample, applying the end mode.
/// `whole` is the floor of the key time; it can be any integer, negative or far past the end.
template <typename Integer>
KeySample place(Integer whole, float t, std::size_t key_count, EndMode end) {
    const auto count = static_cast<Integer>(key_count);
    const std::size_t last = key_count - 1;
    if (end == EndMode::loop) {
        Integer key = whole % count;
        if (key < 0) key += count;  // floor modulo, so frame -1 is the end of the loop
        const auto k = static_cast<std::size_t>(key);
        return {k, (k + 1) % key_count, t};
    }
    if (whole < 0) return {0, std::min<std::size_t>(1, last), 0.0f};
    if (whole >= static_cast<Integer>(last)) return {last, last, 0.0f};
    const auto k = static_cast<std::size_t>(whole);
    return {k, k + 1, t};
}

bool is_small_integer(double rate) {
    return rate == std::floor(rate) && rate < 2147483648.0;
}

KeySample sample_integral(std::int64_t frame, std::size_t key_count, std::uint64_t source,
                          std::uint64_t display, EndMode end) {
    const std::uint64_t common = std::gcd(source, display);
    const std::uint64_t p = source / common, q = display / common;  // key time = frame · p / q
    const Int128 numerator = static_cast<Int128>(frame) * static_cast<Int128>(p);
    const auto denominator = static_cast<Int128>(q);
    Int128 whole = numerator / denominator;    // C++ truncates toward zero ...
    if (numerator % denominator < 0) --whole;  // ... we want the floor
    const auto remainder = static_cast<std::uint64_t>(numerator - whole * denominator);  // 0 ≤ r < q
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
    return place(static_cast<std::int64_t>(whole), t, key_count, end);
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

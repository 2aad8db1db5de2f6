#pragma once
// The bodies of the three hot loops, written once. dispatch.cpp compiles each of them into one
// function per instruction set by inlining it into a function with that `target` attribute;
// the vectoriser then uses that set's registers. Nothing here may depend on the vector width:
// every element is computed by the same correctly rounded IEEE operations in the same order
// (-ffp-contract=off forbids fusing them into the FMAs that AVX2 and AVX-512 make available,
// and there are no reductions), so every build gives the same bits.
// Bits are reinterpreted with __builtin_bit_cast (GCC 11+, Clang 9+), the builtin behind
// std::bit_cast, so standard libraries without std::bit_cast (emscripten 3.1.6) build this too.
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace mmm::morph::detail::loops {

/// out[i] = float(double(a[i]) + (double(b[i]) - double(a[i])) * t): the interior branch of
/// lerp_exact (see lerp.cpp for why double).
[[gnu::always_inline]] inline void lerp_interior(const float* a, const float* b, double t, float* out,
                                                 std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double from = a[i];
        const double to = b[i];
        out[i] = static_cast<float>(from + (to - from) * t);
    }
}

/// `keep ? value : otherwise` on the bit patterns. With an ordinary ?: GCC 12 notices that
/// x / 1.0f is x, sinks the divisions into a branch, and then will not vectorise a loop with a
/// (trapping) division under a condition. Integer masks give it nothing to sink.
[[gnu::always_inline]] inline float select_bits(bool keep, float value, float otherwise) {
    const std::uint32_t mask = 0u - static_cast<std::uint32_t>(keep);
    return __builtin_bit_cast(float, (__builtin_bit_cast(std::uint32_t, value) & mask) |
                                (__builtin_bit_cast(std::uint32_t, otherwise) & ~mask));
}

/// n / sqrt(n·n) for the `count` normals at `f` (3 floats each), in place.
[[gnu::always_inline]] inline void renormalize_range(float* f, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
        const float x = f[3 * i], y = f[3 * i + 1], z = f[3 * i + 2];
        // GL 1.5 §2.11.3 (Normal Transformation) normalises as n / ‖n‖ without saying how it is
        // rounded; ours is specified to the last bit so that anyone can reproduce it: the squared
        // length summed x, y, z in that order in float, then a correctly rounded sqrt and three
        // correctly rounded divisions (not one reciprocal and three products: x · (1/s) ≠ x / s).
        const float length_squared = x * x + y * y + z * z;
        // n·n == 0 (the zero vector, or components so small that their squares underflow) or
        // inf/NaN: there is no direction to recover, so divide by 1, which keeps the vector.
        const bool usable = (length_squared > 0.0f) & (length_squared <= FLT_MAX);
        const float divisor = select_bits(usable, std::sqrt(length_squared), 1.0f);
        f[3 * i] = x / divisor;
        f[3 * i + 1] = y / divisor;
        f[3 * i + 2] = z / divisor;
    }
}

/// sum[i] += w · (double(to[i]) − from[i]) for 0 ≤ i < n: one blend-shape target's term.
[[gnu::always_inline]] inline void add_term(double* sum, const float* to, const double* from, double weight,
                                            std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) sum[i] += weight * (static_cast<double>(to[i]) - from[i]);
}

}  // namespace mmm::morph::detail::loops

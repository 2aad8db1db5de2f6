// The exact lerp and the two loops every morph path is made of.
//
// Why double: a float a + (b - a) * t rounds b - a, so at t = 1 it returns a + fl(b - a), which
// is not b for about a third of float pairs, and fl(b - a) overflows when a and b are large with
// opposite signs. Widening to double makes b - a exact whenever the exponents of a and b are
// within 29 of each other and keeps the rounding error of every intermediate 2^29 times smaller
// than a float ulp, so one final rounding to float lands on the right side of b (proof in
// morph/README.md). Each step is a single correctly rounded IEEE operation, hence monotonic.
#include "kernels.hpp"

namespace mmm::morph {

float lerp_exact(float a, float b, float t) {
    if (t == 0.0f) return a;  // copies: keeps -0.0f and NaN payloads bit for bit
    if (t == 1.0f) return b;
    const double ad = a;
    return static_cast<float>(ad + (static_cast<double>(b) - ad) * static_cast<double>(t));
}

void lerp_exact(std::span<const float> a, std::span<const float> b, float t, std::span<float> out) {
    const std::size_t n = std::min({a.size(), b.size(), out.size()});
    if (t == 0.0f || t == 1.0f) {
        const float* endpoint = t == 0.0f ? a.data() : b.data();
        if (endpoint != out.data()) std::copy_n(endpoint, n, out.data());  // out may be a or b itself
    } else {
        detail::lerp_interior(a.data(), b.data(), static_cast<double>(t), out.data(), n);
    }
}

void renormalize(std::span<glm::vec3> normals) {
    detail::renormalize_range(normals.data(), normals.size());
}

namespace detail {

int resolve_threads(int requested, std::size_t vertex_count) {
    constexpr std::size_t k_min_vertices_per_thread = 32768;
    if (vertex_count < 2 || requested == 1) return 1;
    if (requested > 1)
        return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(requested), vertex_count));
    const auto hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t useful = std::max<std::size_t>(1, vertex_count / k_min_vertices_per_thread);
    return static_cast<int>(std::min<std::size_t>(hardware, useful));
}

}  // namespace detail
}  // namespace mmm::morph

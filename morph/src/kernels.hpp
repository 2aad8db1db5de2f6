#pragma once
// Internal building blocks of the morph kernel: flat float views of a Frame, the interior lerp
// loop, the renormalisation loop and the fixed thread partition. Not installed.
#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <system_error>
#include <thread>
#include <vector>

#include "mmm/morph/morph.hpp"

// The two hot loops are compiled three times on x86-64: for the baseline (SSE2), for AVX2 and for
// AVX-512F, picked once at load time by the CPU (GCC/Clang function multiversioning). Every
// version performs the same correctly rounded IEEE operations in the same order (-ffp-contract=off
// forbids fusing into the FMAs that AVX2/AVX-512 targets make available, and GCC emits no
// approximate reciprocals without -ffast-math), so the choice changes the speed, never a bit; the
// golden tests pass on each (checked by running them under qemu-x86_64 -cpu qemu64 for SSE2, and
// natively on an AVX-512 machine). AVX-512 is worth its clone: on the build machine (AMD EPYC, AVX-512F) the
// division- and sqrt-bound renormalisation of 1 M normals drops from 1.55 to 1.15 ms and the
// in-cache lerp from 0.21 to 0.13 ns per float (tools/bench/bench_morph).
// The attribute goes on the definitions only: callers see a plain function (the ifunc symbol).
#if defined(__x86_64__) && defined(__GNUC__) && defined(__linux__) && !defined(MMM_MORPH_NO_CLONES)
#define MMM_MORPH_HOT_LOOP __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define MMM_MORPH_HOT_LOOP
#endif

namespace mmm::morph::detail {

static_assert(sizeof(glm::vec2) == 2 * sizeof(float) && sizeof(glm::vec3) == 3 * sizeof(float) &&
                  sizeof(glm::vec4) == 4 * sizeof(float),
              "glm vectors must be tightly packed floats: the kernels see attributes as float spans");

/// The floats of one attribute array (glm vectors are contiguous floats).
template <typename Vec>
std::span<const float> floats_of(const std::vector<Vec>& v) {
    return {reinterpret_cast<const float*>(v.data()), v.size() * Vec::length()};
}
template <typename Vec>
std::span<float> floats_of(std::vector<Vec>& v) {
    return {reinterpret_cast<float*>(v.data()), v.size() * Vec::length()};
}

/// The four attribute arrays of a frame as float spans, in flatten_attributes order.
inline std::array<std::span<const float>, 4> attribute_floats(const Frame& f) {
    return {floats_of(f.positions), floats_of(f.normals), floats_of(f.texcoords), floats_of(f.colors)};
}
inline std::array<std::span<float>, 4> attribute_floats(Frame& f) {
    return {floats_of(f.positions), floats_of(f.normals), floats_of(f.texcoords), floats_of(f.colors)};
}

/// out[i] = float(double(a[i]) + (double(b[i]) - double(a[i])) * t) for 0 ≤ i < n: the interior
/// branch of lerp_exact (the caller has handled t == 0 and t == 1). Each operation is one
/// correctly rounded IEEE double operation; no two are fused (-ffp-contract=off) and there is
/// no reduction, so a vector loop computes exactly what the scalar loop computes.
void lerp_interior(const float* a, const float* b, double t, float* out, std::size_t n);

/// n / sqrt(n·n) for normals[0..count), in place; see mmm::morph::renormalize.
void renormalize_range(glm::vec3* normals, std::size_t count);

/// How many threads MorphOptions::threads means for `vertex_count` vertices.
int resolve_threads(int requested, std::size_t vertex_count);

/// Calls work(begin, end) on a fixed partition of [0, count) into `threads` contiguous ranges:
/// range k has count/threads vertices, plus one for the first count % threads ranges. Range 0
/// runs on the calling thread. The partition only decides who computes an element, never how,
/// so the results cannot depend on it. If a thread cannot be started its range runs here.
template <typename Work>
void run_partitioned(std::size_t count, int threads, const Work& work) {
    const auto parts = static_cast<std::size_t>(std::max(threads, 1));
    if (parts <= 1 || count < 2) {
        work(std::size_t{0}, count);
        return;
    }
    const std::size_t quotient = count / parts, remainder = count % parts;
    auto begin_of = [&](std::size_t k) { return k * quotient + std::min(k, remainder); };
    std::vector<std::thread> workers;
    workers.reserve(parts - 1);
    for (std::size_t k = 1; k < parts; ++k) {
        try {
            workers.emplace_back(work, begin_of(k), begin_of(k + 1));
        } catch (const std::system_error&) {
            work(begin_of(k), begin_of(k + 1));
        }
    }
    work(begin_of(0), begin_of(1));
    for (auto& worker : workers) worker.join();
}

}  // namespace mmm::morph::detail

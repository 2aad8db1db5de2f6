#pragma once
// Internal building blocks of the morph kernel: flat float views of a Frame, the hot loops (through
// the table of the instruction set in use) and the fixed thread partition. Not installed.
#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <system_error>
#include <thread>
#include <vector>

#include "mmm/morph/morph.hpp"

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

/// The hot loops of one instruction set (dispatch.cpp builds one table per set).
struct KernelTable {
    /// out[i] = float(double(a[i]) + (double(b[i]) - double(a[i])) * t) for 0 ≤ i < n: the
    /// interior branch of lerp_exact (the caller has handled t == 0 and t == 1).
    void (*lerp_interior)(const float* a, const float* b, double t, float* out, std::size_t n);
    /// n / sqrt(n·n) for normals[0..count), in place; see mmm::morph::renormalize.
    void (*renormalize_range)(glm::vec3* normals, std::size_t count);
    /// sum[i] += w · (double(to[i]) − from[i]) for 0 ≤ i < n: one blend-shape target's term.
    void (*add_term)(double* sum, const float* to, const double* from, double weight, std::size_t n);
};

/// The table in use: chosen at the first call (see kernel_isa in morph.hpp), then fixed unless
/// use_kernel_isa switches it.
const KernelTable& active_kernels();

/// The set `widest` capped by the value of MMM_MAX_ISA (`cap`; null or empty: no cap; a name
/// parse_kernel_isa does not know caps at baseline).
KernelIsa choose_kernel_isa(KernelIsa widest, const char* cap);

inline void lerp_interior(const float* a, const float* b, double t, float* out, std::size_t n) {
    active_kernels().lerp_interior(a, b, t, out, n);
}
inline void renormalize_range(glm::vec3* normals, std::size_t count) {
    active_kernels().renormalize_range(normals, count);
}
inline void add_term(double* sum, const float* to, const double* from, double weight, std::size_t n) {
    active_kernels().add_term(sum, to, from, weight, n);
}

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

// blend_shapes: glTF 2.0 morph targets (glTF 2.0 specification, section "Morph Targets"): the shape is
// base + Σ wᵢ·(targetᵢ − base). Our targets are full meshes, so the deltas are formed here.
// Every term and the running sum are doubles and the sum is rounded to float once at the end,
// in target order: a fixed sequence of correctly rounded operations, the same on every machine.
#include <array>

#include "kernels.hpp"

namespace mmm::morph {
namespace {

struct WeightedTarget {
    const Frame* frame;
    double weight;
};

/// Floats per chunk: the double accumulator (2 KiB) stays in L1 while every target streams by.
constexpr std::size_t k_chunk_floats = 256;

/// out[i] = float(base[i] + Σ w·(target[i] − base[i])) for the floats [begin, end) of one attribute.
template <typename Vec>
void blend_floats(std::vector<Vec> Frame::*attribute, const Frame& base,
                  std::span<const WeightedTarget> targets, Frame& out, std::size_t begin, std::size_t end) {
    const float* from = detail::floats_of(base.*attribute).data();
    float* result = detail::floats_of(out.*attribute).data();
    std::array<double, k_chunk_floats> from_wide, sum;  // base converted once per chunk, not per target
    for (std::size_t chunk = begin; chunk < end; chunk += k_chunk_floats) {
        const std::size_t n = std::min(k_chunk_floats, end - chunk);
        for (std::size_t i = 0; i < n; ++i) sum[i] = from_wide[i] = from[chunk + i];
        for (const WeightedTarget& target : targets) {
            const float* to = detail::floats_of(target.frame->*attribute).data() + chunk;
            detail::add_term(sum.data(), to, from_wide.data(), target.weight, n);
        }
        for (std::size_t i = 0; i < n; ++i) result[chunk + i] = static_cast<float>(sum[i]);
    }
}

template <typename Vec>
void blend_vertices(std::vector<Vec> Frame::*attribute, const Frame& base,
                    std::span<const WeightedTarget> targets, Frame& out, std::size_t begin, std::size_t end) {
    if ((out.*attribute).empty()) return;  // the frames lack this attribute
    constexpr std::size_t k = Vec::length();
    blend_floats(attribute, base, targets, out, k * begin, k * end);
}

/// Every attribute of vertices [begin, end), then their normals renormalised.
void blend_range(const Frame& base, std::span<const WeightedTarget> targets, const MorphOptions& options,
                 Frame& out, std::size_t begin, std::size_t end) {
    blend_vertices(&Frame::positions, base, targets, out, begin, end);
    blend_vertices(&Frame::normals, base, targets, out, begin, end);
    if (options.morph_texcoords) blend_vertices(&Frame::texcoords, base, targets, out, begin, end);
    blend_vertices(&Frame::colors, base, targets, out, begin, end);
    if (options.renormalize_normals && !out.normals.empty()) {
        detail::renormalize_range(out.normals.data() + begin, end - begin);
    }
}

}  // namespace

void blend_shapes_into(const Frame& base, std::span<const Frame> targets, std::span<const float> weights,
                       const MorphOptions& options, Frame& out) {
    std::vector<WeightedTarget> active;
    for (std::size_t i = 0; i < std::min(targets.size(), weights.size()); ++i) {
        if (weights[i] != 0.0f) active.push_back({&targets[i], static_cast<double>(weights[i])});
    }
    if (active.empty()) {
        out = base;  // copy assignment reuses out's storage
        return;
    }
    // One target: the same sum as the general case, except that w = 1 is the target exactly.
    if (active.size() == 1) {
        morph_into(base, *active[0].frame, static_cast<float>(active[0].weight), options, out);
        return;
    }
    out = base;  // right sizes and indices; texcoords stay base's unless morphed
    const std::size_t n = base.vertex_count();
    detail::run_partitioned(n, detail::resolve_threads(options.threads, n),
                            [&](std::size_t begin, std::size_t end) {
                                blend_range(base, active, options, out, begin, end);
                            });
}

Frame blend_shapes(const Frame& base, std::span<const Frame> targets, std::span<const float> weights,
                   const MorphOptions& options) {
    Frame out;
    blend_shapes_into(base, targets, weights, options, out);
    return out;
}

}  // namespace mmm::morph

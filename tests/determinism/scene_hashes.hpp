#pragma once
// The work whose bits the determinism matrix compares: morph the stored frames, draw them, hash
// every result buffer. The host tool runs it on the freshly loaded scene (the reference) and
// the driver runs it on the dump, with every compiler, optimisation level, thread count and CPU.
#include "scene_dump.hpp"

namespace mmm::determinism {

/// The vertex arrays that are drawn: A, morph(A, B, t) or blend_shapes(A, targets, weights).
[[nodiscard]] morph::Frame morphed_frame(const SceneDump& dump, float t, float weight_scale, int threads);

/// FNV-1a 64 over positions, normals, texcoords, colours and indices (counts first).
[[nodiscard]] std::uint64_t hash_frame(const morph::Frame& frame);

/// The morph at a fixed set of factors, hashed in sequence: t = -2/8, -1/8, 0, 1/8, ..., 10/8
/// for lerp (both exact ends and extrapolation), the weights scaled by 0, 1/4, ..., 6/4 for
/// blend shapes. Covers the kernel at more than the one factor that is drawn.
[[nodiscard]] std::uint64_t hash_morph_sweep(const SceneDump& dump, int threads);

/// Morphs at dump.t, renders with `threads` and hashes everything (see Hashes). The picture is
/// left in `picture` when given.
[[nodiscard]] Hashes compute_hashes(const SceneDump& dump, int threads, raster::Framebuffer* picture = nullptr);

}  // namespace mmm::determinism

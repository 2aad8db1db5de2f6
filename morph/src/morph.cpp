// morph / morph_into: every attribute array of a and b is a flat float span, lerped with the
// interior formula; t == 0 and t == 1 are copies (the endpoint promise), decided once per call.
#include "kernels.hpp"

namespace mmm::morph {
namespace {

/// Vertices per block: the normals of one block are lerped and renormalised while they are
/// still in L1 (2048 · 12 bytes = 24 KiB), instead of streaming the array through memory twice.
constexpr std::size_t k_block_vertices = 2048;

template <typename Vec>
void lerp_vertices(const std::vector<Vec>& a, const std::vector<Vec>& b, double t, std::vector<Vec>& out,
                   std::size_t begin, std::size_t end) {
    if (out.empty()) return;  // the frames lack this attribute
    constexpr std::size_t k = Vec::length();
    detail::lerp_interior(detail::floats_of(a).data() + k * begin, detail::floats_of(b).data() + k * begin, t,
                          detail::floats_of(out).data() + k * begin, k * (end - begin));
}

template <typename Vec>
void copy_vertices(const std::vector<Vec>& from, std::vector<Vec>& out, std::size_t begin, std::size_t end) {
    if (out.empty()) return;
    std::copy(from.begin() + static_cast<std::ptrdiff_t>(begin),
              from.begin() + static_cast<std::ptrdiff_t>(end),
              out.begin() + static_cast<std::ptrdiff_t>(begin));
}

/// The interior case 0 < t < 1 (or extrapolation) for vertices [begin, end).
void morph_range(const Frame& a, const Frame& b, double t, const MorphOptions& options, Frame& out,
                 std::size_t begin, std::size_t end) {
    lerp_vertices(a.positions, b.positions, t, out.positions, begin, end);
    if (!out.normals.empty()) {
        for (std::size_t block = begin; block < end; block += k_block_vertices) {
            const std::size_t block_end = std::min(end, block + k_block_vertices);
            lerp_vertices(a.normals, b.normals, t, out.normals, block, block_end);
            if (options.renormalize_normals) {
                detail::renormalize_range(out.normals.data() + block, block_end - block);
            }
        }
    }
    if (options.morph_texcoords) {
        lerp_vertices(a.texcoords, b.texcoords, t, out.texcoords, begin, end);
    } else {
        copy_vertices(a.texcoords, out.texcoords, begin, end);
    }
    lerp_vertices(a.colors, b.colors, t, out.colors, begin, end);
}

/// The endpoint case: a verbatim copy of `from`, with a's texcoords when they are not morphed.
void copy_frame_attributes(const Frame& a, const Frame& from, const MorphOptions& options, Frame& out) {
    out.positions = from.positions;
    out.normals = from.normals;
    out.texcoords = options.morph_texcoords ? from.texcoords : a.texcoords;
    out.colors = from.colors;
}

}  // namespace

void morph_into(const Frame& a, const Frame& b, float t, const MorphOptions& options, Frame& out) {
    out.indices = a.indices;
    if (t == 0.0f || t == 1.0f) {
        copy_frame_attributes(a, t == 0.0f ? a : b, options, out);
        return;
    }
    const std::size_t n = a.vertex_count();
    // resize() keeps the capacity, so an animation loop that reuses `out` allocates only once.
    out.positions.resize(n);
    out.normals.resize(a.normals.size());
    out.texcoords.resize(a.texcoords.size());
    out.colors.resize(a.colors.size());
    const double t_wide = t;
    detail::run_partitioned(
        n, detail::resolve_threads(options.threads, n),
        [&](std::size_t begin, std::size_t end) { morph_range(a, b, t_wide, options, out, begin, end); });
}

Frame morph(const Frame& a, const Frame& b, float t, const MorphOptions& options) {
    Frame out;
    morph_into(a, b, t, options, out);
    return out;
}

std::vector<float> flatten_attributes(const Frame& frame) {
    std::vector<float> flat;
    flat.reserve(frame.positions.size() * 3 + frame.normals.size() * 3 + frame.texcoords.size() * 2 +
                 frame.colors.size() * 4);
    for (std::span<const float> part :
         {detail::floats_of(frame.positions), detail::floats_of(frame.normals),
          detail::floats_of(frame.texcoords), detail::floats_of(frame.colors)}) {
        flat.insert(flat.end(), part.begin(), part.end());
    }
    return flat;
}

}  // namespace mmm::morph

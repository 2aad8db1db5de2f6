#pragma once
// The morph kernel: per-vertex linear interpolation of every attribute. No I/O.
//
// Formula (exact at both ends, monotonic in t):
//     lerp(a, b, t) = t < 0.5 ? a + (b - a) * t : b - (b - a) * (1 - t)
// evaluated in float with no FMA contraction. At t = 0 it returns a and at t = 1 it returns b,
// bit for bit; the textbook a + (b - a) * t misses b at t = 1 for about a third of float pairs.
// See morph/README.md for the proof sketch of exactness and monotonicity.
//
// Normals are interpolated, then renormalised (n / sqrt(n·n), a zero vector stays zero).
//
// Determinism: every output float depends only on the inputs, never on the thread count or
// the vector width; loops are written so that vectorisation cannot change a bit.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace mmm::morph {

/// One mesh's vertex arrays. Attributes are either empty or have one entry per vertex.
struct Frame {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texcoords;
    std::vector<glm::vec4> colors;
    std::vector<std::uint32_t> indices;  ///< 3 per triangle; must match between morphed frames
    std::size_t vertex_count() const { return positions.size(); }
};

/// Checks that `b` can be morphed with `a`: same vertex count, same attribute set, same triangle
/// index lists. Returns "" when compatible, else the first difference, e.g.
/// "a.obj has 1204 vertices, b.obj has 1203" or
/// "triangle 17: (4, 9, 12) in a.obj, (4, 12, 9) in b.obj".
[[nodiscard]] std::string check_compatible(const Frame& a, const Frame& b, const std::string& a_name,
                                           const std::string& b_name);

/// The exact two-sided lerp above, for one float.
float lerp_exact(float a, float b, float t);

struct MorphOptions {
    bool morph_texcoords = true;  ///< false: keep a's texcoords (for a pure texture dissolve)
    bool renormalize_normals = true;
    int threads = 1;              ///< fixed partition; the result never depends on it
};

/// a→b at t (0..1; values outside extrapolate). Precondition: check_compatible(a, b) == "".
/// Indices are copied from a.
[[nodiscard]] Frame morph(const Frame& a, const Frame& b, float t, const MorphOptions& options = {});

/// Same as morph() but writes into `out` (resized as needed), for allocation-free animation.
void morph_into(const Frame& a, const Frame& b, float t, const MorphOptions& options, Frame& out);

/// Precomputed deltas d = b - a, and stepping by pure addition: x_{k+1} = x_k + d / n.
/// Addition drifts from direct evaluation; the bound is measured and stated in morph/README.md.
/// Never used where the result is a reference image.
struct DeltaMorph {
    Frame base;                       ///< a
    std::vector<float> delta;         ///< b - a for every float of positions, normals, uv, colors
    explicit DeltaMorph(const Frame& a, const Frame& b);
    /// base + delta * t (one multiply-add per float, not exact at t = 1).
    void evaluate(float t, Frame& out) const;
};

/// Steps `n` equal in-betweens from a (k = 0) towards b by repeated addition of delta / n.
class Stepper {
public:
    Stepper(const DeltaMorph& deltas, int steps);
    const Frame& current() const { return current_; }
    int index() const { return index_; }
    void step();  ///< index += 1; positions etc. += delta / steps (normals renormalised on read)
private:
    const DeltaMorph* deltas_;
    std::vector<float> increment_;
    std::vector<float> state_;
    Frame current_;
    int index_ = 0;
    int steps_ = 1;
    void publish();
};

// ---- Keyframes (Quake MD2 style) ---------------------------------------------------------

enum class EndMode { loop, clamp };

struct KeySample {
    std::size_t key = 0;   ///< index of the key before the sample
    std::size_t next = 0;  ///< index of the key after it (key + 1, wrapped or clamped)
    float t = 0.0f;        ///< local morph factor between key and next, 0 ≤ t < 1
};

/// Which keys and local t display frame `frame` shows, for `key_count` keys authored at
/// `source_fps` and played at `display_fps`. Exact rational arithmetic on the frame numbers:
/// at 10 → 60 FPS every 6th display frame is exactly a key with t = 0.
[[nodiscard]] KeySample sample_keys(std::int64_t frame, std::size_t key_count, double source_fps,
                                    double display_fps, EndMode end);

// ---- Blend shapes (glTF 2.0 morph targets) -------------------------------------------------

/// base + Σ wᵢ (targetᵢ − base), summed in target order (i = 0, 1, ...) for every float, so the
/// result is reproducible. Targets are full meshes with base's layout (not deltas). Normals are
/// renormalised. Precondition: every target is check_compatible with base.
[[nodiscard]] Frame blend_shapes(const Frame& base, std::span<const Frame> targets,
                                 std::span<const float> weights, const MorphOptions& options = {});

}  // namespace mmm::morph

// Stage 4: clipping in homogeneous clip space (GL 1.5 §2.12).
//
// GL clips against the view volume -w ≤ x, y, z ≤ w. mmm clips only against what it must:
//  - near (z ≥ -w) and far (z ≤ w), as GL, since depth outside 0..1 has no meaning and the
//    near plane also keeps w ≥ z_near > 0, so the division by w is safe;
//  - x and y against a *guard band* |x|, |y| ≤ g·w with g·(viewport/2) = 2^15 pixels
//    (pipeline.hpp explains the budget). Inside the guard band a triangle is rasterized
//    directly and the scissor-by-bounding-box does the x/y clipping for free, with no new
//    vertices and exactly the pixels GL's clipped polygon would cover.
//
// Sutherland–Hodgman, one plane at a time, on a convex polygon. A vertex with d ≥ 0 is inside.
//
// No cracks: two triangles sharing an edge must get the *same* intersection point on it, bit
// for bit, or a pixel on the seam can fall between them. a + t(b - a) and b + t'(a - b) round
// differently, so every intersection is computed from the edge's endpoints in a canonical
// order (lexicographic on the clip coordinates), whichever triangle and direction it came from.
#include <algorithm>
#include <bit>
#include <cmath>

#include "stages.hpp"

namespace mmm::raster::detail {

namespace {

constexpr int k_plane_count = 6;

// The signed distance to plane `plane` (bit index in OutcodeBits); ≥ 0 inside.
float plane_distance(const glm::vec4& v, int plane, const ClipPlanes& planes)
{
    switch (plane) {
    case 0: return v.z + v.w;                 // near:   z ≥ -w
    case 1: return v.w - v.z;                 // far:    z ≤  w
    case 2: return v.x + planes.guard_x * v.w;  // left:   x ≥ -g w
    case 3: return planes.guard_x * v.w - v.x;  // right:  x ≤  g w
    case 4: return v.y + planes.guard_y * v.w;  // bottom: y ≥ -g w
    default: return planes.guard_y * v.w - v.y; // top:    y ≤  g w
    }
}

// Total order on clip positions used to orient every edge the same way (see top of file).
bool comes_first(const glm::vec4& a, const glm::vec4& b)
{
    const float pa[4] = {a.x, a.y, a.z, a.w};
    const float pb[4] = {b.x, b.y, b.z, b.w};
    for (int i = 0; i < 4; ++i) {
        if (pa[i] != pb[i]) return pa[i] < pb[i];
    }
    return false;
}

glm::vec4 lerp4(const glm::vec4& a, const glm::vec4& b, float t) { return a + (b - a) * t; }

// The point where edge (p, q) crosses the plane; p and q are on opposite sides.
ShadedVertex intersect(const ShadedVertex& p, const ShadedVertex& q, int plane, const ClipPlanes& planes)
{
    const bool p_first = comes_first(p.clip, q.clip);
    const ShadedVertex& a = p_first ? p : q;
    const ShadedVertex& b = p_first ? q : p;
    const float da = plane_distance(a.clip, plane, planes);
    const float db = plane_distance(b.clip, plane, planes);
    // d is linear along the edge, d(t) = da + t (db - da) = 0 at t = da / (da - db); da and db
    // have opposite signs, so the denominator is never 0 and t is in [0, 1].
    const float t = da / (da - db);
    ShadedVertex r;
    r.clip = lerp4(a.clip, b.clip, t);
    r.primary = lerp4(a.primary, b.primary, t);
    r.secondary = lerp4(a.secondary, b.secondary, t);
    r.uv = a.uv + (b.uv - a.uv) * t;
    r.uv1 = a.uv1 + (b.uv1 - a.uv1) * t;
    r.normal_eye = a.normal_eye + (b.normal_eye - a.normal_eye) * t;
    return r;
}

// One Sutherland–Hodgman pass: keeps the part of `in` with distance ≥ 0 to `plane`. A convex
// polygon gains at most one vertex per pass; rounding can make a sliver very slightly
// non-convex, so the capacity is still checked (the extra vertices of such a sliver are
// dropped, which changes nothing visible and never overruns the buffer).
int clip_against(const ShadedVertex* in, int count, int plane, const ClipPlanes& planes, ShadedVertex* out)
{
    int written = 0;
    for (int i = 0; i < count && written + 2 <= k_max_clipped_vertices; ++i) {
        const ShadedVertex& current = in[i];
        const ShadedVertex& next = in[(i + 1) % count];
        const bool current_inside = plane_distance(current.clip, plane, planes) >= 0.0f;
        const bool next_inside = plane_distance(next.clip, plane, planes) >= 0.0f;
        if (current_inside) out[written++] = current;
        if (current_inside != next_inside) out[written++] = intersect(current, next, plane, planes);
    }
    return written;
}

}  // namespace

std::uint8_t outcode(const glm::vec4& clip, const ClipPlanes& planes)
{
    if (!std::isfinite(clip.x) || !std::isfinite(clip.y) || !std::isfinite(clip.z) || !std::isfinite(clip.w)) {
        return k_out_invalid;
    }
    std::uint8_t code = 0;
    for (int plane = 0; plane < k_plane_count; ++plane) {
        if (plane_distance(clip, plane, planes) < 0.0f) code = static_cast<std::uint8_t>(code | (1u << plane));
    }
    return code;
}

int clip_triangle(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c, std::uint8_t planes_to_clip,
                  const ClipPlanes& planes, ShadedVertex* out)
{
    // Two buffers, ping-ponged: each pass adds at most one vertex to a convex polygon.
    ShadedVertex buffer[2][k_max_clipped_vertices];
    buffer[0][0] = a;
    buffer[0][1] = b;
    buffer[0][2] = c;
    int count = 3;
    int current = 0;
    for (int plane = 0; plane < k_plane_count && count >= 3; ++plane) {
        if ((planes_to_clip & (1u << plane)) == 0) continue;
        count = clip_against(buffer[current], count, plane, planes, buffer[1 - current]);
        current = 1 - current;
    }
    if (count < 3) return 0;
    std::copy(buffer[current], buffer[current] + count, out);
    return count;
}

bool clip_segment(ShadedVertex& a, ShadedVertex& b, std::uint8_t planes_to_clip, const ClipPlanes& planes)
{
    // One plane at a time in clip_triangle's order; each crossing point comes from intersect(),
    // so a line along a triangle's edge is cut where the triangle is.
    for (int plane = 0; plane < k_plane_count; ++plane) {
        if ((planes_to_clip & (1u << plane)) == 0) continue;
        const bool a_inside = plane_distance(a.clip, plane, planes) >= 0.0f;
        const bool b_inside = plane_distance(b.clip, plane, planes) >= 0.0f;
        if (a_inside && b_inside) continue;
        if (!a_inside && !b_inside) return false;
        const ShadedVertex crossing = intersect(a, b, plane, planes);
        (a_inside ? b : a) = crossing;
    }
    return true;
}

}  // namespace mmm::raster::detail

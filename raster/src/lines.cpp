// Line segments (GL 1.5 §3.4): setup (clipping, snapping, binning) and the diamond-exit rule.
//
// §3.4.1: with R_f = { (x, y) : |x - x_f| + |y - y_f| < 1/2 } the open diamond around the
// centre of fragment f, a segment from p_a to p_b "produces those fragments f for which the
// segment intersects R_f, except if p_b is contained in R_f". Endpoints on a diamond's boundary
// are settled by perturbing both endpoints by -(ε, ε²) for an infinitesimal ε > 0. So a segment
// draws every diamond it *leaves*: lines are half-open, and two segments sharing an endpoint
// draw it once (the second one's start). On fragment centres this is Bresenham's algorithm.
//
// mmm evaluates the rule exactly: the endpoints are the snapped 24.8 fixed-point window
// positions, and "the segment meets the open diamond" is a question about four linear
// inequalities in the segment's parameter, answered in integers where every quantity is
// a + b ε + c ε² compared lexicographically (ε infinitesimal). No rounding, no tolerance.
//
// Which fragments to test: for an x-major segment (|dx| ≥ |dy|) an infinite line meets at most
// one diamond per column, the one whose centre is within 1/2 of the line's height at the
// column's centre (|slope| ≤ 1); the three rows around that height are tested exactly.
// Likewise per row for a y-major segment.
//
// Attributes (§3.4.1): t = ((p_r - p_a) · (p_b - p_a)) / |p_b - p_a|² at the fragment
// centre p_r, clamped to 0..1 (a centre beside an endpoint projects a little outside the
// segment); colours, normals and texture coordinates perspective-correct,
// depth linear in t. As for triangles, t for the attributes comes from the unsnapped
// window positions, t for the depth from the snapped ones the coverage used.
#include <algorithm>
#include <cmath>

#include "lines_points.hpp"

namespace mmm::raster::detail {

namespace {

// a + b ε + c ε², ε infinitesimal: ordered by a, then b, then c.
struct Infinitesimal {
    std::int64_t a, b, c;
};
Infinitesimal scaled(const Infinitesimal& v, std::int64_t k) { return {v.a * k, v.b * k, v.c * k}; }
bool less(const Infinitesimal& x, const Infinitesimal& y)
{
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return x.c < y.c;
}

// A bound on the segment's parameter t, numerator / denominator with denominator > 0.
struct Bound {
    Infinitesimal numerator;
    std::int64_t denominator;
};
// n1 / d1 < n2 / d2 with positive denominators. |n| < 2^27 and d < 2^27 (coordinates within
// the guard band, pipeline.hpp), so the products stay below 2^54.
bool less(const Bound& x, const Bound& y)
{
    return less(scaled(x.numerator, y.denominator), scaled(y.numerator, x.denominator));
}

}  // namespace

bool diamond_exit_covers(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t cx,
                         std::int64_t cy)
{
    // Perturbing the endpoints by -(ε, ε²) is perturbing the diamond's centre by +(ε, ε²).
    // Exclusion first: p_b in the diamond ⇔ |dx - ε| + |dy - ε²| < 1/2. When |dx| + |dy| is
    // exactly 1/2 the ε term decides: -ε for dx > 0, +ε otherwise.
    const std::int64_t dx = bx - cx, dy = by - cy;
    const std::int64_t to_boundary = (dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy) - k_subpixel_half;
    if (to_boundary < 0 || (to_boundary == 0 && dx > 0)) return false;

    // The segment p(t) = a + t (b - a), t in [0, 1], meets the open diamond when one t satisfies
    // s_x (x(t) - c_x - ε) + s_y (y(t) - c_y - ε²) < 1/2 for the four sign pairs: each is
    // g0 + t g1 < 0, a lower or an upper bound on t (or none, or no t at all when g1 = 0).
    const std::int64_t seg_dx = bx - ax, seg_dy = by - ay;
    Bound lower{{0, 0, 0}, 1};
    Bound upper{{1, 0, 0}, 1};
    for (const int sx : {1, -1}) {
        for (const int sy : {1, -1}) {
            const Infinitesimal g0{sx * (ax - cx) + sy * (ay - cy) - k_subpixel_half, -sx, -sy};
            const std::int64_t g1 = sx * seg_dx + sy * seg_dy;
            if (g1 == 0) {
                if (!less(g0, Infinitesimal{0, 0, 0})) return false;
            } else if (g1 > 0) {  // t < -g0 / g1
                const Bound b{scaled(g0, -1), g1};
                if (less(b, upper)) upper = b;
            } else {  // t > g0 / -g1
                const Bound b{g0, -g1};
                if (less(lower, b)) lower = b;
            }
        }
    }
    return less(lower, upper);
}

namespace {

// Snapped image-space position to GL window space (y up), 24.8 fixed point.
std::int64_t gl_y(std::int32_t y_image, int height) { return std::int64_t{height} * k_subpixel_one - y_image; }

std::int32_t floor_pixel(std::int64_t fixed) { return static_cast<std::int32_t>(fixed >> k_subpixel_bits); }

bool make_setup_line(const FrameContext& frame, const ShadedVertex& a, const ShadedVertex& b, bool inside,
                     std::uint32_t va, std::uint32_t vb, SetupLine& out)
{
    out.a = a;
    out.b = b;
    out.screen_a = inside ? frame.screen[va] : to_screen(a.clip, frame.width, frame.height);
    out.screen_b = inside ? frame.screen[vb] : to_screen(b.clip, frame.width, frame.height);
    out.ax = out.screen_a.x;
    out.bx = out.screen_b.x;
    out.ay = gl_y(out.screen_a.y, frame.height);
    out.by = gl_y(out.screen_b.y, frame.height);
    if (out.ax == out.bx && out.ay == out.by) return false;  // no length after snapping: no fragment
    // Every diamond the segment can meet lies within one pixel of its box.
    const std::int32_t sa_y = out.screen_a.y, sb_y = out.screen_b.y;
    out.min_px = std::max(0, floor_pixel(std::min(out.ax, out.bx)) - 1);
    out.max_px = std::min(frame.width - 1, floor_pixel(std::max(out.ax, out.bx)) + 1);
    out.min_py = std::max(0, floor_pixel(std::min(sa_y, sb_y)) - 1);
    out.max_py = std::min(frame.height - 1, floor_pixel(std::max(sa_y, sb_y)) + 1);
    return out.min_px <= out.max_px && out.min_py <= out.max_py;
}

// The segment's window positions, unsnapped, GL window space, in pixels.
struct WindowSegment {
    double ax, ay, dx, dy, inv_length2;
};
WindowSegment unsnapped(const SetupLine& line, int height)
{
    const double one = static_cast<double>(k_subpixel_one);
    const auto x = [&](const ScreenVertex& s) { return static_cast<double>(s.x) / one + static_cast<double>(s.x_offset); };
    const auto y = [&](const ScreenVertex& s) {
        return static_cast<double>(height) - (static_cast<double>(s.y) / one + static_cast<double>(s.y_offset));
    };
    WindowSegment w{x(line.screen_a), y(line.screen_a), 0.0, 0.0, 0.0};
    w.dx = x(line.screen_b) - w.ax;
    w.dy = y(line.screen_b) - w.ay;
    const double length2 = w.dx * w.dx + w.dy * w.dy;
    w.inv_length2 = length2 > 0.0 ? 1.0 / length2 : 0.0;
    return w;
}

// §3.4.1's t at the point (px, py), not clamped.
double parameter_at(const WindowSegment& w, double px, double py)
{
    return ((px - w.ax) * w.dx + (py - w.ay) * w.dy) * w.inv_length2;
}

// The weight of b for the perspective-correct attributes at parameter t.
float perspective_weight(const SetupLine& line, double t)
{
    const double fa = (1.0 - t) * static_cast<double>(line.screen_a.inv_w);
    const double fb = t * static_cast<double>(line.screen_b.inv_w);
    const double sum = fa + fb;
    return sum > 0.0 ? static_cast<float>(fb / sum) : static_cast<float>(t);
}

// Texcoord set `set` at the perspective weight l of b.
glm::vec2 uv_at(const SetupLine& line, int set, float l)
{
    const glm::vec2 a = set == 0 ? line.a.uv : line.a.uv1, b = set == 0 ? line.b.uv : line.b.uv1;
    return a + (b - a) * l;
}

// The fragment at the pixel centre (px, py) (GL window space, pixels) of a segment.
FragmentAttributes shade_at(const SetupLine& line, const WindowSegment& window, double px, double py)
{
    const double here_t = parameter_at(window, px, py);
    const float l = perspective_weight(line, std::clamp(here_t, 0.0, 1.0));
    // a + (b - a) l returns a constant attribute exactly, as interpolate.hpp does.
    FragmentAttributes f;
    f.weight_b = l;
    f.primary = line.a.primary + (line.b.primary - line.a.primary) * l;
    f.secondary = line.a.secondary + (line.b.secondary - line.a.secondary) * l;
    f.uv = uv_at(line, 0, l);
    f.uv1 = uv_at(line, 1, l);
    f.normal_eye = line.a.normal_eye + (line.b.normal_eye - line.a.normal_eye) * l;
    // λ: the change over one pixel of length along the segment, taken as a difference like a
    // triangle's to its neighbouring pixel centre.
    const double length = std::sqrt(window.dx * window.dx + window.dy * window.dy);
    const double ahead_t = length > 0.0 ? parameter_at(window, px + window.dx / length, py + window.dy / length) : here_t;
    const float from = perspective_weight(line, here_t), to = perspective_weight(line, ahead_t);
    for (int set = 0; set < 2; ++set) {
        f.lod_from[set] = length > 0.0 ? uv_at(line, set, from) : glm::vec2(0.0f);
        f.lod_to[set] = length > 0.0 ? uv_at(line, set, to) : glm::vec2(0.0f);
    }
    return f;
}

struct LineFragmentShading {
    const SetupLine& line;
    const WindowSegment& window;
    double px, py;
    FragmentAttributes operator()() const { return shade_at(line, window, px, py); }
};

// §3.4.1's t of the depth at the centre (cx, cy) (24.8 fixed point, GL window space), from the
// snapped positions the coverage used; depth is linear in it.
double depth_parameter(const SetupLine& line, std::int64_t cx, std::int64_t cy)
{
    const double sdx = static_cast<double>(line.bx - line.ax), sdy = static_cast<double>(line.by - line.ay);
    const double inv_length2 = 1.0 / (sdx * sdx + sdy * sdy);
    return std::clamp((static_cast<double>(cx - line.ax) * sdx + static_cast<double>(cy - line.ay) * sdy) * inv_length2,
                      0.0, 1.0);
}

std::int64_t centre_fixed(int pixel) { return std::int64_t{pixel} * k_subpixel_one + k_subpixel_half; }

}  // namespace

void setup_line_chunk(const FrameContext& frame, std::size_t first, std::size_t last, LineChunk& chunk)
{
    chunk.lines.clear();
    chunk.clipped = 0;
    const DrawMesh& mesh = *frame.mesh;
    const std::size_t vertex_count = mesh.positions.size();
    for (std::size_t l = first; l < last; ++l) {
        const std::uint32_t va = mesh.line_indices[2 * l], vb = mesh.line_indices[2 * l + 1];
        if (va >= vertex_count || vb >= vertex_count) continue;  // bad index: dropped, as a triangle
        const std::uint8_t oa = frame.outcodes[va], ob = frame.outcodes[vb];
        if (((oa | ob) & k_out_invalid) != 0) continue;  // NaN/inf position
        if ((oa & ob) != 0) continue;                     // both outside one plane
        const std::int32_t material = l < mesh.line_material.size() ? mesh.line_material[l] : -1;
        ShadedVertex a = lit_for_material(frame, va, material);
        ShadedVertex b = lit_for_material(frame, vb, material);
        const std::uint8_t planes = static_cast<std::uint8_t>(oa | ob);
        if (planes != 0) {
            ++chunk.clipped;
            if (!clip_segment(a, b, planes, frame.planes)) continue;
        }
        SetupLine line;
        if (!make_setup_line(frame, a, b, planes == 0, va, vb, line)) continue;
        line.line_id = static_cast<std::uint32_t>(l);
        line.material = material;
        chunk.lines.push_back(line);
    }
    bin_items(
        frame, chunk.lines,
        [](const SetupLine& s, int& x0, int& y0, int& x1, int& y1) {
            x0 = s.min_px / k_tile_size;
            y0 = s.min_py / k_tile_size;
            x1 = s.max_px / k_tile_size;
            y1 = s.max_py / k_tile_size;
        },
        chunk.bin_offsets, chunk.bin_items);
}

void rasterize_line(const FrameContext& frame, const SetupLine& line, TileTarget& tile)
{
    const std::int64_t dx = line.bx - line.ax, dy = line.by - line.ay;
    const bool x_major = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
    const WindowSegment window = unsnapped(line, frame.height);
    const double sdx = static_cast<double>(dx), sdy = static_cast<double>(dy);
    const double za = line.screen_a.z, dz = static_cast<double>(line.screen_b.z) - za;
    const int height = frame.height;
    const auto fragment = [&](int column, int gl_row) {
        const int image_row = height - 1 - gl_row;
        if (column < tile.x0 || column >= tile.x1 || image_row < tile.y0 || image_row >= tile.y1) return;
        const std::int64_t cx = centre_fixed(column), cy = centre_fixed(gl_row);
        if (!diamond_exit_covers(line.ax, line.ay, line.bx, line.by, cx, cy)) return;
        const float z = static_cast<float>(za + depth_parameter(line, cx, cy) * dz);
        const LineFragmentShading shading{line, window, column + 0.5, gl_row + 0.5};
        write_fragment(frame, tile, column, image_row, z, line.material, shading);
    };
    // The major axis's pixels inside the tile, and per pixel the three minor-axis candidates
    // around the line (the exact test keeps at most one).
    if (x_major) {
        const int first = std::max(line.min_px, tile.x0), last = std::min(line.max_px, tile.x1 - 1);
        for (int column = first; column <= last; ++column) {
            const double cx = static_cast<double>(centre_fixed(column));
            const double y = static_cast<double>(line.ay) + (cx - static_cast<double>(line.ax)) * sdy / sdx;
            const int row = static_cast<int>(std::floor(y / static_cast<double>(k_subpixel_one)));
            for (int r = row - 1; r <= row + 1; ++r) fragment(column, r);
        }
    } else {
        // GL rows whose image rows lie in the tile.
        const int first = std::max(height - 1 - line.max_py, height - tile.y1);
        const int last = std::min(height - 1 - line.min_py, height - 1 - tile.y0);
        for (int gl_row = first; gl_row <= last; ++gl_row) {
            const double cy = static_cast<double>(centre_fixed(gl_row));
            const double x = static_cast<double>(line.ax) + (cy - static_cast<double>(line.ay)) * sdx / sdy;
            const int column = static_cast<int>(std::floor(x / static_cast<double>(k_subpixel_one)));
            for (int c = column - 1; c <= column + 1; ++c) fragment(c, gl_row);
        }
    }
}

FragmentAttributes line_fragment_attributes(const FrameContext& frame, const SetupLine& line, int column, int gl_row,
                                            double& depth_t)
{
    depth_t = depth_parameter(line, centre_fixed(column), centre_fixed(gl_row));
    return shade_at(line, unsnapped(line, frame.height), column + 0.5, gl_row + 0.5);
}

}  // namespace mmm::raster::detail

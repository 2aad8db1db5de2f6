// Stage 5: the viewport transform and snapping to fixed point (run per vertex by transform.cpp),
// then triangle setup: clipping the triangles that need it (clip.cpp), orienting each for the
// rasterizer, its bounding box, and binning to tiles (GL 1.5 §2.11.1 viewport, §3.5.1).
// Facing and culling were decided by primitive assembly (assemble.cpp), the colours by the
// lighting stage (vertex_lighting.cpp): setup only reads them.
//
// Window coordinates (§2.11.1): x_w = (p_x / 2) x_d + o_x with o_x = p_x / 2 for a viewport at
// the origin, likewise y. mmm stores images top row first, so it rasterizes in *image* space,
// y_image = height - y_w; everything after this file (edge functions, the top-left rule,
// bounding boxes) is in image space, y down.
//
// Snapping: x and y become 24.8 fixed point, round(x · 256) half away from zero. After that the
// coverage of a pixel is decided by exact integer arithmetic, so it can never depend on the
// compiler, the CPU, or on which triangle of a shared edge is drawn first.
#include <algorithm>
#include <cmath>

#include "stages.hpp"

namespace mmm::raster::detail {

namespace {

// round(v) half away from zero, exactly, for |v| < 2^51 (adding 0.5 to such a double is exact,
// then truncation is floor or ceil). Snapped values are below 2^25 (pipeline.hpp).
std::int32_t snap(double v)
{
    const double rounded = v >= 0.0 ? v + 0.5 : v - 0.5;
    return static_cast<std::int32_t>(rounded);
}

std::int32_t floor_shift(std::int64_t v) { return static_cast<std::int32_t>(v >> k_subpixel_bits); }

std::uint32_t add_extra_vertex(Chunk& chunk, const ShadedVertex& shaded, const ScreenVertex& screen)
{
    chunk.extra_shaded.push_back(shaded);
    chunk.extra_screen.push_back(screen);
    return static_cast<std::uint32_t>(chunk.extra_shaded.size() - 1) | k_extra_vertex;
}

void emit_triangle(const FrameContext& frame, Chunk& chunk, std::uint32_t r0, std::uint32_t r1, std::uint32_t r2,
                   std::uint32_t triangle_id, std::int32_t material)
{
    const std::uint32_t refs[3] = {r0, r1, r2};
    const ScreenVertex screen[3] = {screen_of(frame, chunk, r0), screen_of(frame, chunk, r1), screen_of(frame, chunk, r2)};
    SetupTriangle t;
    if (make_setup_triangle(screen, refs, frame.width, frame.height, t)) {
        t.triangle_id = triangle_id;
        t.material = material;
        chunk.triangles.push_back(t);
    }
}

// The vertex of corner `v` with the colours this triangle needs: the vertex's own when its
// material and side match, else the ones the lighting stage lit for this combination.
ShadedVertex corner_vertex(const FrameContext& frame, std::uint32_t v, bool back_lit, std::int32_t material)
{
    ShadedVertex corner = frame.shaded[v];
    if (!needs_relit(frame, v, back_lit, material)) return corner;
    const RelitColor* relit = relit_color(frame, v, back_lit, material);
    if (relit != nullptr) {  // always found: find_relit_combinations listed every corner setup meets
        corner.primary = relit->primary;
        corner.secondary = relit->secondary;
    }
    return corner;
}

// The common case: all three vertices inside the guard band and the near/far planes.
void setup_unclipped(const FrameContext& frame, Chunk& chunk, const Primitive& p, std::uint32_t triangle_id)
{
    std::uint32_t refs[3];
    for (int i = 0; i < 3; ++i) {
        const std::uint32_t v = p.v[i];
        refs[i] = v;
        if (needs_relit(frame, v, p.back_lit, p.material)) {
            refs[i] = add_extra_vertex(chunk, corner_vertex(frame, v, p.back_lit, p.material), frame.screen[v]);
        }
    }
    emit_triangle(frame, chunk, refs[0], refs[1], refs[2], triangle_id, p.material);
}

// A triangle that crosses near, far or the guard band: clip, then fan the convex polygon.
void setup_clipped(const FrameContext& frame, Chunk& chunk, const Primitive& p, std::uint32_t triangle_id)
{
    ShadedVertex polygon[k_max_clipped_vertices];
    const int count = clip_triangle(corner_vertex(frame, p.v[0], p.back_lit, p.material),
                                    corner_vertex(frame, p.v[1], p.back_lit, p.material),
                                    corner_vertex(frame, p.v[2], p.back_lit, p.material), p.planes, frame.planes,
                                    polygon);
    if (count < 3) return;
    std::uint32_t refs[k_max_clipped_vertices];
    for (int i = 0; i < count; ++i) {
        // Clipping leaves points a hair outside a plane through rounding; outcode() would call
        // them outside, but to_screen clamps, so they still snap to valid fixed point.
        refs[i] = add_extra_vertex(chunk, polygon[i], to_screen(polygon[i].clip, frame.width, frame.height));
    }
    // The clipped polygon is convex: a fan from its first vertex covers it exactly once.
    for (int i = 1; i + 1 < count; ++i) emit_triangle(frame, chunk, refs[0], refs[i], refs[i + 1], triangle_id, p.material);
}

// Counts, then lists, the triangles of the chunk per screen tile (a compressed-row table), in
// submission order inside each tile.
void bin_triangles(const FrameContext& frame, Chunk& chunk)
{
    const std::size_t tile_count = static_cast<std::size_t>(frame.tiles_x) * static_cast<std::size_t>(frame.tiles_y);
    chunk.bin_offsets.assign(tile_count + 1, 0);
    for (const SetupTriangle& t : chunk.triangles) {
        for (int ty = t.min_py / k_tile_size; ty <= t.max_py / k_tile_size; ++ty) {
            for (int tx = t.min_px / k_tile_size; tx <= t.max_px / k_tile_size; ++tx) {
                ++chunk.bin_offsets[static_cast<std::size_t>(ty * frame.tiles_x + tx) + 1];
            }
        }
    }
    for (std::size_t i = 0; i < tile_count; ++i) chunk.bin_offsets[i + 1] += chunk.bin_offsets[i];
    chunk.bin_items.resize(chunk.bin_offsets[tile_count]);
    std::vector<std::uint32_t> cursor(chunk.bin_offsets.begin(), chunk.bin_offsets.end() - 1);
    for (std::size_t i = 0; i < chunk.triangles.size(); ++i) {
        const SetupTriangle& t = chunk.triangles[i];
        for (int ty = t.min_py / k_tile_size; ty <= t.max_py / k_tile_size; ++ty) {
            for (int tx = t.min_px / k_tile_size; tx <= t.max_px / k_tile_size; ++tx) {
                chunk.bin_items[cursor[static_cast<std::size_t>(ty * frame.tiles_x + tx)]++] = static_cast<std::uint32_t>(i);
            }
        }
    }
}

}  // namespace

bool make_setup_triangle(const ScreenVertex (&screen)[3], const std::uint32_t (&refs)[3], int width, int height,
                         SetupTriangle& t)
{
    const std::int64_t area = signed_area(screen[0], screen[1], screen[2]);
    if (area == 0) return false;  // zero area after snapping: GL makes no fragments
    // Front faces (and slivers of clipped back faces that snapping flipped) have area < 0:
    // swap two vertices so the rasterizer always sees area > 0. The covered pixels do not change.
    const int order[3] = {0, area > 0 ? 1 : 2, area > 0 ? 2 : 1};
    for (int i = 0; i < 3; ++i) {
        t.x[i] = screen[order[i]].x;
        t.y[i] = screen[order[i]].y;
        t.vertex[i] = refs[order[i]];
    }
    // Pixel (i, j) has its centre at (256 i + 128, 256 j + 128); the centres inside the box
    // [min, max] are i from ceil((min - 128) / 256) to floor((max - 128) / 256).
    const std::int64_t min_x = std::min({t.x[0], t.x[1], t.x[2]});
    const std::int64_t max_x = std::max({t.x[0], t.x[1], t.x[2]});
    const std::int64_t min_y = std::min({t.y[0], t.y[1], t.y[2]});
    const std::int64_t max_y = std::max({t.y[0], t.y[1], t.y[2]});
    t.min_px = std::max(0, floor_shift(min_x - k_subpixel_half + k_subpixel_one - 1));
    t.min_py = std::max(0, floor_shift(min_y - k_subpixel_half + k_subpixel_one - 1));
    t.max_px = std::min(width - 1, floor_shift(max_x - k_subpixel_half));
    t.max_py = std::min(height - 1, floor_shift(max_y - k_subpixel_half));
    t.triangle_id = 0;
    t.material = -1;
    return t.min_px <= t.max_px && t.min_py <= t.max_py;  // else off screen or between centres
}

WindowPosition window_position(const glm::vec4& clip, int width, int height)
{
    // Perspective division (§2.11) and the viewport (§2.11.1), in double: the float clip
    // coordinates are exact in double, and the products keep more bits than the 1/256 grid.
    const double half_width = 0.5 * width;
    const double half_height = 0.5 * height;
    const double w = clip.w;
    WindowPosition p;
    p.x_ndc = clip.x / w;
    p.y_ndc = clip.y / w;
    p.z_ndc = clip.z / w;
    p.x_window = p.x_ndc * half_width + half_width;
    p.y_image = half_height - p.y_ndc * half_height;  // = height - y_window
    // Depth range 0..1 (§2.11.1): z_w = z_d / 2 + 1/2, clamped since clipping rounds.
    p.z_window = std::clamp(0.5 * p.z_ndc + 0.5, 0.0, 1.0);
    return p;
}

ScreenVertex to_screen(const glm::vec4& clip, int width, int height)
{
    const WindowPosition p = window_position(clip, width, height);
    // The guard band bounds these already; the clamp makes rounding at its edge harmless.
    constexpr double k_limit = 2.0 * k_guard_pixels + k_max_viewport_size;
    const double x = std::clamp(p.x_window, -k_limit, k_limit);
    const double y = std::clamp(p.y_image, -k_limit, k_limit);
    const double one = static_cast<double>(k_subpixel_one);
    ScreenVertex s;
    s.x = snap(x * one);
    s.y = snap(y * one);
    s.z = static_cast<float>(p.z_window);
    s.inv_w = static_cast<float>(1.0 / static_cast<double>(clip.w));
    // What snapping moved, for the attribute weights (s.x / one is exact: a power-of-two scale).
    s.x_offset = static_cast<float>(x - static_cast<double>(s.x) / one);
    s.y_offset = static_cast<float>(y - static_cast<double>(s.y) / one);
    return s;
}

void setup_chunk(const FrameContext& frame, std::size_t first, std::size_t last, Chunk& chunk, SetupTriangle* room)
{
    // Room for the common case (each input gives at most one triangle unless it is clipped).
    chunk.triangles.reset(room, last - first);
    chunk.extra_shaded.clear();
    chunk.extra_screen.clear();
    chunk.culled = 0;
    chunk.clipped = 0;
    for (std::size_t t = first; t < last; ++t) {
        Primitive p;
        const Assembled assembled = assemble_triangle(frame, t, p);
        if (assembled == Assembled::culled) ++chunk.culled;
        if (assembled != Assembled::drawn) continue;
        const auto id = static_cast<std::uint32_t>(t);
        if (p.planes == 0) {
            setup_unclipped(frame, chunk, p, id);
        } else {
            ++chunk.clipped;
            setup_clipped(frame, chunk, p, id);
        }
    }
    bin_triangles(frame, chunk);
}

}  // namespace mmm::raster::detail

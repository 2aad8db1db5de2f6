// Points (GL 1.5 §3.3): size 1, not antialiased.
//
// A point is clipped by its centre alone (§2.12: "if the point lies outside the clip volume it
// is discarded"), against -w ≤ x, y, z ≤ w. §3.3: a point of odd size is the square of that
// side centred on (⌊x_w⌋ + 1/2, ⌊y_w⌋ + 1/2); for size 1 that is the one fragment of the pixel
// that holds the window position (x_w, y_w). mmm takes the snapped position, in GL window
// space (y up), so a position exactly on a pixel boundary goes to the pixel above and to the
// right of it, as ⌊·⌋ says. Its depth is the vertex's window z, its colours and texture
// coordinates the vertex's (lit with the point's material, front side).
#include <algorithm>
#include <cmath>

#include "lines_points.hpp"

namespace mmm::raster::detail {

namespace {

// The view volume, closed (§2.12), not the guard band: a point does not grow into the viewport.
bool inside_view_volume(const glm::vec4& c)
{
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w) && -c.w <= c.x &&
           c.x <= c.w && -c.w <= c.y && c.y <= c.w && -c.w <= c.z && c.z <= c.w;
}

struct PointShading {
    const SetupPoint& point;
    FragmentAttributes operator()() const { return point_fragment_attributes(point); }
};

}  // namespace

void setup_point_chunk(const FrameContext& frame, std::size_t first, std::size_t last, PointChunk& chunk)
{
    chunk.points.clear();
    const DrawMesh& mesh = *frame.mesh;
    const std::size_t vertex_count = mesh.positions.size();
    for (std::size_t i = first; i < last; ++i) {
        const std::uint32_t v = mesh.point_indices[i];
        if (v >= vertex_count) continue;  // bad index: dropped
        if (!inside_view_volume(frame.shaded[v].clip)) continue;
        // Inside the view volume is inside the guard band: the vertex is snapped already.
        const ScreenVertex& screen = frame.screen[v];
        const std::int64_t x = screen.x;
        const std::int64_t y_gl = std::int64_t{frame.height} * k_subpixel_one - screen.y;
        const auto column = static_cast<std::int32_t>(x >> k_subpixel_bits);
        const auto gl_row = static_cast<std::int32_t>(y_gl >> k_subpixel_bits);
        // x_w = width (x_ndc = 1) is the pixel right of the viewport: no fragment.
        if (column < 0 || column >= frame.width || gl_row < 0 || gl_row >= frame.height) continue;
        SetupPoint p;
        p.material = i < mesh.point_material.size() ? mesh.point_material[i] : -1;
        p.v = lit_for_material(frame, v, p.material);
        p.z = screen.z;
        p.px = column;
        p.py = frame.height - 1 - gl_row;
        p.point_id = static_cast<std::uint32_t>(i);
        chunk.points.push_back(p);
    }
    bin_items(
        frame, chunk.points,
        [](const SetupPoint& p, int& x0, int& y0, int& x1, int& y1) {
            x0 = x1 = p.px / k_tile_size;
            y0 = y1 = p.py / k_tile_size;
        },
        chunk.bin_offsets, chunk.bin_items);
}

void draw_point(const FrameContext& frame, const SetupPoint& point, TileTarget& tile)
{
    write_fragment(frame, tile, point.px, point.py, point.z, point.material, PointShading{point});
}

FragmentAttributes point_fragment_attributes(const SetupPoint& point)
{
    FragmentAttributes f;
    f.primary = point.v.primary;
    f.secondary = point.v.secondary;
    f.uv = point.v.uv;
    f.uv1 = point.v.uv1;
    f.normal_eye = point.v.normal_eye;
    for (int set = 0; set < 2; ++set) f.lod_from[set] = f.lod_to[set] = glm::vec2(0.0f);  // no change: magnification
    return f;
}

}  // namespace mmm::raster::detail

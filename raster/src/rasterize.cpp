// Stages 6 and 7: coverage with edge functions and the top-left rule, and the depth test (GL 1.5
// §3.5.1 polygon rasterization, §4.1.6 depth buffer test). Colours are not computed here: the
// pass records per pixel which triangle wins, and fragment.cpp shades the winners.
//
// Edge functions (Pineda 1988, "A Parallel Algorithm for Polygon Rasterization"): for the
// directed edge a → b and a point p,
//     E(p) = (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x),
// twice the signed area of (a, b, p). setup.cpp orders the vertices so E > 0 inside for all
// three edges (edge i runs from vertex i+1 to vertex i+2, opposite vertex i). E is linear, so
// one pixel step right adds -(b.y - a.y)·256 and one step down adds (b.x - a.x)·256: exact
// integer additions, no rounding anywhere.
//
// Fill rule: a pixel centre exactly on an edge (E = 0) belongs to the triangle only if the
// edge is a *top* edge (exactly horizontal, the triangle below it) or a *left* edge (the
// triangle to its right), as D3D and most GPUs do; GL only requires that a shared edge's
// pixels go to exactly one of its two triangles (§3.5.1), which this guarantees: the two
// triangles see the edge in opposite directions, E_ab = -E_ba exactly, and exactly one of the
// two directions is top-left. In image space with area > 0 (clockwise on screen, y down) an
// edge is top-left when dy < 0 (it goes up: a left edge) or dy = 0 and dx > 0 (a top edge).
// The rule becomes a bias: covered ⇔ E + bias ≥ 0, bias = 0 for top-left edges, -1 otherwise.
#include <algorithm>

#include "edge.hpp"
#include "stages.hpp"

namespace mmm::raster::detail {

void rasterize_triangle(const FrameContext& frame, const Chunk& chunk, const SetupTriangle& t, TileTarget& tile)
{
    const int x_begin = std::max(t.min_px, tile.x0);
    const int x_end = std::min(t.max_px + 1, tile.x1);
    const int y_begin = std::max(t.min_py, tile.y0);
    const int y_end = std::min(t.max_py + 1, tile.y1);
    if (x_begin >= x_end || y_begin >= y_end) return;

    // The first pixel centre, in 24.8 fixed point.
    const std::int64_t px = std::int64_t{x_begin} * k_subpixel_one + k_subpixel_half;
    const std::int64_t py = std::int64_t{y_begin} * k_subpixel_one + k_subpixel_half;
    Edge edges[3];
    for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3;
        const int b = (i + 2) % 3;
        edges[i] = make_edge(t.x[a], t.y[a], t.x[b], t.y[b], px, py);
    }
    // Depth, linear in screen space (interpolate.hpp): z = z0 + (e1 (z1 - z0) + e2 (z2 - z0)) / area,
    // which is Σ e_i z_i / area because e0 + e1 + e2 = area exactly.
    const double z0 = screen_of(frame, chunk, t.vertex[0]).z;
    const double dz1 = screen_of(frame, chunk, t.vertex[1]).z - z0;
    const double dz2 = screen_of(frame, chunk, t.vertex[2]).z - z0;
    const double inv_area = 1.0 / static_cast<double>(doubled_area(t));
    const std::ptrdiff_t stride = tile.stride;
    const Visible visible{&chunk, &t};
    // The tile's pointers and counter as locals: the stores through them cannot then make the
    // compiler load them again for every pixel.
    float* const depth = tile.depth;
    std::uint32_t* const overdraw = tile.overdraw;
    std::uint64_t fragments = 0;

    // The loop carries the *biased* values b_i = E_i + bias_i, so the test is one OR and a sign
    // check; the depth needs the true E_1, E_2 back (b - bias).
    std::int64_t row0 = edges[0].at_start + edges[0].bias;
    std::int64_t row1 = edges[1].at_start + edges[1].bias;
    std::int64_t row2 = edges[2].at_start + edges[2].bias;
    const double bias1 = static_cast<double>(edges[1].bias), bias2 = static_cast<double>(edges[2].bias);
    for (int y = y_begin; y < y_end; ++y) {
        std::int64_t b0 = row0, b1 = row1, b2 = row2;
        // Index of pixel (x, y) in the tile's buffers: row + x, never below 0 for x ≥ x0.
        const std::ptrdiff_t row = (y - tile.y0) * stride - tile.x0;
        Visible* visible_row = tile.visible + static_cast<std::size_t>((y - tile.y0) * k_tile_size - tile.x0);
        for (int x = x_begin; x < x_end; ++x) {
            // All three biased edge values ≥ 0 ⇔ the sign bit of their OR is clear.
            if ((b0 | b1 | b2) >= 0) {
                const std::ptrdiff_t p = row + x;
                ++fragments;
                if (overdraw != nullptr) ++overdraw[p];
                // E_i = b_i - bias_i exactly (|E| < 2^51: the int64 → double conversions and the
                // subtraction of 0 or -1 are exact).
                const double e1 = static_cast<double>(b1) - bias1, e2 = static_cast<double>(b2) - bias2;
                const float z = static_cast<float>(z0 + (e1 * dz1 + e2 * dz2) * inv_area);
                if (z < depth[p]) {  // GL_LESS (§4.1.6); the buffer is cleared to 1
                    depth[p] = z;
                    visible_row[x] = visible;
                }
            }
            b0 += edges[0].step_x;
            b1 += edges[1].step_x;
            b2 += edges[2].step_x;
        }
        row0 += edges[0].step_y;
        row1 += edges[1].step_y;
        row2 += edges[2].step_y;
    }
    tile.fragments += fragments;
}

// The coverage pass's edge values at one pixel, for trace_pixel (trace.cpp).
void trace_edges(const SetupTriangle& t, int x, int y, EdgeTrace (&out)[3], std::int64_t& area)
{
    const std::int64_t px = std::int64_t{x} * k_subpixel_one + k_subpixel_half;
    const std::int64_t py = std::int64_t{y} * k_subpixel_one + k_subpixel_half;
    for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3;
        const int b = (i + 2) % 3;
        const Edge e = make_edge(t.x[a], t.y[a], t.x[b], t.y[b], px, py);
        out[i] = {e.at_start, e.bias == 0, e.at_start + e.bias >= 0};
    }
    area = doubled_area(t);
}

}  // namespace mmm::raster::detail

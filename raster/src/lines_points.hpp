#pragma once
// Lines and points (GL 1.5 §3.4, §3.3): their setup, their rasterization, and the tile walk that
// keeps the submission order between triangles, lines and points.
//
// They go through the same stages as triangles: the vertices are the mesh's, transformed once
// (transform.cpp) and lit with the primitive's material, front side (GL selects the front colour
// for points and lines, §2.14.1); a line is clipped like a triangle's edge (clip.cpp), a point
// whose centre is outside the view volume is dropped (§2.12); window positions are the same
// snapped 24.8 fixed point (setup.cpp); the depth test is the same GL_LESS. Only width 1 and
// size 1 exist, not antialiased (GL's defaults).
//
// The coverage pass records per pixel which triangle won the depth test and shades the winners
// afterwards (fragment.cpp). A line or point fragment that wins is shaded at once instead (they
// are a few pixels each), into the tile's `preshaded` colours, and its visibility entry is
// k_preshaded_fragment: the shading pass copies that colour. A later winner replaces the entry,
// so the pixel still shows the last fragment that passed the depth test.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pipeline.hpp"
#include "stages.hpp"

namespace mmm::raster::detail {

/// A line segment ready to rasterize: its clipped, lit endpoints and their window positions.
struct SetupLine {
    ShadedVertex a, b;
    ScreenVertex screen_a, screen_b;
    std::int64_t ax, ay, bx, by;  ///< snapped, 24.8 fixed point, GL window space (y *up*)
    std::int32_t min_px, min_py, max_px, max_py;  ///< image-space pixels the segment may touch
    std::uint32_t line_id;        ///< index of the input segment
    std::int32_t material;
};

/// A point ready to draw: its lit vertex and its one pixel (image space).
struct SetupPoint {
    ShadedVertex v;
    float z;
    std::int32_t px, py;
    std::uint32_t point_id;
    std::int32_t material;
};

/// The set-up lines of one fixed-size chunk of input segments, binned to tiles like a Chunk.
struct LineChunk {
    std::vector<SetupLine> lines;
    std::vector<std::uint32_t> bin_offsets;
    std::vector<std::uint32_t> bin_items;
    std::uint64_t clipped = 0;
};
struct PointChunk {
    std::vector<SetupPoint> points;
    std::vector<std::uint32_t> bin_offsets;
    std::vector<std::uint32_t> bin_items;
};

/// Input segments and points per chunk: fixed, so chunk c always holds the same primitives.
constexpr std::size_t k_chunk_lines = 4096;
constexpr std::size_t k_chunk_points = 4096;

/// Every line and point of one render() call, set up.
struct LinePointWork {
    std::vector<LineChunk> lines;
    std::vector<PointChunk> points;
    std::vector<PrimitiveRun> order;  ///< the mesh's runs, completed (see DrawMesh::order)
};

/// The marker a visibility entry holds for a pixel whose winner is a line or point fragment.
extern const SetupTriangle k_preshaded_fragment;

// lines.cpp
/// Sets up input segments [first, last) of the mesh into `chunk` and bins them.
void setup_line_chunk(const FrameContext& frame, std::size_t first, std::size_t last, LineChunk& chunk);
/// The diamond-exit fragments of `line` inside the tile, depth-tested and shaded.
void rasterize_line(const FrameContext& frame, const SetupLine& line, TileTarget& tile);
/// Whether the segment from a to b (24.8 fixed point, GL window space, y up) makes the fragment
/// whose centre is (cx, cy): GL 1.5 §3.4.1's rule with its (ε, ε²) perturbation, exactly.
bool diamond_exit_covers(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t cx,
                         std::int64_t cy);

// points.cpp
void setup_point_chunk(const FrameContext& frame, std::size_t first, std::size_t last, PointChunk& chunk);
void draw_point(const FrameContext& frame, const SetupPoint& point, TileTarget& tile);

// submission.cpp
/// Sizes `work` for the mesh: chunk counts and the completed run list.
void prepare_lines_and_points(const DrawMesh& mesh, LinePointWork& work);
/// Coverage and depth of everything binned to the tile, triangles, lines and points in
/// submission order (the triangles alone when there are no lines or points).
void rasterize_tile(const FrameContext& frame, const std::vector<Chunk>& chunks, const LinePointWork& work,
                    std::size_t tile, TileTarget& tile_target);
/// The colours of a line or point vertex lit with `material`, front side (GL selects the
/// front colour for points and lines): the vertex's own when they are the same.
ShadedVertex lit_for_material(const FrameContext& frame, std::uint32_t v, std::int32_t material);
/// The attributes of a line or point fragment, interpolated.
struct FragmentAttributes {
    float weight_b = 0.0f;  ///< a line's perspective-correct weight of its end b (0 for a point)
    glm::vec4 primary, secondary;
    glm::vec2 uv, uv1;      ///< texcoord sets 0 and 1
    glm::vec3 normal_eye;
    /// For the level of detail (GL's ρ of a segment, §3.8.8): sets 0 and 1 at the fragment centre
    /// projected on the line (t not clamped) and one pixel of length further along it; nothing
    /// changes across a width-1 line. A point's are all 0 (no change: magnification).
    glm::vec2 lod_from[2], lod_to[2];
};
/// The fragment's colour as fragment.cpp computes a triangle's (the material's texture units,
/// combine, colour sum), or what the debug view shows for it; with `trace`, the values used.
glm::vec4 line_point_color(const FrameContext& frame, std::int32_t material, const FragmentAttributes& a,
                           FragmentTrace* trace = nullptr);
/// For trace_pixel: the attributes rasterize_line shades its fragment at (column, gl_row) with,
/// and the segment parameter t of its depth.
FragmentAttributes line_fragment_attributes(const FrameContext& frame, const SetupLine& line, int column, int gl_row,
                                            double& depth_t);
FragmentAttributes point_fragment_attributes(const SetupPoint& point);
/// Writes a line or point fragment at image pixel (x, y) of the tile: counted, depth-tested,
/// and shaded when it wins. `shade` computes its attributes (only called when it wins).
template <class Attributes>
void write_fragment(const FrameContext& frame, TileTarget& tile, int x, int y, float z, std::int32_t material,
                    const Attributes& shade)
{
    // The tile's buffers are its own, `stride` entries a row; visible and preshaded k_tile_size.
    const std::size_t p = static_cast<std::size_t>((y - tile.y0) * tile.stride + (x - tile.x0));
    ++tile.fragments;
    if (tile.overdraw != nullptr) ++tile.overdraw[p];
    if (!(z < tile.depth[p])) return;  // GL_LESS (§4.1.6)
    tile.depth[p] = z;
    const std::size_t local = static_cast<std::size_t>((y - tile.y0) * k_tile_size + (x - tile.x0));
    tile.visible[local] = Visible{nullptr, &k_preshaded_fragment};
    tile.preshaded[local] = line_point_color(frame, material, shade());
}

/// Counts, then lists, the items of a chunk per screen tile (a compressed-row table), in
/// submission order inside each tile. `box(item, min_tx, min_ty, max_tx, max_ty)` gives the tiles.
template <class Item, class Box>
void bin_items(const FrameContext& frame, const std::vector<Item>& items, const Box& box,
               std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& list)
{
    const std::size_t tile_count = static_cast<std::size_t>(frame.tiles_x) * static_cast<std::size_t>(frame.tiles_y);
    offsets.assign(tile_count + 1, 0);
    const auto each_tile = [&](const Item& item, const auto& visit) {
        int x0, y0, x1, y1;
        box(item, x0, y0, x1, y1);
        for (int ty = y0; ty <= y1; ++ty) {
            for (int tx = x0; tx <= x1; ++tx) visit(static_cast<std::size_t>(ty * frame.tiles_x + tx));
        }
    };
    for (const Item& item : items) each_tile(item, [&](std::size_t t) { ++offsets[t + 1]; });
    for (std::size_t i = 0; i < tile_count; ++i) offsets[i + 1] += offsets[i];
    list.resize(offsets[tile_count]);
    std::vector<std::uint32_t> cursor(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < items.size(); ++i) {
        each_tile(items[i], [&](std::size_t t) { list[cursor[t]++] = static_cast<std::uint32_t>(i); });
    }
}

}  // namespace mmm::raster::detail

#pragma once
// The pipeline stages as functions, in the order render() calls them. Each lives in its own
// file (see pipeline.hpp for the map and the data they pass along).
#include <cstddef>
#include <cstdint>

#include "pipeline.hpp"

namespace mmm::raster::detail {

// render.cpp
/// Fills the frame's matrices, eye-space lights, guard band, textures and per-vertex arrays for
/// a draw of `mesh` (frame.width and frame.height set by the caller).
void prepare_frame(const DrawMesh& mesh, const Scene& scene, FrameContext& frame);

// transform.cpp
/// Eye, clip and window positions, eye normals and uv of mesh vertices [begin, end); the
/// outcodes, and the snapped window position of those inside (outcode 0).
void transform_vertices(FrameContext& frame, std::size_t begin, std::size_t end);

// vertex_lighting.cpp
/// Each vertex's own material: that of the first triangle using it (called by prepare_frame).
void assign_vertex_materials(FrameContext& frame);
/// The own lit colours (own material, front side) of transformed vertices [begin, end).
void light_vertices(FrameContext& frame, std::size_t begin, std::size_t end);
/// Whether a corner of vertex v in a triangle of `material`, back_lit or not, needs colours
/// other than the vertex's own.
bool needs_relit(const FrameContext& frame, std::uint32_t v, bool back_lit, std::int32_t material);
/// Lists in frame.relit, once each and in the order the triangles first use them, the
/// combinations the assembled triangles need beyond their vertices' own colours (needs every
/// vertex transformed). Single-threaded: the list's order is part of the result.
void find_relit_combinations(FrameContext& frame);
/// Lights entries [begin, end) of frame.relit.
void light_relit(FrameContext& frame, std::size_t begin, std::size_t end);
/// The relit colours of vertex v for (back_lit, material); null when none was listed.
const RelitColor* relit_color(const FrameContext& frame, std::uint32_t v, bool back_lit, std::int32_t material);
/// For trace_pixel: the lighting terms of mesh vertex v's own colours as light_vertices lit them
/// (false and nothing when lighting is off). Precondition: v was transformed.
bool trace_lighting(const FrameContext& frame, std::uint32_t v, LightingTrace& out);

// assemble.cpp
/// Twice the signed area of a snapped triangle in image space (y down): a triangle that is
/// counter-clockwise in GL's window space (y up), i.e. front-facing, has a *negative* value.
std::int64_t signed_area(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c);
/// Input triangle t, assembled: its vertices, material, the planes it must be clipped against,
/// and whether it shows its back under two-sided lighting.
struct Primitive {
    std::uint32_t v[3];
    std::int32_t material;
    std::uint8_t planes;  ///< clip planes some vertex is outside of; 0: no clipping
    bool back_lit;        ///< back-facing with two-sided lighting: lit with the negated normal
};
enum class Assembled : std::uint8_t {
    drawn,    ///< `out` is complete
    dropped,  ///< a bad index or position, outside the view volume, or zero area / edge-on
    culled,   ///< a back face with cull_back_faces
};
Assembled assemble_triangle(const FrameContext& frame, std::size_t t, Primitive& out);
/// Scene material `index`, or null for GL's default material (-1 or out of range).
const Material* material_at(const Scene& scene, std::int32_t index);

// clip.cpp
/// Clips the triangle (a, b, c) against the planes whose bits are set in `planes_to_clip`.
/// Writes the convex polygon into `out` (at most k_max_clipped_vertices) and returns its
/// vertex count (0 when nothing is left, else ≥ 3).
constexpr int k_max_clipped_vertices = 16;  // 3 + one per plane for a convex polygon, plus slack
int clip_triangle(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c, std::uint8_t planes_to_clip,
                  const ClipPlanes& planes, ShadedVertex* out);

/// Clips the segment (a, b) against the planes whose bits are set in `planes_to_clip`, as
/// clip_triangle clips a triangle's edge (the same intersection, to the bit, for one plane).
/// False when nothing is left.
bool clip_segment(ShadedVertex& a, ShadedVertex& b, std::uint8_t planes_to_clip, const ClipPlanes& planes);

// setup.cpp
/// The perspective division and the viewport transform of a clip position, before snapping.
struct WindowPosition {
    double x_ndc, y_ndc, z_ndc;
    double x_window, y_image, z_window;  ///< y_image = height - y_window; z_window clamped 0..1
};
WindowPosition window_position(const glm::vec4& clip, int width, int height);
/// Viewport transform and snapping of a vertex inside the guard band (outcode 0).
ScreenVertex to_screen(const glm::vec4& clip, int width, int height);
/// Orients a snapped triangle for the rasterizer (area > 0) and finds the pixels its bounding box
/// may cover within width × height. False when it can cover nothing (zero area, off screen).
bool make_setup_triangle(const ScreenVertex (&screen)[3], const std::uint32_t (&refs)[3], int width, int height,
                         SetupTriangle& out);
/// Sets up triangles [first, last) of the mesh into `chunk`: assembled, clipped, oriented, with
/// their colours from the lighting stage, and binned to tiles. The triangles go into `room`
/// (last - first of them; null: storage of the chunk's own) while they fit (SetupTriangles).
void setup_chunk(const FrameContext& frame, std::size_t first, std::size_t last, Chunk& chunk,
                 SetupTriangle* room = nullptr);

// rasterize.cpp: coverage and depth
/// The triangle that currently wins the depth test at a pixel (null: none yet).
struct Visible {
    const Chunk* chunk = nullptr;
    const SetupTriangle* triangle = nullptr;
};
struct TileTarget {
    int x0, y0, x1, y1;        ///< pixel rectangle of the tile, x1/y1 exclusive
    /// The tile's own buffers, row-major from (x0, y0), `stride` entries a row (render() gives
    /// each thread 64×64 buffers it reuses for every tile; the frame's planes get the finished
    /// tile afterwards).
    int stride;
    glm::vec4* color;
    float* depth;
    std::uint32_t* overdraw;   ///< per-pixel fragment count, or null when not needed
    Visible* visible;          ///< k_tile_size² entries, row-major from (x0, y0); all null on entry
    glm::vec4* preshaded = nullptr;  ///< k_tile_size² colours of line and point winners (lines_points.hpp)
    std::uint64_t fragments = 0;
};
/// Coverage and depth test of one triangle inside the tile; records the depth-test winners.
void rasterize_triangle(const FrameContext& frame, const Chunk& chunk, const SetupTriangle& triangle, TileTarget& tile);

/// For trace_pixel: edge i of `t` at the centre of pixel (x, y) with the fill rule's verdict, and
/// the triangle's doubled area (the values rasterize_triangle tests).
struct EdgeTrace {
    std::int64_t value;
    bool top_left;
    bool inside;
};
void trace_edges(const SetupTriangle& t, int x, int y, EdgeTrace (&out)[3], std::int64_t& area);

// fragment.cpp: the shading pass
/// Texture unit k's state for the primitives of a material (GL keeps it per draw call, so
/// triangles, lines and points of one material sample alike): its texture (null: the unit is
/// off), sampler, coordinate set and texture matrix.
struct UnitState {
    const Texture* texture;
    Sampler sampler;
    int set;           ///< 0: texcoord set 0; 1: set 1 (texcoords1)
    bool transformed;  ///< the texture matrix is not the identity
    glm::mat3 matrix;
};
/// `material` null: GL's default material (no texture).
UnitState unit_state(const FrameContext& frame, const Material* material, int k);
/// The (s, t) a unit samples at: its coordinate set through its texture matrix (GL 1.5 §2.11.2;
/// affine, so applying it after the perspective-correct interpolation is the same map as
/// transforming each vertex first). The identity is skipped: the coordinates stay the very bits.
inline glm::vec2 unit_st(const UnitState& u, glm::vec2 set0, glm::vec2 set1)
{
    const glm::vec2 st = u.set == 0 ? set0 : set1;
    if (!u.transformed) return st;
    const glm::mat3& m = u.matrix;
    return {m[0][0] * st.x + m[1][0] * st.y + m[2][0], m[0][1] * st.x + m[1][1] * st.y + m[2][1]};
}
/// Writes each pixel of the tile once (its winner shaded, or the background) and resets `visible`.
void shade_tile(const FrameContext& frame, TileTarget& tile);
/// For trace_pixel: the shading pass's values at pixel (x, y) of `t` (shade_tile's functions).
struct FragmentTrace {
    float weights[3];         ///< perspective-correct
    glm::vec4 primary, secondary;
    glm::vec2 uv;               ///< texcoord set 0 as interpolated
    const Texture* texture[2];  ///< null: the unit is off
    Sampler sampler[2];         ///< unit_sampler of each unit
    glm::vec2 st[2];            ///< where each unit samples: its set through its texture matrix
    float lambda[2];            ///< level of detail (trilinear units only)
    glm::vec4 color;            ///< fragment_color: what shade_tile writes
};
void trace_fragment(const FrameContext& frame, const Chunk& chunk, const SetupTriangle& t, int x, int y,
                    FragmentTrace& out);

// debug.cpp: the views made from the coverage counts and from the whole frame's depth
/// The coverage and overdraw views of a pixel covered `count` times (`color` when 0, or for the
/// other views).
glm::vec4 count_view_color(DebugView view, std::uint32_t count, const glm::vec4& color);
/// The depth view's range: the nearest and farthest window z below 1 of the whole frame.
struct DepthRange {
    float nearest;
    float farthest;
};
DepthRange depth_range(const float* depth, std::size_t pixels);
/// The depth view of a pixel at depth z: its grey level, or `color` where nothing was drawn.
glm::vec4 depth_view_color(float z, const DepthRange& range, const glm::vec4& color);

}  // namespace mmm::raster::detail

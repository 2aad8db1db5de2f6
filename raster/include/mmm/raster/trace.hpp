#pragma once
// Following one pixel through the pipeline, for learners: trace_pixel() evaluates a single pixel
// with the very stage functions render() runs (transform, lighting, clipping, snapping, the
// coverage and depth pass, the shading pass, the debug views, the 8-bit rounding), and returns
// every value it used along the way. It is a separate evaluation: render() does not know it exists, so tracing
// costs a draw nothing, and the traced colour is the rendered one to the bit (tests/trace).
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mmm/raster/raster.hpp"

namespace mmm::raster {

/// One light's share of a vertex colour (GL 1.5 §2.14.1, eq. 2.5): the colour adds
/// (ambient_diffuse + specular) · attenuation · spot (specular into the secondary colour with
/// separate specular), light by light after the base emission + ambient · global ambient.
struct TraceLight {
    int light = 0;  ///< index into Scene::lights
    glm::vec3 to_light{0.0f};  ///< unit vector from the vertex to the light, eye space
    float distance = 0.0f;     ///< 0 for a directional light
    float attenuation = 1.0f;
    float spot = 1.0f;         ///< 0: outside the cone, the light adds nothing
    glm::vec3 ambient_diffuse{0.0f};
    glm::vec3 specular{0.0f};
};

/// One corner of an input triangle on its way from the mesh to window space (transform, lighting, viewport and snapping).
struct TraceCorner {
    std::uint32_t vertex = 0;   ///< index into the DrawMesh arrays
    glm::vec3 position{0.0f};   ///< as drawn (morphed)
    bool has_normal = false, has_texcoord = false, has_color = false;
    glm::vec3 normal{0.0f};
    glm::vec2 texcoord{0.0f};
    glm::vec4 color{1.0f};
    glm::vec3 eye{0.0f};        ///< view · position
    glm::vec3 normal_eye{0.0f}; ///< normal matrix · normal, normalised
    glm::vec4 clip{0.0f};       ///< projection · eye
    glm::vec4 primary{1.0f};    ///< lit (or unlit vertex) colour of the shared vertex
    glm::vec4 secondary{0.0f};
    bool lit = false;           ///< lighting on: the terms below made primary and secondary
    glm::vec3 lighting_base{0.0f};  ///< emission + ambient · global ambient
    std::vector<TraceLight> lights;
    std::uint8_t outcode = 0;   ///< clip planes it is outside of; 0 = inside near, far and the guard band
    /// The viewport transform (in double, as setup.cpp computes it); meaningful when clip.w > 0.
    glm::dvec3 ndc{0.0};
    double window_x = 0.0, image_y = 0.0, window_z = 0.0;  ///< image_y = height - window y
    /// Snapped 24.8 fixed point (x, y in 1/256 pixel), window z and 1/w: only when outcode is 0.
    std::int32_t fixed_x = 0, fixed_y = 0;
    float z = 0.0f, inv_w = 0.0f;
};

/// One corner of a triangle as the rasterizer sees it (after clipping, with its colours for the
/// triangle's material and side, and after the reordering that makes its area positive).
struct TraceRasterVertex {
    bool mesh_vertex = true;  ///< false: made by clipping, or a mesh vertex with colours relit for this
                              ///< triangle's material or back side (not the vertex's own)
    std::uint32_t vertex = 0; ///< mesh vertex index when mesh_vertex
    std::int32_t fixed_x = 0, fixed_y = 0;
    float z = 0.0f, inv_w = 0.0f;
    glm::vec4 clip{0.0f};
    glm::vec4 primary{1.0f}, secondary{0.0f};
    glm::vec2 uv{0.0f};
    glm::vec2 uv1{0.0f};  ///< texcoord set 1
    glm::vec3 normal_eye{0.0f};
};

/// Edge i runs from corner i+1 to corner i+2 (opposite corner i).
struct TraceEdge {
    std::int64_t value = 0;  ///< E_i at the pixel centre, in (1/256 px)²
    bool top_left = false;   ///< top or left edge: a centre exactly on it (E = 0) is covered
    bool inside = false;     ///< E_i + bias ≥ 0, bias 0 for top-left edges, else -1
};

/// What a candidate is: the mesh's triangles, line segments and points are drawn in its
/// submission order (DrawMesh::order), so a pixel's candidates can be of all three kinds.
enum class TracePrimitive : std::uint8_t { triangle, line, point };

/// A primitive whose bounding box holds the pixel, in the order the tile pass met it.
struct TraceCandidate {
    TracePrimitive kind = TracePrimitive::triangle;
    /// The input primitive among those of its kind: a triangle (DrawMesh::indices / 3), a
    /// segment (line_indices / 2) or a point (point_indices).
    std::uint32_t primitive = 0;
    std::int32_t material = -1;
    int corner_count = 3;  ///< corners used: 3, a segment's ends a and b, or the point
    std::array<TraceRasterVertex, 3> corners{};
    std::int64_t doubled_area = 0;  ///< a triangle's, in (1/256 px)², > 0
    std::array<TraceEdge, 3> edges{};  ///< a triangle's
    /// A triangle: all three edges inside. A segment: GL's diamond-exit rule makes this
    /// fragment (§3.4.1). A point: the pixel holds its window position (§3.3).
    bool covered = false;
    float depth = 1.0f;    ///< window z at the centre (when covered)
    float depth_before = 1.0f;  ///< the depth buffer's value when it arrived (GL_LESS against it)
    bool passed = false;        ///< covered and depth < depth_before: it became the visible one
};

/// What a texture unit gave the winning fragment.
struct TraceTexel {
    int i = 0, j = 0;  ///< texel column and row, j counted from the bottom row, wrapped
    float weight = 1.0f;
    glm::vec4 value{0.0f};
};
struct TraceLevel {
    int level = 0;  ///< mip level, 0 = the image itself
    int width = 0, height = 0;
    float weight = 1.0f;  ///< the level's share (trilinear), else 1
    std::vector<TraceTexel> texels;  ///< 1 (nearest) or 4 (bilinear), in the filter's sum order
};
struct TraceTextureUnit {
    int unit = 0;     ///< 0 or 1
    int texture = -1; ///< index into Scene::textures
    Filter filter = Filter::bilinear;
    glm::vec2 st{0.0f};   ///< where it samples: its texcoord set through its texture matrix
    float lambda = 0.0f;  ///< level of detail (trilinear only)
    std::vector<TraceLevel> levels;
    glm::vec4 sample{1.0f};  ///< the filtered value
};

/// The shading of the visible fragment (the shading pass, fragment.cpp).
/// For a segment the weights are its ends a and b's: (1 − t, t, 0) with §3.4.1's t (depth's
/// from the snapped ends, the attributes' perspective-correct from the unsnapped ones); a point
/// has (1, 0, 0).
struct TraceFragment {
    std::array<double, 3> barycentric{};   ///< E_i / area: screen-space weights (depth uses these)
    std::array<float, 3> perspective{};    ///< λ_i ∝ E'_i / w_i, normalised, E'_i the edge functions of the
                                           ///< unsnapped window positions: colours and uv use these
    glm::vec4 primary{1.0f}, secondary{0.0f};
    glm::vec2 uv{0.0f};
    std::vector<TraceTextureUnit> textures;  ///< the units the material uses
    float blend = 0.0f;
    glm::vec4 color{0.0f};  ///< the fragment colour (or what the debug view shows instead)
};

struct PixelTrace {
    int x = 0, y = 0;             ///< the pixel, row 0 = top
    int width = 0, height = 0;    ///< the image
    bool inside = false;          ///< false: the pixel is outside the image; nothing else is set
    std::int64_t centre_x = 0, centre_y = 0;  ///< its centre in 24.8 fixed point
    DebugView debug_view = DebugView::none;
    std::vector<TraceCandidate> candidates;
    int winner = -1;                          ///< index into candidates, -1 = background
    std::array<TraceCorner, 3> winner_corners{};  ///< the winner's input corners, as in the mesh
    int winner_corner_count = 0;              ///< 3, 2 or 1 (the winner's corner_count), 0: background
    TraceFragment fragment;                   ///< set when there is a winner
    std::uint32_t coverage_count = 0;         ///< fragments at this pixel (overdraw view's n)
    glm::vec4 color{0.0f};                    ///< the framebuffer's value
    std::array<std::uint8_t, 4> rgba8{};      ///< Framebuffer::to_rgba8 of it
};

/// Traces pixel (x, y) of render(mesh, scene, ...). Same inputs, same values as the render.
/// Slow next to a render's share of one pixel (it transforms every vertex and sets up every
/// triangle, single-threaded, and the depth view draws the whole image for its depth range).
PixelTrace trace_pixel(const DrawMesh& mesh, const Scene& scene, int x, int y);

/// One mesh vertex through the transform, the lighting stage and the viewport, as render() transforms and lights it (lit
/// with the material of the first triangle that uses it). Precondition: vertex < positions.size().
TraceCorner trace_vertex(const DrawMesh& mesh, const Scene& scene, std::uint32_t vertex);

}  // namespace mmm::raster

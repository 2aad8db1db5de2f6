// Stage 8: the shading pass (GL 1.5 §3.5.1 eq. 3.6 interpolation, §3.8 texturing, §3.9 colour
// sum), and the debug views that replace a visible fragment's colour.
//
// The coverage pass (rasterize.cpp) leaves, per pixel of the tile, the triangle that won the
// depth test. shade_tile then computes each such pixel's colour once: the triangle's set-up
// (prepare_shading) is taken once per tile, its pixels are walked in runs along each row, and a
// fragment's colour (fragment_color) is the perspective-correct interpolation of its corners'
// colours and uv (interpolate.hpp), the textures (texture.cpp: sample4, combine4) or a debug
// view's colour.
#include <array>
#include <cmath>
#include <cstddef>

#include "edge.hpp"
#include "interpolate.hpp"
#include "lines_points.hpp"
#include "stages.hpp"
#include "texture.hpp"

namespace mmm::raster::detail {

namespace {

const Texture* texture_of(const FrameContext& frame, int index)
{
    if (index < 0 || static_cast<std::size_t>(index) >= frame.textures.size()) return nullptr;
    const Texture* t = frame.textures[static_cast<std::size_t>(index)];
    return (t != nullptr && t->width > 0 && t->height > 0) ? t : nullptr;
}

/// Edge i (from vertex i+1 to vertex i+2) between the unsnapped window positions, in pixels:
/// E(p) = dx (p.y - ay) - dy (p.x - ax), the integer edge function's formula in double.
struct WindowEdge {
    double ax, ay, dx, dy;
};

/// One texture unit's state for a triangle (set 0 is lanes 0, 1 of the interpolated uv, set 1
/// lanes 2, 3).
struct UnitShading : UnitState {
    bool trilinear;
};

/// What is constant over one triangle, for shading its pixels.
struct TriangleShading {
    const SetupTriangle* triangle = nullptr;
    const ShadedVertex* v[3];
    float inv_w[3];
    Edge edges[3];             ///< snapped; at_start = E at the centre of pixel (0, 0)
    WindowEdge window[3];      ///< the same edges between the unsnapped positions
    bool unsnapped_weights;    ///< weight attributes with `window` (else with the snapped edges)
    Interpolant4 primary;      ///< the vertices' values and differences, taken once (float4.hpp)
    Interpolant4 secondary;
    Interpolant4 uv;           ///< (u, v) of set 0, (u, v) of set 1
    UnitShading unit[2];
    bool separate_specular;
    bool bilinear_pair;        ///< both textures, both bilinear: sampled together
    double wire_threshold[3];  ///< e_i below this: within half a pixel of edge i
};

/// The snapped edge values at a pixel centre: the integers the coverage pass tested.
struct EdgeValues {
    std::int64_t e0, e1, e2;
};
/// A fragment being shaded: its pixel and the snapped edge values there.
struct Fragment {
    int x, y;
    EdgeValues e;
};

// E_i at the centre of pixel (x, y), from the values at pixel (0, 0): exact, so the shading
// pass sees the very integers the coverage pass tested.
EdgeValues edges_at(const TriangleShading& s, int x, int y)
{
    const auto at = [&](const Edge& e) { return e.at_start + e.step_x * x + e.step_y * y; };
    return {at(s.edges[0]), at(s.edges[1]), at(s.edges[2])};
}

}  // namespace

UnitState unit_state(const FrameContext& frame, const Material* material, int k)
{
    UnitState u;
    u.texture = material ? texture_of(frame, k == 0 ? material->texture0 : material->texture1) : nullptr;
    u.sampler = unit_sampler(*frame.scene, material, k);
    u.set = material && (k == 0 ? material->texcoord0 : material->texcoord1) == 1 ? 1 : 0;
    u.matrix = material ? (k == 0 ? material->texture_matrix0 : material->texture_matrix1) : glm::mat3(1.0f);
    u.transformed = u.matrix != glm::mat3(1.0f);
    return u;
}

namespace {

float fract(float v) { return v - std::floor(v); }

// The perspective-correct weights at the centre of pixel (x, y), from the unsnapped window
// positions (interpolate.hpp says why). Evaluated directly at every pixel, never stepped, so
// every caller gets the same bits for the same pixel. A sliver that snapping changed much
// (prepare_shading), or a pixel where the unsnapped sum is not positive, takes the snapped edges,
// whose weights are in 0..1 at every covered pixel.
PerspectiveWeights weights_at(const TriangleShading& s, int x, int y)
{
    const double px = static_cast<double>(x) + 0.5;
    const double py = static_cast<double>(y) + 0.5;
    const auto at = [&](const WindowEdge& e) { return e.dx * (py - e.ay) - e.dy * (px - e.ax); };
    PerspectiveWeights w{1.0f, 0.0f, 0.0f};
    if (s.unsnapped_weights &&
        perspective_weights(at(s.window[0]), at(s.window[1]), at(s.window[2]), s.inv_w[0], s.inv_w[1], s.inv_w[2], w)) {
        return w;
    }
    const EdgeValues e = edges_at(s, x, y);
    perspective_weights(static_cast<double>(e.e0), static_cast<double>(e.e1), static_cast<double>(e.e2), s.inv_w[0],
                        s.inv_w[1], s.inv_w[2], w);
    return w;
}

glm::vec2 uv_of(Float4 uv) { return {uv[0], uv[1]}; }

Float4 uv4_at(const TriangleShading& s, int x, int y)
{
    const PerspectiveWeights w = weights_at(s, x, y);
    return interpolate4(s.uv, w.l1, w.l2);
}

glm::vec2 uv_at(const TriangleShading& s, int x, int y) { return uv_of(uv4_at(s, x, y)); }

// The (s, t) a unit samples at, from the interpolated lanes.
glm::vec2 unit_st(const UnitShading& u, Float4 uv)
{
    return unit_st(static_cast<const UnitState&>(u), glm::vec2(uv[0], uv[1]), glm::vec2(uv[2], uv[3]));
}

// GL 1.5 §3.8.8: λ from the screen-space derivatives of (s, t). mmm takes them as the
// differences to the neighbouring pixel centres (x + 1 and y + 1, evaluated with the same
// interpolation, like a GPU's 2×2 quad), which needs nothing but two more weight evaluations.
float lod_at(const TriangleShading& s, const UnitShading& u, glm::vec2 st, const Fragment& f)
{
    return level_of_detail(*u.texture, unit_st(u, uv4_at(s, f.x + 1, f.y)) - st, unit_st(u, uv4_at(s, f.x, f.y + 1)) - st);
}

// Unit u's texel at the fragment (white when the unit is off).
Float4 unit_texel(const TriangleShading& s, const UnitShading& u, glm::vec2 st, const Fragment& f)
{
    if (u.texture == nullptr) return splat(1.0f);
    const float lambda = u.trilinear ? lod_at(s, u, st, f) : 0.0f;
    return sample4(*u.texture, u.sampler, st, lambda);
}

// The fragment's colour: Gouraud colours, the two textures through GL_COMBINE/GL_INTERPOLATE,
// modulated by the primary colour, plus the secondary colour (§3.8.13, §3.9).
Float4 shade_fragment(const FrameContext& frame, const TriangleShading& s, const Fragment& f)
{
    const PerspectiveWeights w = weights_at(s, f.x, f.y);
    const Float4 primary = interpolate4(s.primary, w.l1, w.l2);
    const Float4 secondary = s.separate_specular ? interpolate4(s.secondary, w.l1, w.l2) : Float4{};
    const UnitShading& u0 = s.unit[0];
    const UnitShading& u1 = s.unit[1];
    if (u0.texture == nullptr && u1.texture == nullptr) {
        // Texturing off: GL's colour sum (§3.9), primary + secondary, clamped.
        return clamp01(primary + secondary);
    }
    const Float4 uv = interpolate4(s.uv, w.l1, w.l2);
    const glm::vec2 st0 = unit_st(u0, uv);
    const glm::vec2 st1 = unit_st(u1, uv);
    const float blend = frame.scene->blend;
    if (s.bilinear_pair) {
        const TexelPair texels = sample_bilinear_pair(*u0.texture, u0.sampler, st0, *u1.texture, u1.sampler, st1);
        return combine4(texels.texel0, texels.texel1, blend, primary, secondary);
    }
    const Float4 texel0 = unit_texel(s, u0, st0, f);
    const Float4 texel1 = unit_texel(s, u1, st1, f);
    // A material with one texture: that texture alone (blend 0 selects texture 0 exactly).
    if (u1.texture == nullptr) return combine4(texel0, texel0, 0.0f, primary, secondary);
    if (u0.texture == nullptr) return combine4(texel1, texel1, 0.0f, primary, secondary);
    return combine4(texel0, texel1, blend, primary, secondary);
}

// The debug views that replace a visible fragment's colour (debug.cpp finishes the others).
// normals: the eye-space normal mapped from -1..1 to 0..1 (x red, y green, z blue).
glm::vec4 normals_color(const TriangleShading& s, const Fragment& f)
{
    const PerspectiveWeights w = weights_at(s, f.x, f.y);
    glm::vec3 n = interpolate(w, s.v[0]->normal_eye, s.v[1]->normal_eye, s.v[2]->normal_eye);
    const float length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (length > 0.0f) n = n / length;
    return glm::vec4(n * 0.5f + glm::vec3(0.5f), 1.0f);
}
// uv: (fract(u), fract(v), 0).
glm::vec4 uv_color(const TriangleShading& s, const Fragment& f)
{
    const glm::vec2 uv = uv_at(s, f.x, f.y);
    return glm::vec4(fract(uv.x), fract(uv.y), 0.0f, 1.0f);
}
// wireframe: white within half a pixel inside an edge (of the snapped triangle, which is the
// one covering the pixels).
bool on_wire(const TriangleShading& s, const EdgeValues& e)
{
    return static_cast<double>(e.e0) < s.wire_threshold[0] || static_cast<double>(e.e1) < s.wire_threshold[1] ||
           static_cast<double>(e.e2) < s.wire_threshold[2];
}

// The colour of a visible fragment, or what a debug view shows instead.
glm::vec4 fragment_color(const FrameContext& frame, const TriangleShading& s, const Fragment& f)
{
    switch (frame.scene->debug_view) {
    case DebugView::normals: return normals_color(s, f);
    case DebugView::uv: return uv_color(s, f);
    case DebugView::triangle_id: return triangle_id_color(s.triangle->triangle_id);
    case DebugView::wireframe: return on_wire(s, f.e) ? glm::vec4(1.0f) : to_vec4(shade_fragment(frame, s, f));
    default: return to_vec4(shade_fragment(frame, s, f));
    }
}

// Not inlined: it runs about once per triangle and tile, and inlined its registers crowd the
// per-pixel loops around it.
[[gnu::noinline]] void prepare_shading(const FrameContext& frame, const Chunk& chunk, const SetupTriangle& t, TriangleShading& s)
{
    s.triangle = &t;
    double window_x[3], window_y[3];
    for (int i = 0; i < 3; ++i) {
        const ScreenVertex& screen = screen_of(frame, chunk, t.vertex[i]);
        s.v[i] = &shaded_of(frame, chunk, t.vertex[i]);
        s.inv_w[i] = screen.inv_w;
        s.edges[i] = make_edge(t.x[(i + 1) % 3], t.y[(i + 1) % 3], t.x[(i + 2) % 3], t.y[(i + 2) % 3], k_subpixel_half,
                               k_subpixel_half);
        // The unsnapped position (snapped / 256 is exact).
        const double one = static_cast<double>(k_subpixel_one);
        window_x[i] = static_cast<double>(screen.x) / one + static_cast<double>(screen.x_offset);
        window_y[i] = static_cast<double>(screen.y) / one + static_cast<double>(screen.y_offset);
    }
    for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3, b = (i + 2) % 3;
        s.window[i] = {window_x[a], window_y[a], window_x[b] - window_x[a], window_y[b] - window_y[a]};
    }
    // The unsnapped weights extrapolate a little at covered pixels just outside the unsnapped
    // triangle (by up to 1/512 pixel over its height). That stays small unless snapping changed
    // the triangle much: a sliver whose unsnapped area is below half its snapped area (or of
    // the other sign, or zero) keeps the snapped weights, as before.
    const WindowEdge& e01 = s.window[2];  // vertex 0 → vertex 1
    const double unsnapped_area = e01.dx * (window_y[2] - window_y[0]) - e01.dy * (window_x[2] - window_x[0]);
    const double snapped_area =
        static_cast<double>(doubled_area(t)) / static_cast<double>(k_subpixel_one * k_subpixel_one);
    s.unsnapped_weights = unsnapped_area >= 0.5 * snapped_area;
    const ShadedVertex &a = *s.v[0], &b = *s.v[1], &c = *s.v[2];
    s.primary = make_interpolant(to_float4(a.primary), to_float4(b.primary), to_float4(c.primary));
    s.secondary = make_interpolant(to_float4(a.secondary), to_float4(b.secondary), to_float4(c.secondary));
    const auto uv4 = [](const ShadedVertex& v) { return Float4{v.uv.x, v.uv.y, v.uv1.x, v.uv1.y}; };
    s.uv = make_interpolant(uv4(a), uv4(b), uv4(c));
    const Scene& scene = *frame.scene;
    const Material* material = material_at(scene, t.material);
    for (int k = 0; k < 2; ++k) {
        UnitShading& u = s.unit[k];
        static_cast<UnitState&>(u) = unit_state(frame, material, k);
        u.trilinear = u.sampler.filter == Filter::trilinear;
    }
    s.separate_specular = scene.color_control == ColorControl::separate_specular;
    s.bilinear_pair = s.unit[0].texture != nullptr && s.unit[1].texture != nullptr &&
                      s.unit[0].sampler.filter == Filter::bilinear && s.unit[1].sampler.filter == Filter::bilinear;
    if (scene.debug_view == DebugView::wireframe) {
        // Distance of p to edge i in pixels is E_i / (|edge i| · 256), |edge| in 1/256 px.
        for (int i = 0; i < 3; ++i) {
            const double dx = t.x[(i + 2) % 3] - t.x[(i + 1) % 3];
            const double dy = t.y[(i + 2) % 3] - t.y[(i + 1) % 3];
            s.wire_threshold[i] = 0.5 * static_cast<double>(k_subpixel_one) * std::sqrt(dx * dx + dy * dy);
        }
    }
}

// Shades pixels [x_begin, x_end) of row y, all won by the triangle of `s`, and resets their
// visibility entries. Along the run the snapped edge values step right by exact integer
// additions: the very values edges_at would compute at each pixel.
[[gnu::noinline]] void shade_run(const FrameContext& frame, const TriangleShading& s, int x_begin, int x_end, int y,
                                 glm::vec4* color_row, Visible* visible_row)
{
    Fragment f{x_begin, y, edges_at(s, x_begin, y)};
    for (; f.x < x_end; ++f.x) {
        color_row[f.x] = fragment_color(frame, s, f);
        visible_row[f.x] = Visible{};
        f.e = {f.e.e0 + s.edges[0].step_x, f.e.e1 + s.edges[1].step_x, f.e.e2 + s.edges[2].step_x};
    }
}

// The shading set-ups of the triangles met in a tile, so that a triangle is prepared about
// once per tile rather than at every run of its pixels (a 64-pixel row crosses a dozen small
// triangles, and the next row mostly the same ones). Direct-mapped by the triangle's place in
// its chunk's array, where neighbouring triangles sit next to each other. A set-up is a pure
// function of its triangle: which entry holds it never changes a bit.
class ShadingCache {
public:
    const TriangleShading& get(const FrameContext& frame, const Visible& v)
    {
        const auto slot = static_cast<std::size_t>(v.triangle - v.chunk->triangles.data()) % k_entries;
        TriangleShading& entry = entries_[slot];
        if (entry.triangle != v.triangle) prepare_shading(frame, *v.chunk, *v.triangle, entry);
        return entry;
    }

private:
    static constexpr std::size_t k_entries = 32;
    std::array<TriangleShading, k_entries> entries_{};
};

}  // namespace

void shade_tile(const FrameContext& frame, TileTarget& tile)
{
    // Deferred shading: the coverage pass left, per pixel, the triangle that won the depth test.
    // Shading is a pure function of (triangle, pixel), so shading only the winner gives the same
    // bits as shading every passing fragment in order and keeping the last, without the work.
    // Every pixel of the tile is written exactly once here (background where nothing won), and
    // the visibility entries are reset on the way, ready for the next tile (an entry with no
    // triangle is already the reset value: the coverage pass writes both pointers together).
    const DebugView view = frame.scene->debug_view;
    const bool shade = view != DebugView::depth && view != DebugView::coverage && view != DebugView::overdraw;
    const glm::vec4 background = frame.scene->background;
    const std::size_t stride = static_cast<std::size_t>(tile.stride);
    const int x0 = tile.x0, x1 = tile.x1;
    const auto tile_row = [&](int y) { return tile.color + static_cast<std::size_t>(y - tile.y0) * stride; };
    if (!shade) {  // the depth, coverage and overdraw views: debug.cpp fills the pixels in
        for (int y = tile.y0; y < tile.y1; ++y) std::fill(tile_row(y), tile_row(y) + (x1 - x0), background);
        std::fill(tile.visible, tile.visible + static_cast<std::size_t>(k_tile_size * k_tile_size), Visible{});
        return;
    }
    ShadingCache cache;
    for (int y = tile.y0; y < tile.y1; ++y) {
        Visible* visible_row = tile.visible + static_cast<std::size_t>((y - tile.y0) * k_tile_size - x0);
        glm::vec4* color_row = tile_row(y) - x0;  // indexed by x, as visible_row
        for (int x = x0; x < x1;) {
            const SetupTriangle* triangle = visible_row[x].triangle;
            if (triangle == nullptr) {
                color_row[x++] = background;
                continue;
            }
            if (triangle == &k_preshaded_fragment) {  // a line or point won: shaded already
                color_row[x] = tile.preshaded[static_cast<std::size_t>((y - tile.y0) * k_tile_size + (x - x0))];
                visible_row[x++] = Visible{};
                continue;
            }
            int run_end = x + 1;
            while (run_end < x1 && visible_row[run_end].triangle == triangle) ++run_end;
            shade_run(frame, cache.get(frame, visible_row[x]), x, run_end, y, color_row, visible_row);
            x = run_end;
        }
    }
}

// The shading pass's values at one pixel, for trace_pixel (trace.cpp): prepare_shading and the
// pass's own functions, evaluated once.
void trace_fragment(const FrameContext& frame, const Chunk& chunk, const SetupTriangle& t, int x, int y,
                    FragmentTrace& out)
{
    TriangleShading s;
    prepare_shading(frame, chunk, t, s);
    const Fragment f{x, y, edges_at(s, x, y)};
    const PerspectiveWeights w = weights_at(s, x, y);
    out.weights[0] = w.l0;
    out.weights[1] = w.l1;
    out.weights[2] = w.l2;
    out.primary = to_vec4(interpolate4(s.primary, w.l1, w.l2));
    out.secondary = s.separate_specular ? to_vec4(interpolate4(s.secondary, w.l1, w.l2)) : glm::vec4(0.0f);
    const Float4 uv = interpolate4(s.uv, w.l1, w.l2);
    out.uv = uv_of(uv);
    for (int k = 0; k < 2; ++k) {
        const UnitShading& u = s.unit[k];
        out.texture[k] = u.texture;
        out.sampler[k] = u.sampler;
        out.st[k] = unit_st(u, uv);
        out.lambda[k] = u.texture != nullptr && u.trilinear ? lod_at(s, u, out.st[k], f) : 0.0f;
    }
    out.color = fragment_color(frame, s, f);
}

}  // namespace mmm::raster::detail

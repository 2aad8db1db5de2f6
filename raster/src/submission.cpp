// The submission order between triangles, lines and points, and what lines and points share:
// their lighting (one colour per vertex and material, front side) and their fragments' colour.
//
// A tile draws its triangles, lines and points in the order the mesh's runs give (DrawMesh::
// order). Each kind's items reach the tile in submission order (chunks in order, each chunk's
// bin in order), so one cursor per kind walks them: a run of n items of a kind advances that
// kind's cursor past the next n input ids. A mesh of triangles only takes the loop it always
// took.
#include <algorithm>
#include <cmath>

#include "lines_points.hpp"
#include "texture.hpp"

namespace mmm::raster::detail {

const SetupTriangle k_preshaded_fragment{};

namespace {

const Material& material_or_default(const Scene& scene, std::int32_t index)
{
    static const Material k_gl_default{};
    if (index < 0 || static_cast<std::size_t>(index) >= scene.materials.size()) return k_gl_default;
    return scene.materials[static_cast<std::size_t>(index)];
}

float fract(float v) { return v - std::floor(v); }

// Walks one kind's items binned to a tile, chunk after chunk, in submission order.
template <class ChunkT, class Items, class Id, class Draw>
class Cursor {
public:
    Cursor(const std::vector<ChunkT>& chunks, std::size_t tile, Items items, Id id, Draw draw)
        : chunks_(chunks), tile_(tile), items_(items), id_(id), draw_(draw)
    {
        if (!chunks_.empty()) position_ = chunks_[0].bin_offsets[tile_];
    }
    /// Draws the items whose input id is below `end`.
    void draw_until(std::uint64_t end)
    {
        while (chunk_ < chunks_.size()) {
            const ChunkT& c = chunks_[chunk_];
            if (position_ >= c.bin_offsets[tile_ + 1]) {
                if (++chunk_ < chunks_.size()) position_ = chunks_[chunk_].bin_offsets[tile_];
                continue;
            }
            const auto& item = items_(c)[c.bin_items[position_]];
            if (id_(item) >= end) return;
            draw_(c, item);
            ++position_;
        }
    }

private:
    const std::vector<ChunkT>& chunks_;
    std::size_t tile_;
    Items items_;
    Id id_;
    Draw draw_;
    std::size_t chunk_ = 0;
    std::uint32_t position_ = 0;
};
template <class ChunkT, class Items, class Id, class Draw>
Cursor<ChunkT, Items, Id, Draw> make_cursor(const std::vector<ChunkT>& chunks, std::size_t tile, Items items, Id id, Draw draw)
{
    return Cursor<ChunkT, Items, Id, Draw>(chunks, tile, items, id, draw);
}

}  // namespace

void prepare_lines_and_points(const DrawMesh& mesh, LinePointWork& work)
{
    const std::size_t lines = mesh.line_indices.size() / 2;
    const std::size_t points = mesh.point_indices.size();
    work.lines.resize((lines + k_chunk_lines - 1) / k_chunk_lines);
    work.points.resize((points + k_chunk_points - 1) / k_chunk_points);
    // The runs as given, then whatever of each kind they did not reach (triangles, lines, points).
    work.order.assign(mesh.order.begin(), mesh.order.end());
    std::uint64_t listed[3] = {0, 0, 0};
    for (const PrimitiveRun& run : mesh.order) listed[static_cast<int>(run.kind) % 3] += run.count;
    const std::uint64_t totals[3] = {mesh.indices.size() / 3, lines, points};
    for (int kind = 0; kind < 3; ++kind) {
        if (listed[kind] >= totals[kind]) continue;
        const std::uint64_t rest = std::min<std::uint64_t>(totals[kind] - listed[kind], 0xFFFFFFFFu);
        work.order.push_back({static_cast<PrimitiveKind>(kind), static_cast<std::uint32_t>(rest)});
    }
}

void rasterize_tile(const FrameContext& frame, const std::vector<Chunk>& chunks, const LinePointWork& work,
                    std::size_t tile, TileTarget& tile_target)
{
    if (work.lines.empty() && work.points.empty()) {  // triangles only: submission order is chunk order
        for (const Chunk& chunk : chunks) {
            for (std::uint32_t i = chunk.bin_offsets[tile]; i < chunk.bin_offsets[tile + 1]; ++i) {
                rasterize_triangle(frame, chunk, chunk.triangles[chunk.bin_items[i]], tile_target);
            }
        }
        return;
    }
    auto triangles = make_cursor(
        chunks, tile, [](const Chunk& c) -> const SetupTriangles& { return c.triangles; },
        [](const SetupTriangle& t) { return std::uint64_t{t.triangle_id}; },
        [&](const Chunk& c, const SetupTriangle& t) { rasterize_triangle(frame, c, t, tile_target); });
    auto lines = make_cursor(
        work.lines, tile, [](const LineChunk& c) -> const std::vector<SetupLine>& { return c.lines; },
        [](const SetupLine& l) { return std::uint64_t{l.line_id}; },
        [&](const LineChunk&, const SetupLine& l) { rasterize_line(frame, l, tile_target); });
    auto points = make_cursor(
        work.points, tile, [](const PointChunk& c) -> const std::vector<SetupPoint>& { return c.points; },
        [](const SetupPoint& p) { return std::uint64_t{p.point_id}; },
        [&](const PointChunk&, const SetupPoint& p) { draw_point(frame, p, tile_target); });
    std::uint64_t drawn[3] = {0, 0, 0};  // input ids already passed, per kind
    for (const PrimitiveRun& run : work.order) {
        const int kind = static_cast<int>(run.kind) % 3;
        drawn[kind] += run.count;
        if (kind == 0) triangles.draw_until(drawn[kind]);
        if (kind == 1) lines.draw_until(drawn[kind]);
        if (kind == 2) points.draw_until(drawn[kind]);
    }
}

ShadedVertex lit_for_material(const FrameContext& frame, std::uint32_t v, std::int32_t material)
{
    ShadedVertex out = frame.shaded[v];
    const Scene& scene = *frame.scene;
    // The vertex's own colours were lit with its own material, front side; unlit, they are
    // the vertex colour whatever the material.
    if (!scene.lighting || material == frame.material_of_vertex(v)) return out;
    const DrawMesh& mesh = *frame.mesh;
    const glm::vec4 color = mesh.colors.size() == mesh.positions.size() ? mesh.colors[v] : glm::vec4(1.0f);
    const VertexColor lit =
        light_vertex(frame.eye_positions[v], out.normal_eye, material_or_default(scene, material), color, frame.lights, scene);
    out.primary = lit.primary;
    out.secondary = lit.secondary;
    return out;
}

namespace {

// A line or point fragment's view colour, or nothing when it is shaded as usual.
bool debug_view_color(const Scene& scene, const FragmentAttributes& a, glm::vec4& out)
{
    switch (scene.debug_view) {
    case DebugView::normals: {
        glm::vec3 n = a.normal_eye;
        const float length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
        if (length > 0.0f) n = n / length;
        out = glm::vec4(n * 0.5f + glm::vec3(0.5f), 1.0f);
        return true;
    }
    case DebugView::uv: out = glm::vec4(fract(a.uv.x), fract(a.uv.y), 0.0f, 1.0f); return true;
    case DebugView::triangle_id: out = glm::vec4(1.0f); return true;  // not a triangle: white
    case DebugView::depth:
    case DebugView::coverage:
    case DebugView::overdraw: out = scene.background; return true;  // made from whole buffers (debug.cpp)
    default: return false;
    }
}

}  // namespace

glm::vec4 line_point_color(const FrameContext& frame, std::int32_t material_index, const FragmentAttributes& a,
                           FragmentTrace* trace)
{
    const Scene& scene = *frame.scene;
    // As fragment.cpp's shade_fragment: the material's two units through GL_COMBINE/
    // GL_INTERPOLATE, modulated by the primary colour, plus the secondary colour (§3.8.13, §3.9).
    const Float4 primary = to_float4(a.primary);
    const Float4 secondary = scene.color_control == ColorControl::separate_specular ? to_float4(a.secondary) : Float4{};
    const Material* material = material_at(scene, material_index);
    Float4 texel[2] = {splat(1.0f), splat(1.0f)};
    const UnitState units[2] = {unit_state(frame, material, 0), unit_state(frame, material, 1)};
    for (int k = 0; k < 2; ++k) {
        const UnitState& u = units[k];
        const glm::vec2 st = unit_st(u, a.uv, a.uv1);
        float lambda = 0.0f;
        if (u.texture != nullptr && u.sampler.filter == Filter::trilinear)
            lambda = level_of_detail(*u.texture, unit_st(u, a.lod_to[0], a.lod_to[1]) - unit_st(u, a.lod_from[0], a.lod_from[1]),
                                     glm::vec2(0.0f));
        if (u.texture != nullptr) texel[k] = sample4(*u.texture, u.sampler, st, lambda);
        if (trace == nullptr) continue;
        trace->texture[k] = u.texture;
        trace->sampler[k] = u.sampler;
        trace->st[k] = st;
        trace->lambda[k] = lambda;
    }
    glm::vec4 color;
    if (!debug_view_color(scene, a, color)) {
        if (units[0].texture == nullptr && units[1].texture == nullptr) color = to_vec4(clamp01(primary + secondary));
        else if (units[1].texture == nullptr) color = to_vec4(combine4(texel[0], texel[0], 0.0f, primary, secondary));
        else if (units[0].texture == nullptr) color = to_vec4(combine4(texel[1], texel[1], 0.0f, primary, secondary));
        else color = to_vec4(combine4(texel[0], texel[1], scene.blend, primary, secondary));
    }
    if (trace != nullptr) {
        trace->weights[0] = 1.0f - a.weight_b;
        trace->weights[1] = a.weight_b;
        trace->weights[2] = 0.0f;
        trace->primary = a.primary;
        trace->secondary = scene.color_control == ColorControl::separate_specular ? a.secondary : glm::vec4(0.0f);
        trace->uv = a.uv;
        trace->color = color;
    }
    return color;
}

}  // namespace mmm::raster::detail

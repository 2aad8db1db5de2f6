// Stage 2: the lit colours of the vertices (GL 1.5 §2.14), computed once for every
// (vertex, material, side) a triangle uses, before any triangle is set up.
//
// GL lights a vertex with the material current when it is sent, front and (two-sided lighting)
// back. mmm sends each mesh vertex once, so it lights it with the material of the first triangle
// that uses it, front side: the vertex's *own* colours, in FrameContext::shaded. A vertex shared
// by triangles of another material, or a corner of a back face under two-sided lighting (lit
// with −n), needs other colours: find_relit_combinations lists each such combination once, in
// the order the triangles first use it, and light_relit lights the list. Setup then only reads
// colours (relit_color), never the lighting code.
#include <algorithm>

#include "lighting.hpp"
#include "stages.hpp"

namespace mmm::raster::detail {

namespace {

const Material& material_or_default(const Scene& scene, std::int32_t index)
{
    static const Material k_gl_default{};
    if (index < 0 || static_cast<std::size_t>(index) >= scene.materials.size()) return k_gl_default;
    return scene.materials[static_cast<std::size_t>(index)];
}

glm::vec4 vertex_color(const DrawMesh& mesh, std::uint32_t v)
{
    // GL's default current colour is (1, 1, 1, 1).
    return mesh.colors.size() == mesh.positions.size() ? mesh.colors[v] : glm::vec4(1.0f);
}

// The lit colours of vertex v with `material`, lit with `normal` (its eye normal or the negation).
VertexColor light_one(const FrameContext& frame, std::uint32_t v, const glm::vec3& normal, std::int32_t material)
{
    const Scene& scene = *frame.scene;
    const glm::vec4 color = vertex_color(*frame.mesh, v);
    // Lighting off (§2.14: "the current color is used"): the vertex colour.
    if (!scene.lighting) return {color, glm::vec4(0.0f)};
    return light_vertex(frame.eye_positions[v], normal, material_or_default(scene, material), color, frame.lights, scene);
}

}  // namespace

void assign_vertex_materials(FrameContext& frame)
{
    // The order is the submission order, so a vertex's own material never depends on threads.
    const DrawMesh& mesh = *frame.mesh;
    const std::size_t triangles = mesh.indices.size() / 3;
    // The common case, one material for the whole mesh, needs no table at all. (A triangle past
    // the end of triangle_material has material -1, GL's default.)
    const std::span<const std::int32_t> materials = mesh.triangle_material;
    const std::size_t listed = std::min(materials.size(), triangles);
    frame.the_material = listed > 0 ? materials[0] : -1;
    frame.uniform_material =
        std::all_of(materials.begin(), materials.begin() + static_cast<std::ptrdiff_t>(listed),
                    [&](std::int32_t m) { return m == frame.the_material; }) &&
        (listed == triangles || frame.the_material == -1);
    if (frame.uniform_material) return;
    frame.vertex_material.assign(mesh.positions.size(), -1);
    std::vector<std::uint8_t> seen(mesh.positions.size(), 0);
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::int32_t material = t < materials.size() ? materials[t] : -1;
        for (int corner = 0; corner < 3; ++corner) {
            const std::uint32_t v = mesh.indices[3 * t + static_cast<std::size_t>(corner)];
            if (v >= seen.size() || seen[v] != 0) continue;
            seen[v] = 1;
            frame.vertex_material[v] = material;
        }
    }
}

void light_vertices(FrameContext& frame, std::size_t begin, std::size_t end)
{
    for (std::size_t i = begin; i < end; ++i) {
        const auto v = static_cast<std::uint32_t>(i);
        ShadedVertex& out = frame.shaded[v];
        const VertexColor lit = light_one(frame, v, out.normal_eye, frame.material_of_vertex(v));
        out.primary = lit.primary;
        out.secondary = lit.secondary;
    }
}

bool needs_relit(const FrameContext& frame, std::uint32_t v, bool back_lit, std::int32_t material)
{
    return back_lit || (frame.scene->lighting && material != frame.material_of_vertex(v));
}

void find_relit_combinations(FrameContext& frame)
{
    frame.relit.clear();
    frame.first_relit.clear();
    const Scene& scene = *frame.scene;
    // One material and one side: every corner is lit with its vertex's own colours.
    if (!scene.lighting || (frame.uniform_material && !frame.any_two_sided)) return;
    frame.first_relit.assign(frame.mesh->positions.size(), k_no_relit);
    const std::size_t triangles = frame.mesh->indices.size() / 3;
    for (std::size_t t = 0; t < triangles; ++t) {
        Primitive p;
        if (assemble_triangle(frame, t, p) != Assembled::drawn) continue;
        for (const std::uint32_t v : p.v) {
            if (!needs_relit(frame, v, p.back_lit, p.material)) continue;
            std::uint32_t* link = &frame.first_relit[v];
            while (*link != k_no_relit) {
                const RelitColor& c = frame.relit[*link];
                if (c.material == p.material && c.back == p.back_lit) break;
                link = &frame.relit[*link].next;
            }
            if (*link != k_no_relit) continue;  // already listed
            *link = static_cast<std::uint32_t>(frame.relit.size());
            frame.relit.push_back({v, p.material, p.back_lit, k_no_relit, glm::vec4(1.0f), glm::vec4(0.0f)});
        }
    }
}

void light_relit(FrameContext& frame, std::size_t begin, std::size_t end)
{
    for (std::size_t i = begin; i < end; ++i) {
        RelitColor& c = frame.relit[i];
        const glm::vec3& n = frame.shaded[c.vertex].normal_eye;
        // Two-sided lighting (§2.14.1): back faces are lit with the negated normal.
        const VertexColor lit = light_one(frame, c.vertex, c.back ? -n : n, c.material);
        c.primary = lit.primary;
        c.secondary = lit.secondary;
    }
}

const RelitColor* relit_color(const FrameContext& frame, std::uint32_t v, bool back_lit, std::int32_t material)
{
    if (frame.first_relit.empty()) return nullptr;
    for (std::uint32_t i = frame.first_relit[v]; i != k_no_relit; i = frame.relit[i].next) {
        const RelitColor& c = frame.relit[i];
        if (c.material == material && c.back == back_lit) return &c;
    }
    return nullptr;
}

bool trace_lighting(const FrameContext& frame, std::uint32_t v, LightingTrace& out)
{
    // light_one's lit path for vertex v's own colours, as light_vertices runs it.
    const Scene& scene = *frame.scene;
    if (!scene.lighting) return false;
    light_vertex_traced(frame.eye_positions[v], frame.shaded[v].normal_eye,
                        material_or_default(scene, frame.material_of_vertex(v)), vertex_color(*frame.mesh, v),
                        frame.lights, scene, out);
    return true;
}

}  // namespace mmm::raster::detail

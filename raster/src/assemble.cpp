// Stage 3 (raster/README.md numbers the stages): primitive assembly: three indices make a
// triangle, which is rejected, or found front- or back-facing and culled (GL 1.5 §2.14.1
// facing, §3.5.1 culling).
//
// Facing is the sign of the triangle's area in window space. A triangle inside the guard band
// and the near/far planes has snapped window coordinates already (transform.cpp), so its facing
// is the sign of the snapped area: exact integers, the very area the rasterizer will see. A
// triangle that needs clipping may have vertices behind the eye and no window coordinates; its
// facing comes from its clip coordinates (homogeneous_orientation).
//
// The function is pure, so the lighting stage (which corners need back colours) and setup (what
// to draw) ask it the same question and get the same answer.
#include "stages.hpp"

namespace mmm::raster::detail {

namespace {

// Facing of a triangle from its clip coordinates. The window-space area of the projected
// triangle is det[x y w] / (w0 w1 w2); the clipped polygon lies in w > 0 and keeps the
// triangle's orientation, so the sign of det[x y w] is GL's facing (§2.14.1).
// Returns > 0 for front (CCW in GL window space), < 0 for back, 0 for edge-on.
double homogeneous_orientation(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c)
{
    const double ax = a.x, ay = a.y, aw = a.w;
    const double bx = b.x, by = b.y, bw = b.w;
    const double cx = c.x, cy = c.y, cw = c.w;
    return ax * (by * cw - bw * cy) - ay * (bx * cw - bw * cx) + aw * (bx * cy - by * cx);
}

}  // namespace

std::int64_t signed_area(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c)
{
    return (std::int64_t{b.x} - a.x) * (std::int64_t{c.y} - a.y) - (std::int64_t{b.y} - a.y) * (std::int64_t{c.x} - a.x);
}

Assembled assemble_triangle(const FrameContext& frame, std::size_t t, Primitive& out)
{
    const DrawMesh& mesh = *frame.mesh;
    const std::size_t vertex_count = mesh.positions.size();
    for (int i = 0; i < 3; ++i) out.v[i] = mesh.indices[3 * t + static_cast<std::size_t>(i)];
    const std::uint32_t(&v)[3] = out.v;
    if (v[0] >= vertex_count || v[1] >= vertex_count || v[2] >= vertex_count) return Assembled::dropped;  // bad index
    const std::uint8_t o0 = frame.outcodes[v[0]], o1 = frame.outcodes[v[1]], o2 = frame.outcodes[v[2]];
    if (((o0 | o1 | o2) & k_out_invalid) != 0) return Assembled::dropped;  // NaN/inf position: no sensible picture
    if ((o0 & o1 & o2) != 0) return Assembled::dropped;                     // all outside one plane: invisible
    out.material = t < mesh.triangle_material.size() ? mesh.triangle_material[t] : -1;
    out.planes = static_cast<std::uint8_t>(o0 | o1 | o2);
    bool front = false;
    if (out.planes == 0) {
        const std::int64_t area = signed_area(frame.screen[v[0]], frame.screen[v[1]], frame.screen[v[2]]);
        if (area == 0) return Assembled::dropped;  // zero area after snapping: GL makes no fragments
        front = area < 0;  // CCW in GL window space (see signed_area)
    } else {
        const double orientation =
            homogeneous_orientation(frame.shaded[v[0]].clip, frame.shaded[v[1]].clip, frame.shaded[v[2]].clip);
        if (orientation == 0.0) return Assembled::dropped;  // seen edge-on: no area in any window
        front = orientation > 0.0;
    }
    if (front) {
        out.back_lit = false;
        return Assembled::drawn;
    }
    const Scene& scene = *frame.scene;
    const FaceState faces = face_state(scene, material_at(scene, out.material));
    if (faces.cull_back) return Assembled::culled;
    out.back_lit = faces.two_sided && scene.lighting;
    return Assembled::drawn;
}

const Material* material_at(const Scene& scene, std::int32_t index)
{
    if (index < 0 || static_cast<std::size_t>(index) >= scene.materials.size()) return nullptr;
    return &scene.materials[static_cast<std::size_t>(index)];
}

}  // namespace mmm::raster::detail

namespace mmm::raster {

FaceState face_state(const Scene& scene, const Material* material)
{
    // GL state per draw call: glEnable(GL_CULL_FACE) and LIGHT_MODEL_TWO_SIDE for the material's
    // triangles. The scene's switches hold for every material; material_sides adds the file's.
    FaceState faces{scene.cull_back_faces, scene.two_sided};
    if (scene.material_sides && material != nullptr && material->double_sided.has_value()) {
        if (*material->double_sided) faces.two_sided = true;
        else faces.cull_back = true;
    }
    return faces;
}

}  // namespace mmm::raster

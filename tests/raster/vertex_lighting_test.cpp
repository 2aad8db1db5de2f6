// The lighting stage (raster/src/vertex_lighting.cpp): each vertex lit with its own material,
// front side, and every other (vertex, material, side) a drawn triangle uses listed once, in the
// order the triangles first use it, before setup.
#include <gtest/gtest.h>

#include "lighting.hpp"
#include "raster_test_util.hpp"
#include "stages.hpp"

namespace mmm::raster {
namespace {

// The vertex stage as render() runs it, on one thread.
void run_vertex_stage(const DrawMesh& mesh, const Scene& scene, detail::FrameContext& frame)
{
    frame.width = scene.width;
    frame.height = scene.height;
    detail::prepare_frame(mesh, scene, frame);
    detail::transform_vertices(frame, 0, mesh.positions.size());
    detail::light_vertices(frame, 0, mesh.positions.size());
    detail::find_relit_combinations(frame);
    detail::light_relit(frame, 0, frame.relit.size());
}

Scene lit_scene()
{
    Scene scene;
    scene.width = scene.height = 16;
    Light light;
    light.eye_space = true;  // at the viewer
    scene.lights.push_back(light);
    Material red, blue;
    red.diffuse = glm::vec4(1, 0, 0, 1);
    blue.diffuse = glm::vec4(0, 0, 1, 1);
    scene.materials = {red, blue};
    return scene;
}

// Two triangles facing the camera (counter-clockwise seen from +z) sharing the edge 1-2.
test::OwnedMesh two_front_triangles()
{
    test::OwnedMesh mesh;
    mesh.positions = {{-1, -1, 0}, {0, -1, 0}, {0, 1, 0}, {1, 1, 0}};
    mesh.normals.assign(4, glm::vec3(0, 0, 1));
    mesh.indices = {0, 1, 2, 1, 3, 2};
    return mesh;
}

TEST(VertexLighting, OneMaterialOneSideNeedsNoTable)
{
    const Scene scene = lit_scene();
    test::OwnedMesh mesh = two_front_triangles();
    mesh.materials = {0, 0};
    const DrawMesh view = mesh.view();
    detail::FrameContext frame;
    run_vertex_stage(view, scene, frame);
    EXPECT_TRUE(frame.relit.empty());
    EXPECT_TRUE(frame.first_relit.empty());
}

TEST(VertexLighting, ASecondMaterialOnSharedVerticesIsLitOnceInFirstUseOrder)
{
    const Scene scene = lit_scene();
    test::OwnedMesh mesh = two_front_triangles();
    // A third triangle repeats the second: its corners need nothing new.
    mesh.indices.insert(mesh.indices.end(), {1, 3, 2});
    mesh.materials = {0, 1, 1};
    const DrawMesh view = mesh.view();
    detail::FrameContext frame;
    run_vertex_stage(view, scene, frame);
    // Vertices 0, 1, 2 are red (their first triangle's), 3 is blue; the blue triangles need
    // blue on 1 and 2, met in the corner order 1, 3, 2.
    ASSERT_EQ(frame.relit.size(), 2u);
    EXPECT_EQ(frame.relit[0].vertex, 1u);
    EXPECT_EQ(frame.relit[1].vertex, 2u);
    for (const detail::RelitColor& c : frame.relit) {
        EXPECT_EQ(c.material, 1);
        EXPECT_FALSE(c.back);
        // Lit like vertex 3, whose own material is blue: the same normal and light, so the same
        // diffuse (N·L = 1 for a directional light at the viewer).
        EXPECT_EQ(c.primary, frame.shaded[3].primary);
    }
    EXPECT_EQ(frame.first_relit[0], detail::k_no_relit);
    EXPECT_EQ(frame.first_relit[3], detail::k_no_relit);
    EXPECT_EQ(detail::relit_color(frame, 2, false, 1), &frame.relit[1]);
    EXPECT_EQ(detail::relit_color(frame, 2, true, 1), nullptr);
}

TEST(VertexLighting, TwoSidedBackFacesAreLitWithTheNegatedNormal)
{
    Scene scene = lit_scene();
    scene.two_sided = true;
    test::OwnedMesh mesh = two_front_triangles();
    mesh.indices = {0, 1, 2, 1, 2, 3};  // the second one clockwise: a back face
    mesh.materials = {0, 0};
    const DrawMesh view = mesh.view();
    detail::FrameContext frame;
    run_vertex_stage(view, scene, frame);
    ASSERT_EQ(frame.relit.size(), 3u);
    const std::uint32_t order[3] = {1, 2, 3};
    for (std::size_t i = 0; i < 3; ++i) {
        const detail::RelitColor& c = frame.relit[i];
        EXPECT_EQ(c.vertex, order[i]);
        EXPECT_TRUE(c.back);
        const detail::VertexColor expected =
            detail::light_vertex(frame.eye_positions[c.vertex], -frame.shaded[c.vertex].normal_eye, scene.materials[0],
                                 glm::vec4(1.0f), frame.lights, scene);
        EXPECT_EQ(c.primary, expected.primary);
        EXPECT_EQ(c.secondary, expected.secondary);
    }
    // The back side faces away from the light: ambient only (0.2 × global 0.2), no diffuse.
    EXPECT_NEAR(frame.relit[0].primary.r, 0.04f, 1e-6f);
}

TEST(VertexLighting, CulledAndUnlitTrianglesNeedNoTable)
{
    Scene scene = lit_scene();
    scene.two_sided = true;
    scene.cull_back_faces = true;
    test::OwnedMesh mesh = two_front_triangles();
    mesh.indices = {0, 1, 2, 1, 2, 3};
    mesh.materials = {0, 0};
    const DrawMesh view = mesh.view();
    detail::FrameContext culled;
    run_vertex_stage(view, scene, culled);
    EXPECT_TRUE(culled.relit.empty());
    scene.cull_back_faces = false;
    scene.lighting = false;
    mesh.materials = {0, 1};
    const DrawMesh unlit_view = mesh.view();
    detail::FrameContext unlit;
    run_vertex_stage(unlit_view, scene, unlit);
    EXPECT_TRUE(unlit.relit.empty());
}

}  // namespace
}  // namespace mmm::raster

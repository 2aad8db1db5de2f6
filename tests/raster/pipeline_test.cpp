// The conventions of render(): camera matrices, window y flip, facing and culling, the depth
// test, the 8-bit conversion, lighting defaults, per-triangle materials, debug views.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "raster_test_util.hpp"

namespace mmm::raster {
namespace {

Scene unlit_scene(int width, int height)
{
    Scene scene;
    scene.width = width;
    scene.height = height;
    scene.lighting = false;
    return scene;
}

std::size_t index_of(const Framebuffer& fb, int x, int y) { return static_cast<std::size_t>(y * fb.width + x); }

// A triangle at z = `z` around (cx, cy) with colour `color`; counter-clockwise seen from +z
// unless `clockwise`.
void add_triangle(test::OwnedMesh& mesh, float cx, float cy, float z, float size, const glm::vec4& color,
                  bool clockwise = false)
{
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(),
                          {{cx - size, cy - size, z}, {cx + size, cy - size, z}, {cx, cy + size, z}});
    mesh.colors.insert(mesh.colors.end(), {color, color, color});
    if (clockwise) {
        mesh.indices.insert(mesh.indices.end(), {base, base + 2, base + 1});
    } else {
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
    }
}

TEST(Camera, MatricesAreGluLookAtAndGluPerspective)
{
    Camera camera;
    camera.eye = glm::vec3(1.5f, 2.0f, 4.0f);
    camera.target = glm::vec3(-0.5f, 0.25f, 0.0f);
    camera.up = glm::vec3(0.1f, 1.0f, 0.0f);
    camera.fovy_degrees = 60.0f;
    camera.z_near = 0.5f;
    camera.z_far = 50.0f;
    // glm's lookAt/perspective implement the same GLU formulas with libm's tan: equal to
    // within float rounding.
    const glm::mat4 view = view_matrix(camera);
    const glm::mat4 projection = projection_matrix(camera, 1.5f);
    const glm::mat4 glm_view = glm::lookAt(camera.eye, camera.target, camera.up);
    const glm::mat4 glm_projection = glm::perspective(glm::radians(60.0f), 1.5f, 0.5f, 50.0f);
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(view[c][r], glm_view[c][r], 1e-5f) << c << "," << r;
            EXPECT_NEAR(projection[c][r], glm_projection[c][r], 1e-5f) << c << "," << r;
        }
    }
    EXPECT_EQ(projection[2][3], -1.0f);
    EXPECT_EQ(projection[3][3], 0.0f);
}

TEST(Window, RowZeroIsTheTopOfTheImage)
{
    // A red triangle above the view axis and a green one below: red lands in the top rows.
    Scene scene = unlit_scene(64, 64);
    test::OwnedMesh mesh;
    add_triangle(mesh, 0.0f, 0.6f, 0.0f, 0.2f, {1, 0, 0, 1});
    add_triangle(mesh, 0.0f, -0.6f, 0.0f, 0.2f, {0, 1, 0, 1});
    Framebuffer fb;
    render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(fb.color[index_of(fb, 32, 14)], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(fb.color[index_of(fb, 32, 50)], glm::vec4(0, 1, 0, 1));
    // And x is not mirrored: a triangle at +x is on the right.
    test::OwnedMesh right;
    add_triangle(right, 0.6f, 0.0f, 0.0f, 0.2f, {0, 0, 1, 1});
    render(right.view(), scene, {}, fb);
    EXPECT_EQ(fb.color[index_of(fb, 50, 33)], glm::vec4(0, 0, 1, 1));
    EXPECT_EQ(fb.color[index_of(fb, 14, 33)], scene.background);
}

TEST(Facing, CounterClockwiseIsFrontAndCullingDropsBackFaces)
{
    Scene scene = unlit_scene(64, 64);
    scene.cull_back_faces = true;
    test::OwnedMesh mesh;
    add_triangle(mesh, -0.5f, 0.0f, 0.0f, 0.3f, {1, 0, 0, 1}, false);  // CCW: front
    add_triangle(mesh, 0.5f, 0.0f, 0.0f, 0.3f, {0, 1, 0, 1}, true);    // CW: back
    Framebuffer fb;
    DrawStats stats = render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_culled, 1u);
    EXPECT_EQ(stats.triangles_drawn, 1u);
    EXPECT_EQ(fb.color[index_of(fb, 16, 33)], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(fb.color[index_of(fb, 48, 33)], scene.background);
    // Seen from behind, the roles swap.
    scene.camera.eye = glm::vec3(0.0f, 0.0f, -3.0f);
    stats = render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_culled, 1u);
    EXPECT_EQ(fb.color[index_of(fb, 16, 33)], glm::vec4(0, 1, 0, 1));  // +x is now on the left
    // Without culling both are drawn.
    scene.cull_back_faces = false;
    stats = render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(stats.triangles_culled, 0u);
    EXPECT_EQ(stats.triangles_drawn, 2u);
}

TEST(DepthTest, NearerWinsInEitherOrderAndEqualDepthKeepsTheFirst)
{
    Scene scene = unlit_scene(32, 32);
    for (int order = 0; order < 2; ++order) {
        test::OwnedMesh mesh;
        if (order == 0) {
            add_triangle(mesh, 0.0f, 0.0f, 0.5f, 0.5f, {1, 0, 0, 1});   // nearer (camera at z = 3)
            add_triangle(mesh, 0.0f, 0.0f, -0.5f, 0.5f, {0, 1, 0, 1});
        } else {
            add_triangle(mesh, 0.0f, 0.0f, -0.5f, 0.5f, {0, 1, 0, 1});
            add_triangle(mesh, 0.0f, 0.0f, 0.5f, 0.5f, {1, 0, 0, 1});
        }
        Framebuffer fb;
        render(mesh.view(), scene, {}, fb);
        EXPECT_EQ(fb.color[index_of(fb, 16, 16)], glm::vec4(1, 0, 0, 1)) << "order " << order;
        EXPECT_LT(fb.depth[index_of(fb, 16, 16)], 1.0f);
        EXPECT_EQ(fb.depth[index_of(fb, 0, 0)], 1.0f);
    }
    // GL_LESS: the second of two coplanar triangles fails the test everywhere.
    test::OwnedMesh same;
    add_triangle(same, 0.0f, 0.0f, 0.0f, 0.5f, {0, 0, 1, 1});
    add_triangle(same, 0.0f, 0.0f, 0.0f, 0.5f, {1, 1, 0, 1});
    Framebuffer fb;
    render(same.view(), scene, {}, fb);
    for (const glm::vec4& c : fb.color) ASSERT_NE(c, glm::vec4(1, 1, 0, 1));
}

TEST(Framebuffer, ToRgba8RoundsAsGlClampingFirst)
{
    Framebuffer fb;
    fb.resize(4, 2);
    EXPECT_EQ(fb.depth.size(), 8u);
    EXPECT_EQ(fb.depth[3], 1.0f);
    fb.color = {{0.0f, 1.0f, 0.5f, 1.0f},                  // 0, 255, round(127.5) = 128
                {0.5f / 255.0f, 0.49f / 255.0f, 254.5f / 255.0f, 254.49f / 255.0f},
                {-1.0f, 2.0f, std::nanf(""), 0.2f},         // clamped; NaN → 0; 51
                {1.0f / 255.0f, 100.0f / 255.0f, 200.0f / 255.0f, 0.999f},
                {}, {}, {}, {}};
    const std::vector<std::uint8_t> b = fb.to_rgba8();
    ASSERT_EQ(b.size(), 32u);
    const std::uint8_t expected[16] = {0, 255, 128, 255, 1, 0, 255, 254, 0, 255, 0, 51, 1, 100, 200, 255};
    for (int i = 0; i < 16; ++i) EXPECT_EQ(b[static_cast<std::size_t>(i)], expected[i]) << i;
}

TEST(Lighting, NoLightsGivesEmissionPlusAmbientTimesGlobalAmbient)
{
    // GL with lighting on and every light disabled: c = e + a_cm · a_cs (§2.14.1).
    Scene scene = unlit_scene(16, 16);
    scene.lighting = true;
    Material material;
    material.ambient = glm::vec4(0.5f, 0.3f, 1.0f, 1.0f);
    material.emission = glm::vec4(0.1f, 0.0f, 0.0f, 0.0f);
    scene.materials.push_back(material);
    scene.global_ambient = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
    test::OwnedMesh mesh;
    add_triangle(mesh, 0.0f, 0.0f, 0.0f, 1.0f, glm::vec4(1.0f));
    mesh.colors.clear();
    mesh.materials = {0};
    Framebuffer fb;
    render(mesh.view(), scene, {}, fb);
    const std::vector<std::uint8_t> b = fb.to_rgba8();
    const std::size_t p = 4 * index_of(fb, 8, 8);
    EXPECT_EQ(b[p + 0], 102);  // round((0.1 + 0.5 · 0.6) · 255) = round(102)
    EXPECT_EQ(b[p + 1], 46);   // round(0.3 · 0.6 · 255) = round(45.9)
    EXPECT_EQ(b[p + 2], 153);  // round(1 · 0.6 · 255)
}

TEST(Lighting, TwoSidedLightsBackFacesWithTheNegatedNormal)
{
    // A quad with normals +z, seen from -z with the default light at the viewer: one-sided, the
    // back face gets N·L < 0 (ambient only); two-sided, it is lit like a front face.
    Scene scene = unlit_scene(16, 16);
    scene.lighting = true;
    scene.camera.eye = glm::vec3(0.0f, 0.0f, -3.0f);
    Light viewer;
    viewer.eye_space = true;  // GL_LIGHT0: (0, 0, 1, 0) in eye space
    scene.lights.push_back(viewer);
    test::OwnedMesh mesh;
    add_triangle(mesh, 0.0f, 0.0f, 0.0f, 1.0f, glm::vec4(1.0f));
    mesh.colors.clear();
    mesh.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    Framebuffer one_sided, two_sided;
    render(mesh.view(), scene, {}, one_sided);
    scene.two_sided = true;
    render(mesh.view(), scene, {}, two_sided);
    const std::size_t p = index_of(one_sided, 8, 8);
    // Default material: ambient 0.2 × global 0.2 = 0.04; diffuse 0.8 × N·L = 1 → 0.84.
    EXPECT_NEAR(one_sided.color[p].r, 0.04f, 1e-6f);
    EXPECT_NEAR(two_sided.color[p].r, 0.84f, 1e-6f);
}

TEST(Materials, ASharedVertexIsLitWithEachTrianglesMaterial)
{
    // Two triangles share an edge but not a material: each must show its own emission.
    Scene scene = unlit_scene(32, 16);
    scene.lighting = true;
    scene.global_ambient = glm::vec4(0.0f);
    Material red, blue;
    red.emission = glm::vec4(1, 0, 0, 1);
    blue.emission = glm::vec4(0, 0, 1, 1);
    red.ambient = blue.ambient = glm::vec4(0.0f);
    scene.materials = {red, blue};
    test::OwnedMesh mesh;
    mesh.positions = {{-1.5f, -1, 0}, {0, -1, 0}, {0, 1, 0}, {1.5f, 1, 0}};
    mesh.indices = {0, 1, 2, 1, 3, 2};
    mesh.materials = {0, 1};
    Framebuffer fb;
    render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(fb.color[index_of(fb, 12, 11)], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(fb.color[index_of(fb, 19, 4)], glm::vec4(0, 0, 1, 1));
}

TEST(Materials, TrianglesPastTheEndOfTheMaterialListUseGlsDefault)
{
    // triangle_material shorter than the triangle list: the rest get material -1 (GL's default
    // material, lit by no light: 0.2 ambient × 0.2 global ambient = 0.04), even where they share
    // a vertex with a listed triangle.
    Scene scene = unlit_scene(32, 16);
    scene.lighting = true;
    Material red;
    red.emission = glm::vec4(1, 0, 0, 1);
    red.ambient = glm::vec4(0.0f);
    scene.materials = {red};
    test::OwnedMesh mesh;
    mesh.positions = {{-1.5f, -1, 0}, {0, -1, 0}, {0, 1, 0}, {1.5f, 1, 0}};
    mesh.indices = {0, 1, 2, 1, 3, 2};
    mesh.materials = {0};
    Framebuffer fb;
    render(mesh.view(), scene, {}, fb);
    EXPECT_EQ(fb.color[index_of(fb, 12, 11)], glm::vec4(1, 0, 0, 1));
    EXPECT_NEAR(fb.color[index_of(fb, 19, 4)].r, 0.04f, 1e-6f);
    EXPECT_NEAR(fb.color[index_of(fb, 19, 4)].g, 0.04f, 1e-6f);
}

TEST(DebugViews, TriangleIdsReadBackFromTheBytes)
{
    Scene scene = unlit_scene(96, 64);
    scene.debug_view = DebugView::triangle_id;
    // Inside the view (at z = 0 it spans ±1.86 × ±1.24), so every triangle shows.
    const test::OwnedMesh grid = test::jittered_grid(12, 8, -1.7f, 1.7f, -1.1f, 1.1f, 0.0f, 0.2f, 3);
    Framebuffer fb;
    render(grid.view(), scene, {}, fb);
    test::dump_picture(fb, "debug_triangle_id");
    const std::vector<std::uint8_t> b = fb.to_rgba8();
    std::vector<int> seen(grid.indices.size() / 3, 0);
    int background = 0;
    for (std::size_t p = 0; p < fb.color.size(); ++p) {
        const std::uint32_t id = triangle_id_from_rgb8(b[4 * p], b[4 * p + 1], b[4 * p + 2]);
        if (id == 0xFFFFFFFFu) {
            ++background;
            continue;
        }
        ASSERT_LT(id, seen.size()) << "pixel " << p;
        ++seen[id];
    }
    EXPECT_GT(background, 0);
    for (std::size_t t = 0; t < seen.size(); ++t) EXPECT_GT(seen[t], 0) << "triangle " << t << " never visible";
    EXPECT_EQ(triangle_id_from_rgb8(0, 0, 0), 0xFFFFFFFFu);
    for (std::uint32_t id : {0u, 1u, 255u, 65536u, 1234567u, 16777214u}) {
        const glm::vec4 c = triangle_id_color(id);
        const auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255.0f)); };
        EXPECT_EQ(triangle_id_from_rgb8(byte(c.r), byte(c.g), byte(c.b)), id);
    }
}

TEST(DebugViews, OverdrawSumsToTheFragmentCountAndCoverageIsItsSupport)
{
    Scene scene = unlit_scene(64, 64);
    scene.debug_view = DebugView::overdraw;
    const test::OwnedMesh sphere = test::uv_sphere(12, 24);
    Framebuffer fb;
    const DrawStats stats = render(sphere.view(), scene, {}, fb);
    std::uint64_t sum = 0;
    int twice = 0;
    for (int n : test::overdraw_counts(fb)) {
        sum += static_cast<std::uint64_t>(n);
        twice += n == 2 ? 1 : 0;
        ASSERT_LE(n, 2);  // a closed convex surface: front and back, at most once each
    }
    EXPECT_EQ(sum, stats.fragments);
    EXPECT_GT(twice, 1000);
    scene.debug_view = DebugView::coverage;
    Framebuffer coverage;
    render(sphere.view(), scene, {}, coverage);
    const std::vector<int> counts = test::overdraw_counts(fb);
    for (std::size_t p = 0; p < counts.size(); ++p) {
        ASSERT_EQ(coverage.color[p], counts[p] > 0 ? glm::vec4(1.0f) : scene.background) << p;
    }
}

TEST(DebugViews, DepthNormalsAndWireframeShowWhatTheyShould)
{
    Scene scene = unlit_scene(64, 64);
    const test::OwnedMesh sphere = test::uv_sphere(16, 32);
    Framebuffer fb;
    scene.debug_view = DebugView::normals;
    render(sphere.view(), scene, {}, fb);
    test::dump_picture(fb, "debug_normals");
    // The centre of the sphere faces the camera: eye normal (0, 0, 1) → (0.5, 0.5, 1).
    const glm::vec4 centre = fb.color[index_of(fb, 32, 32)];
    EXPECT_NEAR(centre.r, 0.5f, 0.03f);
    EXPECT_NEAR(centre.g, 0.5f, 0.03f);
    EXPECT_NEAR(centre.b, 1.0f, 0.01f);
    // Up on the image is +y in eye space: green grows towards the top.
    EXPECT_GT(fb.color[index_of(fb, 32, 16)].g, 0.7f);

    scene.debug_view = DebugView::depth;
    render(sphere.view(), scene, {}, fb);
    test::dump_picture(fb, "debug_depth");
    EXPECT_GT(fb.color[index_of(fb, 32, 32)].r, 0.95f);  // nearest point: white
    // Towards the silhouette the surface is farther: darker.
    EXPECT_GT(fb.color[index_of(fb, 32, 32)].r, fb.color[index_of(fb, 22, 32)].r);
    EXPECT_GT(fb.color[index_of(fb, 22, 32)].r, fb.color[index_of(fb, 12, 32)].r);
    EXPECT_LT(fb.color[index_of(fb, 12, 32)].r, 0.8f);
    EXPECT_EQ(fb.color[index_of(fb, 0, 0)], scene.background);

    // Wireframe: white lines over the shaded (here: flat blue, unlit) surface.
    scene.debug_view = DebugView::wireframe;
    test::OwnedMesh tinted = sphere;
    tinted.colors.assign(tinted.positions.size(), glm::vec4(0.2f, 0.4f, 0.8f, 1.0f));
    render(tinted.view(), scene, {}, fb);
    test::dump_picture(fb, "debug_wireframe");
    int white = 0, other = 0;
    for (const glm::vec4& c : fb.color) {
        if (c == glm::vec4(1.0f)) ++white;
        if (c == glm::vec4(0.2f, 0.4f, 0.8f, 1.0f)) ++other;
    }
    EXPECT_GT(white, 300);  // the lines
    EXPECT_GT(other, 300);  // the faces between them
}

}  // namespace
}  // namespace mmm::raster

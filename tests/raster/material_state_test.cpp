// The GL state a material's draw call carries (raster.hpp, Material): its units' own samplers
// (and which scene settings win over them), the texcoord set each unit reads, the texture matrix,
// colour material, and the faces (culling and two-sided lighting) with Scene::material_sides.
// Each test draws one screen-filling quad and reads the centre pixel.
#include <cmath>

#include <gtest/gtest.h>

#include "mmm/raster/raster.hpp"
#include "raster_test_util.hpp"

namespace {

using namespace mmm::raster;

constexpr float k_pi = 3.14159265358979f;

/// 2x1 texture: left texel red, right texel green.
std::shared_ptr<const Texture> red_green()
{
    Texture t;
    t.width = 2;
    t.height = 1;
    t.texels = {glm::vec4(1, 0, 0, 1), glm::vec4(0, 1, 0, 1)};
    return std::make_shared<const Texture>(std::move(t));
}

/// A quad covering the view at z = 0, counter-clockwise (front) unless `back`, normals facing
/// the viewer (away from it when `back`); texcoord set 0
/// at u = 0.25 (the red texel), set 1 at u = 0.75 (green), everywhere.
struct Quad {
    std::vector<glm::vec3> positions{{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
    std::vector<glm::vec3> normals = std::vector<glm::vec3>(4, glm::vec3(0, 0, 1));
    std::vector<glm::vec2> set0 = std::vector<glm::vec2>(4, glm::vec2(0.25f, 0.5f));
    std::vector<glm::vec2> set1 = std::vector<glm::vec2>(4, glm::vec2(0.75f, 0.5f));
    std::vector<glm::vec4> colors;
    std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
    std::vector<std::int32_t> materials{0, 0};
    explicit Quad(bool back = false)
    {
        if (!back) return;
        // Clockwise from the viewer, with the normals a back face has: pointing away from it.
        indices = {0, 2, 1, 0, 3, 2};
        normals.assign(4, glm::vec3(0, 0, -1));
    }
    DrawMesh view() const
    {
        DrawMesh m;
        m.positions = positions;
        m.normals = normals;
        m.texcoords = set0;
        m.colors = colors;
        m.indices = indices;
        m.triangle_material = materials;
        m.texcoords1 = set1;
        return m;
    }
};

Scene unlit_textured_scene(const Material& material)
{
    Scene scene;
    scene.width = scene.height = 16;
    scene.lighting = false;
    scene.materials = {material};
    scene.textures = {red_green()};
    scene.sampler0.filter = Filter::nearest;
    return scene;
}

glm::vec4 centre(const Quad& quad, const Scene& scene, DrawStats* stats = nullptr)
{
    Framebuffer fb;
    const DrawStats s = render(quad.view(), scene, {}, fb);
    if (stats) *stats = s;
    return fb.color[static_cast<std::size_t>(8 * fb.width + 8)];
}

Material textured(int texcoord)
{
    Material m;
    m.texture0 = 0;
    m.texcoord0 = texcoord;
    return m;
}

TEST(MaterialState, EachUnitReadsTheTexcoordSetItsMaterialNames)
{
    EXPECT_EQ(centre(Quad(), unlit_textured_scene(textured(0))), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(centre(Quad(), unlit_textured_scene(textured(1))), glm::vec4(0, 1, 0, 1));
}

TEST(MaterialState, TheTextureMatrixMovesTheCoordinatesBeforeSampling)
{
    Material m = textured(0);
    m.texture_matrix0 = texture_matrix_trs({0.5f, 0.0f}, 0.0f, {1.0f, 1.0f});  // u 0.25 -> 0.75
    EXPECT_EQ(centre(Quad(), unlit_textured_scene(m)), glm::vec4(0, 1, 0, 1));
    // A half turn about the origin: u 0.25 -> -0.25, repeat -> 0.75 (green).
    m.texture_matrix0 = texture_matrix_trs({0.0f, 0.0f}, k_pi, {1.0f, 1.0f});
    EXPECT_EQ(centre(Quad(), unlit_textured_scene(m)), glm::vec4(0, 1, 0, 1));
}

TEST(MaterialState, TextureMatrixIsTranslateRotateScaleWithOwnSinAndCos)
{
    const glm::mat3 m = texture_matrix_trs({0.5f, 0.25f}, k_pi / 2.0f, {2.0f, 3.0f});
    // Rows (c sx, -s sy, ox) and (s sx, c sy, oy), glm column-major: m[column][row].
    EXPECT_NEAR(m[0][0], 0.0f, 1e-6f);
    EXPECT_EQ(m[1][0], -3.0f);
    EXPECT_EQ(m[2][0], 0.5f);
    EXPECT_EQ(m[0][1], 2.0f);
    EXPECT_NEAR(m[1][1], 0.0f, 1e-6f);
    EXPECT_EQ(m[2][1], 0.25f);
    EXPECT_EQ(m[0][2], 0.0f);
    EXPECT_EQ(m[1][2], 0.0f);
    EXPECT_EQ(m[2][2], 1.0f);
    // No rotation, unit scale, no offset: exactly the identity (which the pixel path skips).
    EXPECT_EQ(texture_matrix_trs({0.0f, 0.0f}, 0.0f, {1.0f, 1.0f}), glm::mat3(1.0f));
    // Angles beyond a quarter turn reduce to the right quadrant.
    const glm::mat3 r = texture_matrix_trs({0.0f, 0.0f}, -2.5f, {1.0f, 1.0f});
    EXPECT_NEAR(r[0][0], std::cos(-2.5), 1e-6);
    EXPECT_NEAR(r[0][1], std::sin(-2.5), 1e-6);
}

TEST(MaterialState, AMaterialsOwnSamplerReplacesTheScenesUnlessTheSceneWins)
{
    Material m = textured(0);
    m.texcoord0 = 1;
    Quad quad;
    quad.set1 = std::vector<glm::vec2>(4, glm::vec2(1.25f, 0.5f));  // past the right edge
    Scene scene = unlit_textured_scene(m);
    // The scene's repeat: 1.25 -> 0.25, red. The material's clamp: the right texel, green.
    EXPECT_EQ(centre(quad, scene), glm::vec4(1, 0, 0, 1));
    scene.materials[0].sampler0 = Sampler{Filter::nearest, Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    EXPECT_EQ(centre(quad, scene), glm::vec4(0, 1, 0, 1));
    scene.sampler0_wins.wrap = true;  // an explicit --wrap: the scene's repeat again
    EXPECT_EQ(centre(quad, scene), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(unit_sampler(scene, &scene.materials[0], 0).wrap_s, Wrap::repeat);
    scene.sampler0.filter = Filter::bilinear;
    EXPECT_EQ(unit_sampler(scene, &scene.materials[0], 0).filter, Filter::nearest);  // the filter stays the material's
    scene.sampler0_wins.filter = true;
    EXPECT_EQ(unit_sampler(scene, &scene.materials[0], 0).filter, Filter::bilinear);
    EXPECT_EQ(unit_sampler(scene, nullptr, 1), scene.sampler1);
}

Scene lit_scene(const Material& material)
{
    Scene scene;
    scene.width = scene.height = 16;
    scene.global_ambient = glm::vec4(0.0f);
    scene.materials = {material};
    Light light;  // GL_LIGHT0 as in eye space: from the viewer
    light.eye_space = true;
    scene.lights = {light};
    return scene;
}

TEST(MaterialState, ColourMaterialPerMaterialTakesTheVertexColourAsDiffuse)
{
    Material m;
    m.ambient = glm::vec4(0, 0, 0, 1);
    m.diffuse = glm::vec4(1, 0, 0, 1);
    Quad quad;
    quad.colors = std::vector<glm::vec4>(4, glm::vec4(0, 0.5f, 0, 1));
    const Scene plain = lit_scene(m);
    EXPECT_EQ(centre(quad, plain), glm::vec4(1, 0, 0, 1));
    m.color_material = true;
    EXPECT_EQ(centre(quad, lit_scene(m)), glm::vec4(0, 0.5f, 0, 1));
}

TEST(MaterialState, MaterialSidesCullSingleSidedAndLightDoubleSidedBackFaces)
{
    Material m;
    m.ambient = glm::vec4(0, 0, 0, 1);
    m.diffuse = glm::vec4(1, 1, 1, 1);
    const Quad back(true);
    Scene scene = lit_scene(m);
    // Without material_sides the word is ignored: the back face is drawn, lit one-sided (black).
    scene.materials[0].double_sided = false;
    DrawStats stats;
    EXPECT_EQ(centre(back, scene, &stats), glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(stats.triangles_culled, 0u);
    scene.material_sides = true;
    EXPECT_EQ(centre(back, scene, &stats), scene.background);
    EXPECT_EQ(stats.triangles_culled, 2u);
    scene.materials[0].double_sided = true;  // lit with the flipped normal: facing the light
    EXPECT_EQ(centre(back, scene, &stats), glm::vec4(1, 1, 1, 1));
    EXPECT_EQ(stats.triangles_culled, 0u);
    scene.materials[0].double_sided.reset();  // no word: the scene's switches alone
    EXPECT_EQ(centre(back, scene, &stats), glm::vec4(0, 0, 0, 1));
}

}  // namespace

// glTF texture state mapped onto GL 1.x state (scene/SCENE.md "gltf"): each texture's sampler,
// its texCoord set, KHR_texture_transform as the unit's texture matrix, COLOR_0 times the base
// colour factor through the material's colour material, and doubleSided; and which of the scene's
// sampler settings win over the file's.
//
// texture_state.gltf: two triangles, each its own primitive. "transformed" (material 0) has
// COLOR_0, baseColorFactor (0.5, 1, 0.25, 1), a baseColorTexture with texCoord 0 overridden to 1
// by its KHR_texture_transform (offset (0.5, 0.25), rotation 0.5, scale (2, 3)), sampler
// LINEAR / LINEAR_MIPMAP_NEAREST, doubleSided. "clamped" (material 1): no COLOR_0, sampler
// NEAREST / NEAREST, wrapS CLAMP_TO_EDGE, wrapT MIRRORED_REPEAT, single-sided.
#include <cmath>

#include <gtest/gtest.h>

#include "mmm/scene/scene.hpp"
#include "scene_errors.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

const fs::path k_dir = fs::path(MMM_CLI_DATA) / "gltf";

scene::PreparedScene prepared(const std::string& extra_keys = "") {
    const scene::SceneSpecResult r =
        scene::parse_scene_json(R"({"gltf": {"file": "texture_state.gltf"})" + extra_keys + "}", "s.json", k_dir);
    EXPECT_TRUE(r.ok()) << errors(r);
    return scene::prepare_scene(r.spec);
}

std::string codes(const std::vector<core::Diagnostic>& all) {
    std::string text;
    for (const core::Diagnostic& d : all) text += std::string(core::code_name(d.code)) + ": " + d.message + "\n";
    return text;
}

TEST(GltfTextureState, EachTexturesSamplerIsItsMaterialsUnitSampler) {
    const scene::PreparedScene p = prepared();
    ASSERT_TRUE(p.ok()) << codes(p.diagnostics);
    ASSERT_EQ(p.scene.materials.size(), 3u);
    const raster::Material& transformed = p.scene.materials[0];
    const raster::Material& clamped = p.scene.materials[1];
    ASSERT_TRUE(transformed.sampler0.has_value());
    EXPECT_EQ(*transformed.sampler0, (raster::Sampler{raster::Filter::trilinear, raster::Wrap::repeat, raster::Wrap::repeat}));
    ASSERT_TRUE(clamped.sampler0.has_value());
    const raster::Sampler nearest_clamp{raster::Filter::nearest, raster::Wrap::clamp_to_edge, raster::Wrap::mirrored_repeat};
    EXPECT_EQ(*clamped.sampler0, nearest_clamp);
    EXPECT_EQ(*clamped.sampler1, nearest_clamp);  // the base colour texture on both units
    EXPECT_EQ(raster::unit_sampler(p.scene, &clamped, 0), nearest_clamp);
    // glTF's default material has no texture, so no sampler of its own: the scene's.
    EXPECT_FALSE(p.scene.materials[2].sampler0.has_value());
    // The trilinear texture got its mip levels at load.
    EXPECT_FALSE(p.scene.textures[static_cast<std::size_t>(transformed.texture0)]->mips.empty());
    // LINEAR_MIPMAP_NEAREST has no exact counterpart: one warning naming the pair.
    ASSERT_EQ(p.diagnostics.size(), 1u) << codes(p.diagnostics);
    EXPECT_EQ(p.diagnostics[0].code, core::DiagCode::ignored_value);
    EXPECT_NE(p.diagnostics[0].message.find("magFilter LINEAR, minFilter LINEAR_MIPMAP_NEAREST"), std::string::npos);
}

TEST(GltfTextureState, AGivenFilterOrWrapWinsOverTheFilesSampler) {
    // The scene file gives unit 0's wraps only: the file's filter stays, its wraps give way.
    const scene::PreparedScene wraps = prepared(R"(, "texture0": {"wrap": "repeat"})");
    ASSERT_TRUE(wraps.ok()) << codes(wraps.diagnostics);
    const raster::Material& clamped = wraps.scene.materials[1];
    EXPECT_EQ(raster::unit_sampler(wraps.scene, &clamped, 0),
              (raster::Sampler{raster::Filter::nearest, raster::Wrap::repeat, raster::Wrap::repeat}));
    EXPECT_EQ(raster::unit_sampler(wraps.scene, &clamped, 1), *clamped.sampler1);  // unit 1 untouched
    // Both filters given: no warning about a filter that is not used.
    const scene::PreparedScene filters =
        prepared(R"(, "texture0": {"filter": "bilinear"}, "texture1": {"filter": "bilinear"})");
    ASSERT_TRUE(filters.ok()) << codes(filters.diagnostics);
    EXPECT_EQ(codes(filters.diagnostics), "");
    EXPECT_EQ(raster::unit_sampler(filters.scene, &filters.scene.materials[0], 0).filter, raster::Filter::bilinear);
    EXPECT_EQ(raster::unit_sampler(filters.scene, &filters.scene.materials[1], 0),
              (raster::Sampler{raster::Filter::bilinear, raster::Wrap::clamp_to_edge, raster::Wrap::mirrored_repeat}));
}

TEST(GltfTextureState, TexCoordOneReadsTheSecondSetFlippedLikeTheFirst) {
    const scene::PreparedScene p = prepared();
    ASSERT_TRUE(p.ok()) << codes(p.diagnostics);
    EXPECT_EQ(p.scene.materials[0].texcoord0, 1);  // the transform's texCoord overrides the textureInfo's 0
    EXPECT_EQ(p.scene.materials[1].texcoord0, 0);
    // TEXCOORD_1 of the first primitive as (u, 1 - v); the second has none: (0, 0), as a
    // primitive without TEXCOORD_0 gets.
    const std::vector<glm::vec2> expected{{0.25f, 0.5f}, {0.75f, 0.5f}, {0.25f, 0.0f},
                                          {0.0f, 0.0f},  {0.0f, 0.0f},  {0.0f, 0.0f}};
    EXPECT_EQ(p.texcoords1, expected);
    EXPECT_EQ(p.mesh().texcoords1.size(), p.frame.positions.size());
}

TEST(GltfTextureState, TheTextureTransformIsTheTextureMatrixInTheRasterizersUvSpace) {
    const scene::PreparedScene p = prepared();
    ASSERT_TRUE(p.ok()) << codes(p.diagnostics);
    const glm::mat3& m = p.scene.materials[0].texture_matrix0;
    // glTF: (u, v) -> T(0.5, 0.25) R(0.5) S(2, 3) with R's u' = c u + s v, v' = -s u + c v
    // (y-down uv space); in mmm's (s, t) = (u, 1 - v): s' = 2c s - 3s' t + 3s' + 0.5, ...
    const double c = 0.87758256189037276, s = 0.47942553860420301;  // cos 0.5, sin 0.5
    EXPECT_NEAR(m[0][0], 2 * c, 1e-6);
    EXPECT_NEAR(m[1][0], -3 * s, 1e-6);
    EXPECT_NEAR(m[2][0], 3 * s + 0.5, 1e-6);
    EXPECT_NEAR(m[0][1], 2 * s, 1e-6);
    EXPECT_NEAR(m[1][1], 3 * c, 1e-6);
    EXPECT_NEAR(m[2][1], 1.0 - 3 * c - 0.25, 1e-6);
    // The same map, point by point: glTF's transform of (u, v), read in the rasterizer's space.
    for (const glm::vec2 uv : {glm::vec2(0.0f), glm::vec2(1.0f, 0.0f), glm::vec2(0.3f, 0.8f)}) {
        const double u2 = 2 * c * uv.x + 3 * s * uv.y + 0.5;
        const double v2 = -2 * s * uv.x + 3 * c * uv.y + 0.25;
        const glm::vec3 st = m * glm::vec3(uv.x, 1.0f - uv.y, 1.0f);
        EXPECT_NEAR(st.x, u2, 1e-5);
        EXPECT_NEAR(st.y, 1.0 - v2, 1e-5);
    }
    // Without the extension: the identity, so the coordinates are not touched at all.
    EXPECT_EQ(p.scene.materials[1].texture_matrix0, glm::mat3(1.0f));
}

TEST(GltfTextureState, ColorZeroTimesTheBaseColorFactorWithColourMaterial) {
    const scene::PreparedScene p = prepared();
    ASSERT_TRUE(p.ok()) << codes(p.diagnostics);
    EXPECT_TRUE(p.scene.materials[0].color_material);
    EXPECT_FALSE(p.scene.materials[1].color_material);
    EXPECT_FALSE(p.scene.color_material);  // the scene's switch stays the user's
    // COLOR_0 (1,0,0,1), (0,1,0,1), (0,0,1,0.5) times (0.5, 1, 0.25, 1); the other primitive white.
    const std::vector<glm::vec4> expected{{0.5f, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 0.25f, 0.5f},
                                          {1, 1, 1, 1},    {1, 1, 1, 1}, {1, 1, 1, 1}};
    EXPECT_EQ(p.frame.colors, expected);
}

TEST(GltfTextureState, DoubleSidedIsKeptAndFollowedOnlyWithMaterialSides) {
    const scene::PreparedScene off = prepared();
    ASSERT_TRUE(off.ok()) << codes(off.diagnostics);
    EXPECT_EQ(off.scene.materials[0].double_sided, std::optional<bool>(true));
    EXPECT_EQ(off.scene.materials[1].double_sided, std::optional<bool>(false));
    EXPECT_FALSE(off.scene.material_sides);
    EXPECT_FALSE(raster::face_state(off.scene, &off.scene.materials[1]).cull_back);
    const scene::PreparedScene on = prepared(R"(, "material_sides": true)");
    ASSERT_TRUE(on.ok()) << codes(on.diagnostics);
    const raster::FaceState double_sided = raster::face_state(on.scene, &on.scene.materials[0]);
    const raster::FaceState single_sided = raster::face_state(on.scene, &on.scene.materials[1]);
    EXPECT_TRUE(double_sided.two_sided);
    EXPECT_FALSE(double_sided.cull_back);
    EXPECT_TRUE(single_sided.cull_back);
    EXPECT_FALSE(single_sided.two_sided);
}

}  // namespace
}  // namespace mmm::test

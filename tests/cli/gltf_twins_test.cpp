// The golden twins: each scene drawn from a Khronos sample's OBJ conversion and its twin read
// straight from the sample's .gltf (golden/<name>_gltf). Their 8-bit images are identical; the
// float framebuffers and the vertex bits differ where golden/README.md ("glTF twins") says
// why, by the counts asserted here, so a change on either path shows up as a changed count.
#include <gtest/gtest.h>

#include <cstring>

#include "mmm/scene/scene.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

fs::path golden_dir() { return (fs::path(MMM_CLI_DATA) / ".." / ".." / ".." / "golden").lexically_normal(); }

struct Drawn {
    scene::PreparedScene prepared;
    raster::Framebuffer fb;
};

Drawn draw(const std::string& name) {
    const scene::SceneSpecResult spec = scene::load_scene_json(golden_dir() / name / "scene.json");
    EXPECT_TRUE(spec.ok()) << name;
    Drawn d;
    d.prepared = scene::prepare_scene(spec.spec);
    EXPECT_TRUE(d.prepared.ok()) << name;
    d.fb = scene::render_scene(d.prepared, 1);
    return d;
}

struct Twin {
    const char* name;
    std::size_t positions, normals;  ///< triangle corners whose position / normal bits differ
    std::size_t float_pixels;        ///< pixels whose float colour differs
};

std::ostream& operator<<(std::ostream& out, const Twin& t) { return out << t.name; }

class GltfTwins : public ::testing::TestWithParam<Twin> {};

/// The vertex numbering differs (the OBJ reader numbers vertices by first use), the triangles and
/// their corner order do not: corners are compared through each side's own indices.
TEST_P(GltfTwins, SamePixelsAndTheDifferencesCounted) {
    const Twin& twin = GetParam();
    const Drawn obj = draw(twin.name);
    const Drawn gltf = draw(std::string(twin.name) + "_gltf");
    ASSERT_EQ(obj.fb.color.size(), gltf.fb.color.size());
    EXPECT_EQ(obj.fb.to_rgba8(), gltf.fb.to_rgba8());
    const morph::Frame& a = obj.prepared.frame;
    const morph::Frame& b = gltf.prepared.frame;
    ASSERT_EQ(a.indices.size(), b.indices.size());
    EXPECT_EQ(obj.prepared.triangle_material, gltf.prepared.triangle_material);
    std::size_t positions = 0, normals = 0, texcoords = 0;
    for (std::size_t k = 0; k < a.indices.size(); ++k) {
        const std::uint32_t i = a.indices[k], j = b.indices[k];
        positions += std::memcmp(&a.positions[i], &b.positions[j], sizeof(glm::vec3)) != 0;
        normals += std::memcmp(&a.normals[i], &b.normals[j], sizeof(glm::vec3)) != 0;
        if (!b.texcoords.empty()) texcoords += std::memcmp(&a.texcoords[i], &b.texcoords[j], sizeof(glm::vec2)) != 0;
    }
    EXPECT_EQ(positions, twin.positions);
    EXPECT_EQ(normals, twin.normals);
    EXPECT_EQ(texcoords, 0u);  // (u, 1 - v) rounds as the conversion's %.9g of 1 - v did
    std::size_t pixels = 0;
    for (std::size_t p = 0; p < obj.fb.color.size(); ++p) {
        pixels += std::memcmp(&obj.fb.color[p], &gltf.fb.color[p], sizeof(glm::vec4)) != 0;
    }
    EXPECT_EQ(pixels, twin.float_pixels);
}

INSTANTIATE_TEST_SUITE_P(Khronos, GltfTwins,
                         ::testing::Values(Twin{"khronos_simple_morph", 0, 0, 0},
                                           Twin{"khronos_primitives_textured", 0, 0, 0},
                                           Twin{"khronos_morph_cube_thin", 36, 30, 14972},
                                           Twin{"khronos_morph_cube_angle", 36, 24, 18},
                                           Twin{"khronos_stress_key1", 120, 1362, 710},
                                           Twin{"khronos_stress_key8", 0, 2910, 673},
                                           Twin{"khronos_stress_blend8", 994, 2303, 2451}));

}  // namespace
}  // namespace mmm::test

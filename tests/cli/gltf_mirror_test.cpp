// Mirrored glTF nodes (a global transform with a negative determinant): their front faces are
// clockwise (glTF 2.0, "Instantiation"), so mmm reverses their winding. Culling then keeps
// their front faces, and the normals it generates for a primitive without NORMAL face out.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "mmm/scene/scene.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

/// One triangle facing +z (counter-clockwise seen from +z), without normals, drawn by node 0 as
/// it is and by node 1 mirrored in x (scale -1, 1, 1) and moved to x = 3.
fs::path write_mirrored_pair(const TempDir& dir) {
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::ofstream(dir / "tri.bin", std::ios::binary).write(reinterpret_cast<const char*>(positions), sizeof positions);
    write_text(dir / "mirror.gltf", R"({"asset":{"version":"2.0"},
        "buffers":[{"uri":"tri.bin","byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
        "nodes":[{"mesh":0},{"mesh":0,"scale":[-1,1,1],"translation":[3,0,0]}],
        "scenes":[{"nodes":[0,1]}],"scene":0})");
    return dir / "mirror.gltf";
}

scene::SceneSpec spec_for(const fs::path& file) {
    scene::SceneSpec spec;
    spec.width = 64;
    spec.height = 32;
    scene::GltfScene g;
    g.path = file;
    spec.source = g;
    spec.camera.eye = glm::vec3(1.5f, 0.5f, 4.0f);
    spec.camera.target = glm::vec3(1.5f, 0.5f, 0.0f);
    spec.cull_back_faces = true;
    return spec;
}

TEST(GltfMirror, WindingIsReversedAndGeneratedNormalsFaceOut) {
    TempDir dir;
    const scene::SceneSpec spec = spec_for(write_mirrored_pair(dir));
    const scene::SceneAssets assets = scene::load_assets(spec);
    ASSERT_TRUE(assets.ok()) << (assets.diagnostics.empty() ? "" : core::format_diagnostic(assets.diagnostics[0]));
    const morph::Frame& key = assets.keys.at(0);
    // Node 1's corners are (3,0,0), (2,0,0), (3,1,0): reversed to keep them counter-clockwise.
    EXPECT_EQ(key.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 5, 4}));
    ASSERT_EQ(key.normals.size(), 6u);
    for (const glm::vec3& n : key.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

// Culled, both triangles still show (their fronts face the camera), and lit alike: the left
// triangle's pixels and the right one's are the same colour.
TEST(GltfMirror, CulledMirroredTriangleIsDrawnAndLitLikeItsTwin) {
    TempDir dir;
    const scene::SceneSpec spec = spec_for(write_mirrored_pair(dir));
    const scene::PreparedScene prepared = scene::prepare_scene(spec);
    ASSERT_TRUE(prepared.ok());
    const raster::Framebuffer fb = scene::render_scene(prepared, 1);
    int left = 0, right = 0;
    glm::vec4 left_colour{0.0f}, right_colour{0.0f};
    for (int y = 0; y < fb.height; ++y) {
        for (int x = 0; x < fb.width; ++x) {
            const glm::vec4 c = fb.color[static_cast<std::size_t>(y * fb.width + x)];
            if (c == glm::vec4(0, 0, 0, 1)) continue;
            (x < fb.width / 2 ? left : right) += 1;
            (x < fb.width / 2 ? left_colour : right_colour) = c;
        }
    }
    EXPECT_GT(left, 20);
    EXPECT_EQ(right, left);  // mirror images of each other about the image's centre column
    EXPECT_EQ(right_colour, left_colour);
}

}  // namespace
}  // namespace mmm::test

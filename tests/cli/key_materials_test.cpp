// Each key's materials as load_assets read them (SceneAssets::key_materials) and their
// comparison (scene::same_materials), which tells the viewer whether keyframes may be loaded
// once and played by index: keys compare by what was loaded, not by how their files say it.
#include <gtest/gtest.h>

#include "demo_assets.hpp"
#include "mmm/scene/scene.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

/// The demo's cube with its mtllib line naming `mtl` and, unless `usemtl`, no usemtl line.
std::string cube_naming(const std::string& mtl, bool usemtl = true) {
    std::string obj(cli::k_demo_cube_obj);
    const std::string mtllib = "mtllib cube.mtl\n";
    obj.replace(obj.find(mtllib), mtllib.size(), "mtllib " + mtl + "\n");
    if (!usemtl) obj.erase(obj.find("usemtl shell\n"), std::string("usemtl shell\n").size());
    return obj;
}

/// The demo's cube.mtl with one line replaced.
std::string cube_mtl_with(const std::string& line, const std::string& replacement) {
    std::string mtl(cli::k_demo_cube_mtl);
    mtl.replace(mtl.find(line), line.size(), replacement);
    return mtl;
}

class KeyMaterials : public ::testing::Test {
protected:
    TempDir dir;
    scene::SceneAssets assets;
    void SetUp() override {
        ASSERT_EQ(cli::write_demo_assets(dir.path()), "");
        // The cube's material written again in a file of another name, then changed in Kd and
        // in map_Kd, and the cube without its usemtl (the same material list, used nowhere).
        write_text(dir / "copy.mtl", std::string(cli::k_demo_cube_mtl));
        write_text(dir / "kd.mtl", cube_mtl_with("Kd 1 1 1", "Kd 1 0.5 1"));
        write_text(dir / "map.mtl", cube_mtl_with("map_Kd checker.png", "map_Kd bricks.png"));
        write_text(dir / "copy.obj", cube_naming("copy.mtl"));
        write_text(dir / "kd.obj", cube_naming("kd.mtl"));
        write_text(dir / "map.obj", cube_naming("map.mtl"));
        write_text(dir / "unused.obj", cube_naming("cube.mtl", false));
        assets = scene::load_assets(scene::SceneSpec{}, {dir / "cube.obj", dir / "copy.obj", dir / "kd.obj",
                                                         dir / "map.obj", dir / "unused.obj"});
        ASSERT_TRUE(assets.ok());
        ASSERT_EQ(assets.key_materials.size(), 5u);
    }
    const scene::KeyMaterials& key(std::size_t i) const { return assets.key_materials[i]; }
};

TEST_F(KeyMaterials, EachKeyKeepsTheMaterialsItsReaderGave) {
    for (std::size_t i = 0; i < 5; ++i) {
        ASSERT_EQ(key(i).materials.size(), 1u) << i;
        EXPECT_EQ(key(i).materials[0].name, "shell") << i;
        EXPECT_EQ(key(i).triangle_material, std::vector<std::int32_t>(12, i == 4 ? -1 : 0)) << i;
    }
    EXPECT_EQ(key(2).materials[0].diffuse, glm::vec3(1.0f, 0.5f, 1.0f));
    EXPECT_EQ(key(1).materials[0].map_Kd.path, (dir / "checker.png").generic_string());
    EXPECT_EQ(key(3).materials[0].map_Kd.path, (dir / "bricks.png").generic_string());
}

TEST_F(KeyMaterials, TheSameMaterialsFromAnotherMtlFileAreTheSame) {
    EXPECT_TRUE(scene::same_materials(key(0), key(0)));
    EXPECT_TRUE(scene::same_materials(key(0), key(1)));
    EXPECT_TRUE(scene::same_materials(key(1), key(0)));
}

TEST_F(KeyMaterials, AnotherKdOrMapKdOrTriangleMaterialIsNotTheSame) {
    EXPECT_FALSE(scene::same_materials(key(0), key(2)));  // Kd
    EXPECT_FALSE(scene::same_materials(key(0), key(3)));  // map_Kd
    EXPECT_FALSE(scene::same_materials(key(3), key(0)));
    EXPECT_FALSE(scene::same_materials(key(0), key(4)));  // no usemtl: the default material drawn
    scene::KeyMaterials fewer = key(0);
    fewer.materials.clear();
    EXPECT_FALSE(scene::same_materials(key(0), fewer));
    EXPECT_FALSE(scene::same_materials(fewer, key(0)));
}

}  // namespace
}  // namespace mmm::test

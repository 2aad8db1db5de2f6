// --asset-root and the scene key asset_root: the path policy (loaders/README.md, "Paths") as a
// user meets it. An OBJ export with its textures in a sibling folder (`../textures/`) is refused
// with a message naming the flag, then drawn once the root is widened by the flag or the scene
// key; a glTF buffer outside the model's folder is refused by every command without a byte of
// that file in the message.
#include <gtest/gtest.h>

#include "demo_assets.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

/// model/obj/cube.obj + cube.mtl naming ../textures/checker.png, as exporters write them.
class AssetRoot : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override {
        ASSERT_EQ(cli::write_demo_assets(dir.path()), "");
        std::filesystem::create_directories(dir / "model/obj");
        std::filesystem::create_directories(dir / "model/textures");
        std::filesystem::rename(dir / "checker.png", dir / "model/textures/checker.png");
        std::string mtl = read_text(dir / "cube.mtl");
        const std::size_t at = mtl.find("checker.png");
        ASSERT_NE(at, std::string::npos);
        mtl.replace(at, 11, "../textures/checker.png");
        write_text(dir / "model/obj/cube.mtl", mtl);
        std::filesystem::copy_file(dir / "cube.obj", dir / "model/obj/cube.obj");
    }
    RunResult mmm(const std::vector<std::string>& args) { return run_mmm(args, dir.path()); }
};

TEST_F(AssetRoot, ASiblingTextureFolderIsRefusedUntilTheRootIsWidened) {
    const RunResult refused = mmm({"render", "model/obj/cube.obj", "--size", "16x16", "-o", "out.png"});
    EXPECT_EQ(refused.exit_code, 1);
    EXPECT_NE(refused.err.find("model/obj/cube.mtl:"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find(": error: texture '../textures/checker.png' leads outside the asset root "),
              std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("(widen it with --asset-root DIR or the scene key asset_root) [asset-refused]"),
              std::string::npos) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));

    const RunResult widened = mmm({"render", "model/obj/cube.obj", "--asset-root", "model", "--size", "16x16", "-o", "out.png"});
    EXPECT_EQ(widened.exit_code, 0) << widened.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "out.png"));
    EXPECT_EQ(mmm({"info", "model/obj/cube.obj"}).exit_code, 1);
    EXPECT_EQ(mmm({"info", "model/obj/cube.obj", "--asset-root", "model"}).exit_code, 0);
}

TEST_F(AssetRoot, TheSceneKeyIsRelativeToTheSceneFile) {
    write_text(dir / "model/scene.json", R"({"mesh_a": "obj/cube.obj", "size": [16, 16], "asset_root": "."})");
    const RunResult drawn = mmm({"render", "--scene", "model/scene.json", "-o", "out.png"});
    EXPECT_EQ(drawn.exit_code, 0) << drawn.err;
    write_text(dir / "model/scene.json", R"({"mesh_a": "obj/cube.obj", "size": [16, 16]})");
    const RunResult refused = mmm({"render", "--scene", "model/scene.json", "-o", "out2.png"});
    EXPECT_EQ(refused.exit_code, 1);
    EXPECT_NE(refused.err.find("[asset-refused]"), std::string::npos) << refused.err;
    write_text(dir / "model/scene.json", R"({"mesh_a": "obj/cube.obj", "asset_root": 3})");
    EXPECT_NE(mmm({"render", "--scene", "model/scene.json", "-o", "out3.png"}).err.find("asset_root: expected a string"),
              std::string::npos);
}

TEST_F(AssetRoot, AGltfBufferOutsideTheModelIsNeverReadNorQuoted) {
    write_text(dir / "secret.txt", "root:x:0:0:root:/root:/bin/bash\nabc\n");  // 36 bytes
    write_text(dir / "model/m.gltf", R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"../secret.txt"}],
"bufferViews":[{"buffer":0,"byteLength":36}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"info", "model/m.gltf"}, {"info", "--json", "model/m.gltf"},
          {"render", "model/m.gltf", "-o", "out.png"}}) {
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 1) << args[0];
        EXPECT_EQ(r.err.find("root:x"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("model/m.gltf:1:56: error: buffers[0].uri: '../secret.txt' leads outside the asset root "),
                  std::string::npos) << r.err;
    }
    // Widened, the same file is read: its bytes are a triangle's 9 floats (garbage, but finite).
    EXPECT_EQ(mmm({"info", "model/m.gltf", "--asset-root", "."}).exit_code, 0);
}

}  // namespace
}  // namespace mmm::test

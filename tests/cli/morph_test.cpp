// `mmm morph`: the written OBJ reads back to exactly the morph's floats; A's lines and points
// are written too (the wire cube golden drawn from the written file is the same image), with a
// warning when an `l` corner cannot hold a normal.
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "demo_assets.hpp"
#include "mmm/loaders/obj.hpp"
#include "mmm/morph/morph.hpp"
#include "run_mmm.hpp"
#include "mmm/scene/scene.hpp"

namespace mmm::test {
namespace {

class Morph : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override { ASSERT_EQ(cli::write_demo_assets(dir.path()), ""); }
    RunResult mmm(std::vector<std::string> args) { return run_mmm(args, dir.path()); }
};

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

TEST_F(Morph, WrittenMeshReadsBackToTheSameFloatBits) {
    const RunResult r = mmm({"morph", "cube.obj", "twisted.obj", "--t", "0.3", "-o", "out/m.obj"});
    ASSERT_EQ(r.exit_code, 1) << "the folder out/ does not exist: " << r.err;
    std::filesystem::create_directory(dir / "out");
    const RunResult ok = mmm({"morph", "cube.obj", "twisted.obj", "--t", "0.3", "-o", "out/m.obj"});
    ASSERT_EQ(ok.exit_code, 0) << ok.err;
    EXPECT_EQ(ok.out, "wrote out/m.obj (24 vertices, 12 triangles)\n");
    EXPECT_EQ(ok.err, "");

    const loaders::ObjResult a = loaders::read_obj(dir / "cube.obj");
    const loaders::ObjResult b = loaders::read_obj(dir / "twisted.obj");
    const morph::Frame expected = morph::morph(scene::frame_from_mesh(a.mesh), scene::frame_from_mesh(b.mesh), 0.3f);
    // Its mtllib names ../cube.mtl, outside out/: reading it back needs the wider asset root.
    loaders::ObjOptions wide;
    wide.asset_root = dir.path();
    const loaders::ObjResult written = loaders::read_obj(dir / "out/m.obj", wide);
    ASSERT_TRUE(written.ok());
    EXPECT_TRUE(same_bits(written.mesh.positions, expected.positions));
    EXPECT_TRUE(same_bits(written.mesh.normals, expected.normals));
    EXPECT_TRUE(same_bits(written.mesh.texcoords, expected.texcoords));
    EXPECT_EQ(written.mesh.indices, expected.indices);
    // mtllib points back at A's MTL from the output's folder, so the material comes along.
    ASSERT_EQ(written.mesh.materials.size(), 1u);
    EXPECT_EQ(written.mesh.materials[0].name, "shell");
    EXPECT_NE(read_text(dir / "out/m.obj").find("mtllib ../cube.mtl\n"), std::string::npos);
}

TEST_F(Morph, AtTOneTheWrittenPositionsAreBs) {
    ASSERT_EQ(mmm({"morph", "cube.obj", "twisted.obj", "--t", "1", "-o", "m.obj", "-q"}).exit_code, 0);
    const loaders::ObjResult b = loaders::read_obj(dir / "twisted.obj");
    EXPECT_TRUE(same_bits(loaders::read_obj(dir / "m.obj").mesh.positions, b.mesh.positions));
}

TEST_F(Morph, MismatchedPairIsRefused) {
    write_text(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1\n");
    write_text(dir / "m.obj", "untouched");
    const RunResult r = mmm({"morph", "cube.obj", "tri.obj", "--t", "0.5", "-o", "m.obj"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "tri.obj: error: cannot morph: cube.obj has 24 vertices, tri.obj has 3 [mesh-mismatch]\n");
    EXPECT_EQ(read_text(dir / "m.obj"), "untouched");
}

// The lines golden's mesh morphed with itself and written: drawn through the golden scene, the
// written file (its `l` chains and `p` points) gives the golden's pixels.
TEST_F(Morph, LinesAndPointsAreWrittenAndDrawTheGoldensImage) {
    const std::filesystem::path golden = data_dir().parent_path().parent_path().parent_path() / "golden";
    std::filesystem::copy_file(golden / "assets/generated/wire_cube.obj", dir / "wire_cube.obj");
    const RunResult r = mmm({"morph", "wire_cube.obj", "wire_cube.obj", "--t", "0.5", "-o", "w.obj"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "wrote w.obj (58 vertices, 12 triangles, 12 lines, 26 points)\n");
    EXPECT_EQ(r.err.find("w.obj"), std::string::npos) << "nothing of the wire cube is lost: " << r.err;
    nlohmann::json scene = nlohmann::json::parse(std::ifstream(golden / "lines_obj_wire_cube/scene.json"));
    scene["mesh_a"] = "w.obj";
    write_text(dir / "scene.json", scene.dump());
    const RunResult render = mmm({"render", "--scene", "scene.json", "-q", "-o", "w.png"});
    ASSERT_EQ(render.exit_code, 0) << render.err;
    EXPECT_EQ(pixel_hash(dir / "w.png"), pixel_hash(golden / "lines_obj_wire_cube/expected.png"));
}

// A face in the x-z plane without vn (its generated normal is +y) and a line on two of its
// vertices: OBJ's `l` has no normal slot, so those two normals are lost, and said so.
TEST_F(Morph, ALineVertexsNormalThatCannotBeWrittenIsAWarning) {
    write_text(dir / "wire.obj", "v 0 0 0\nv 0 0 1\nv 1 0 0\nf 1 2 3\nl 1 2\n");
    const RunResult r = mmm({"morph", "wire.obj", "wire.obj", "--t", "0.5", "-o", "out.obj"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "wrote out.obj (3 vertices, 1 triangles, 1 lines)\n");
    const std::string warning = "out.obj: warning: the normals of 2 vertices of lines and points are not written: OBJ's "
                                "'l' and 'p' have no normal slot, so they read back as GL's current normal (0, 0, 1) "
                                "[ignored-value]\n";
    ASSERT_GE(r.err.size(), warning.size()) << r.err;
    EXPECT_EQ(r.err.substr(r.err.size() - warning.size()), warning) << r.err;
    const loaders::ObjResult back = loaders::read_obj(dir / "out.obj");
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back.mesh.line_indices, (std::vector<std::uint32_t>{3, 4}));
    EXPECT_EQ(back.mesh.normals[0], glm::vec3(0, 1, 0));
    EXPECT_EQ(back.mesh.normals[3], glm::vec3(0, 0, 1));
    EXPECT_EQ(back.mesh.positions[4], glm::vec3(0, 0, 1));
}

TEST_F(Morph, UsageErrors) {
    RunResult r = mmm({"morph", "cube.obj", "twisted.obj", "-o", "m.obj"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "mmm morph: error: --t is required [usage]\nrun 'mmm morph --help' for usage\n");
    r = mmm({"morph", "cube.obj", "twisted.obj", "--t", "half", "-o", "m.obj"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "mmm morph: error: --t: expected a number, got 'half' [usage]\nrun 'mmm morph --help' for usage\n");
    r = mmm({"morph", "cube.obj", "--t", "0.5", "-o", "m.obj"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "mmm morph: error: B is required [usage]\nrun 'mmm morph --help' for usage\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "m.obj"));
}

}  // namespace
}  // namespace mmm::test

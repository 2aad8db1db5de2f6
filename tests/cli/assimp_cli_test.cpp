// Files read by assimp (in its reader process), from the command line: renders of a Collada and a 3DS
// cube by pixel hash, `mmm info` naming the importer, a scene naming a .dae, a morph pair of two
// Collada files with the same faces, and hostile files with their exact messages (those assimp
// cannot bound stop at the reader's memory cap).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../loaders/reader_cap.hpp"
#include "mmm/loaders/obj.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

fs::path assimp_data() { return (data_dir() / ".." / "assimp").lexically_normal(); }
fs::path golden_dir() { return (data_dir() / ".." / ".." / ".." / "golden").lexically_normal(); }
/// cube_shapes.fbx with its OBJ twins (make.py there).
fs::path shapes_data() { return golden_dir() / "assets" / "blend-shapes"; }
/// cube_morph.dae with its OBJ twins (make.py there).
fs::path collada_morph_data() { return golden_dir() / "assets" / "collada-morph"; }

class AssimpCli : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override {
        for (const char* f : {"cube_triangulate.dae", "cube_with_diffuse_texture.3DS"}) fs::copy_file(assimp_data() / f, dir / f);
    }
    RunResult mmm(std::vector<std::string> args) { return run_mmm(args, dir.path()); }
};

TEST_F(AssimpCli, RendersAColladaCubeAndA3dsCube) {
    const RunResult dae = mmm({"render", "cube_triangulate.dae", "--frame-from", "1,0.8,1.2", "--size", "64x64", "-o", "dae.png"});
    ASSERT_EQ(dae.exit_code, 0) << dae.err;
    EXPECT_EQ(dae.err, "");
    EXPECT_EQ(pixel_hash(dir / "dae.png"), "2aa39ad58a6d887c");
    const RunResult tds = mmm({"render", "cube_with_diffuse_texture.3DS", "--frame-from", "1,0.8,1.2", "--size", "64x64", "-o", "3ds.png"});
    ASSERT_EQ(tds.exit_code, 0) << tds.err;
    EXPECT_EQ(tds.err, "cube_with_diffuse_texture.3DS: warning: texture 'TEST.PNG' not found; it renders as white [texture-missing]\n");
    EXPECT_EQ(pixel_hash(dir / "3ds.png"), "a498fb35f07439e3");
}

TEST_F(AssimpCli, InfoNamesTheImporter) {
    const RunResult r = mmm({"info", "cube_triangulate.dae"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out,
              "cube_triangulate.dae\n"
              "  importer   Collada Importer (assimp)\n"
              "  meshes     1\n"
              "  positions  36\n"
              "  texcoords  0\n"
              "  normals    36\n"
              "  vertices   36 (as the importer made them)\n"
              "  triangles  12\n"
              "  materials  1\n"
              "    Blue  Kd 0.137255 0.403922 0.870588\n"
              "  groups     1\n"
              "  colors     no\n"
              "  warnings   0\n");
    const RunResult json = mmm({"info", "--json", "cube_triangulate.dae"});
    ASSERT_EQ(json.exit_code, 0) << json.err;
    EXPECT_EQ(json.out.substr(0, json.out.find("\"positions\"")),
              "{\n  \"importer\": \"Collada Importer\",\n  \"meshes\": 1,\n  \"skipped_primitives\": 0,\n  ");
}

TEST_F(AssimpCli, ASceneDrawsADaeAsMeshA) {
    write_text(dir / "scene.json", "{\"mesh_a\": \"cube_triangulate.dae\", \"camera\": {\"frame_from\": [1, 0.8, 1.2]}, "
                                   "\"size\": [64, 64]}\n");
    const RunResult r = mmm({"render", "--scene", "scene.json", "-o", "scene.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const RunResult flags = mmm({"render", "cube_triangulate.dae", "--frame-from", "1,0.8,1.2", "--size", "64x64", "-o", "flags.png"});
    ASSERT_EQ(flags.exit_code, 0) << flags.err;
    EXPECT_EQ(pixel_hash(dir / "scene.png"), pixel_hash(dir / "flags.png"));
}

/// The same cube with every position doubled: the layout is the importer's (no vertex merged by
/// value), so the two files morph as an OBJ pair does. The file's unit is the centimetre, which
/// assimp applies (0.01): halfway every coordinate is ±0.75.
TEST_F(AssimpCli, TwoColladaFilesWithTheSameFacesMorph) {
    std::string text = read_text(dir / "cube_triangulate.dae");
    const std::string positions = "-50 50 50 50 50 50 -50 -50 50 50 -50 50 -50 50 -50 50 50 -50 -50 -50 -50 50 -50 -50";
    const std::size_t at = text.find(positions);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, positions.size(), "-100 100 100 100 100 100 -100 -100 100 100 -100 100 -100 100 -100 100 100 -100 -100 -100 -100 100 -100 -100");
    write_text(dir / "big.dae", text);
    const RunResult r = mmm({"morph", "cube_triangulate.dae", "big.dae", "--t", "0.5", "-o", "half.obj"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "wrote half.obj (36 vertices, 12 triangles)\n");
    loaders::ObjOptions no_materials;
    no_materials.load_materials = false;
    const loaders::ObjResult half = loaders::read_obj(dir / "half.obj", no_materials);
    ASSERT_TRUE(half.ok());
    ASSERT_EQ(half.mesh.positions.size(), 36u);
    for (const glm::vec3& p : half.mesh.positions)
        for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(std::abs(p[c]), 0.75f);
}

TEST_F(AssimpCli, HostileFilesAreOneErrorEach) {
    write_text(dir / "empty.3ds", "");
    write_text(dir / "text.3ds", "this is not a 3DS file\n");
    write_text(dir / "cut.fbx", std::string("Kaydara FBX Binary  \0\x1a\0", 23));  // a binary FBX header, cut
    for (const auto& [file, message] : std::vector<std::pair<std::string, std::string>>{
             {"empty.3ds", "empty.3ds: error: assimp (Discreet 3DS Importer): StreamReader: File is empty or EOF is already reached [malformed-statement]\n"},
             {"text.3ds", "text.3ds: error: assimp (Discreet 3DS Importer): Chunk is too large [malformed-statement]\n"},
             {"cut.fbx", "cut.fbx: error: assimp (Autodesk FBX Importer): FBX-Tokenize (offset 0x0) file is too short [malformed-statement]\n"},
             {"missing.dae", "missing.dae: error: no such file [file-unreadable]\n"}}) {
        const RunResult r = mmm({"render", file, "-o", "out.png"});
        EXPECT_EQ(r.exit_code, 1) << file;
        EXPECT_EQ(r.err, message) << file;
        EXPECT_FALSE(fs::exists(dir / "out.png")) << file;
    }
}

TEST_F(AssimpCli, FilesAssimpCannotBoundStopAtTheReadersMemoryCap) {
    MMM_SKIP_WITHOUT_MEMORY_CAP();
    // Uncapped, assimp takes 19 GB on the first and asks for 41 GB at once on the second; the
    // reader process stops at its cap (about 2 GiB for files this small) and mmm says so.
    for (const char* f : {"grows_without_bound.dae", "asks_41_gb.3ds"}) fs::copy_file(assimp_data() / "hostile" / f, dir / f);
    const RunResult dae = mmm({"info", "grows_without_bound.dae"});
    EXPECT_EQ(dae.exit_code, 1);
    EXPECT_EQ(dae.out, "");
    EXPECT_EQ(dae.err, "grows_without_bound.dae: error: assimp (Collada Importer): needs more than 2062 MiB of memory to read "
                       "the file, its cap (ObjOptions::limits.max_assimp_memory_bytes) [too-large]\n");
    const RunResult tds = mmm({"info", "asks_41_gb.3ds"});
    EXPECT_EQ(tds.exit_code, 1);
    EXPECT_EQ(tds.err, "asks_41_gb.3ds: error: assimp (Discreet 3DS Importer): needs more than 2050 MiB of memory to read the "
                       "file, its cap (ObjOptions::limits.max_assimp_memory_bytes) [too-large]\n");
}

TEST_F(AssimpCli, MaxMemoryIsTheReadersCapAndAFailedRenderLeavesTheOutputAlone) {
    MMM_SKIP_WITHOUT_MEMORY_CAP();
    fs::copy_file(assimp_data() / "hostile" / "asks_41_gb.3ds", dir / "asks_41_gb.3ds");
    write_text(dir / "out.png", "an earlier output");
    const RunResult r = mmm({"render", "asks_41_gb.3ds", "--max-memory", "1G", "--force", "-o", "out.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "asks_41_gb.3ds: error: assimp (Discreet 3DS Importer): needs more than 1024 MiB of memory to read the "
                     "file, this process's address-space cap (mmm --max-memory) [too-large]\n");
    EXPECT_EQ(read_text(dir / "out.png"), "an earlier output");
    // The same cap reads a good file.
    const RunResult good = mmm({"render", "cube_with_diffuse_texture.3DS", "--max-memory", "1G", "-q", "--size", "16x16", "-o", "good.png"});
    EXPECT_EQ(good.exit_code, 0) << good.err;
}

/// The golden fbx_blend_shapes_obj_twins's scene with another source: its camera, lights, size.
std::string twin_scene(const std::string& source) {
    return "{" + source + ", \"camera\": {\"frame_from\": [0.6, 0.55, 1.2]}, \"lights\": [{\"direction\": [-0.3, 1.0, 0.55]}, "
                          "{\"direction\": [1.0, 0.15, 0.4], \"diffuse\": [0.3, 0.38, 0.55], \"specular\": [0, 0, 0]}], "
                          "\"size\": [256, 256]}\n";
}

class AssimpShapesCli : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override {
        for (const char* f : {"cube_shapes.fbx", "base.obj", "lift.obj", "shear.obj"}) fs::copy_file(shapes_data() / f, dir / f);
        fs::create_directory(dir / "collada");
        for (const char* f : {"cube_morph.dae", "base.obj", "lift.obj", "shear.obj", "dip.obj", "twins.mtl"})
            fs::copy_file(collada_morph_data() / f, dir / "collada" / f);
    }
    RunResult mmm(std::vector<std::string> args) { return run_mmm(args, dir.path()); }
    /// Renders `scene_text` and returns the image's pixel hash ("" and a test failure if it fails).
    std::string render(const std::string& name, const std::string& scene_text) {
        write_text(dir / (name + ".json"), scene_text);
        const RunResult r = mmm({"render", "--scene", name + ".json", "-o", name + ".png"});
        EXPECT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(r.err, "") << name;
        return r.exit_code == 0 ? pixel_hash(dir / (name + ".png")) : "";
    }
};

/// The proof: the FBX drawn through its own blend-shape channels (by order and by name) is the
/// same 8-bit image as its OBJ twins drawn through blend_shapes targets with the same weights,
/// which is the golden fbx_blend_shapes_obj_twins.
TEST_F(AssimpShapesCli, FbxBlendShapesAreTheImageOfTheirObjTwinsAndTheGolden) {
    const std::string golden = pixel_hash(golden_dir() / "fbx_blend_shapes_obj_twins" / "expected.png");
    const std::string twins = render("twins", twin_scene("\"mesh_a\": \"base.obj\", \"blend_shapes\": {\"targets\": "
                                                         "[\"lift.obj\", \"shear.obj\"], \"weights\": [0.5, 0.75]}"));
    const std::string by_order = render("order", twin_scene("\"mesh_a\": \"cube_shapes.fbx\", \"blend_shapes\": {\"weights\": [0.5, 0.75]}"));
    const std::string by_name = render("name", twin_scene("\"mesh_a\": \"cube_shapes.fbx\", \"blend_shapes\": {\"weights\": "
                                                          "{\"shear\": 0.75, \"lift\": 0.5}}"));
    EXPECT_EQ(twins, golden);
    EXPECT_EQ(by_order, golden);
    EXPECT_EQ(by_name, golden);
    // Named weights replace the file's weights only for the names given: lift at 1 (the file's,
    // as assimp reports it) and shear at 0 (the camera is framed on the base in both).
    EXPECT_EQ(render("lift_only", twin_scene("\"mesh_a\": \"cube_shapes.fbx\", \"blend_shapes\": {\"weights\": {\"shear\": 0}}")),
              render("lift_twin", twin_scene("\"mesh_a\": \"base.obj\", \"blend_shapes\": {\"targets\": [\"lift.obj\", "
                                             "\"shear.obj\"], \"weights\": [1, 0]}")));
    // No weights: the weights assimp reports, both 1.
    EXPECT_EQ(render("file_weights", twin_scene("\"mesh_a\": \"cube_shapes.fbx\", \"blend_shapes\": {}")),
              render("both", twin_scene("\"mesh_a\": \"base.obj\", \"blend_shapes\": {\"targets\": [\"lift.obj\", \"shear.obj\"], "
                                        "\"weights\": [1, 1]}")));
}

/// `mmm render FILE.fbx` draws the base, as assimp's viewer does: assimp's weights are not the
/// file's (a channel of one shape is reported at 1 whatever its DeformPercent).
TEST_F(AssimpShapesCli, RenderingTheFileAloneDrawsItsBase) {
    EXPECT_EQ(render("fbx", twin_scene("\"mesh_a\": \"cube_shapes.fbx\"")), render("base", twin_scene("\"mesh_a\": \"base.obj\"")));
}

TEST_F(AssimpShapesCli, InfoListsTheShapes) {
    const RunResult r = mmm({"info", "cube_shapes.fbx"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out,
              "cube_shapes.fbx\n"
              "  importer   Autodesk FBX Importer (assimp)\n"
              "  meshes     3\n"
              "  positions  52\n"
              "  texcoords  0\n"
              "  normals    52\n"
              "  vertices   52 (as the importer made them)\n"
              "  triangles  26\n"
              "  materials  1\n"
              "    DefaultMaterial  Kd 0.8 0.8 0.8\n"
              "  groups     1\n"
              "  colors     no\n"
              "  warnings   0\n"
              "  shapes     2\n"
              "    lift  weight 1\n"
              "    shear  weight 1\n");
    const RunResult json = mmm({"info", "--json", "cube_shapes.fbx"});
    ASSERT_EQ(json.exit_code, 0) << json.err;
    const std::size_t at = json.out.find("\"shapes\"");
    ASSERT_NE(at, std::string::npos) << json.out;
    EXPECT_EQ(json.out.substr(at), "\"shapes\": [\n    {\n      \"name\": \"lift\",\n      \"weight\": 1.0\n    },\n"
                                   "    {\n      \"name\": \"shear\",\n      \"weight\": 1.0\n    }\n  ]\n}\n");
}

TEST_F(AssimpShapesCli, WeightsTheFileCannotTakeAreErrors) {
    for (const auto& [scene, message] : std::vector<std::pair<std::string, std::string>>{
             {"{\"mesh_a\": \"cube_shapes.fbx\", \"blend_shapes\": {\"weights\": [1]}}",
              "cube_shapes.fbx: error: blend_shapes.weights: 1 weights for the 2 blend shapes of cube_shapes.fbx ('lift', "
              "'shear'): give one per shape, in this order, or name them [invalid-scene]\n"},
             {"{\"mesh_a\": \"cube_shapes.fbx\", \"blend_shapes\": {\"weights\": {\"smile\": 1}}}",
              "cube_shapes.fbx: error: blend_shapes.weights: cube_shapes.fbx has no blend shape 'smile' (it has 'lift', "
              "'shear') [invalid-scene]\n"},
             {"{\"mesh_a\": \"base.obj\", \"blend_shapes\": {}}",
              "base.obj: error: blend_shapes gives no targets, and the file has no blend shapes of its own (give "
              "blend_shapes.targets) [invalid-scene]\n"},
             {"{\"mesh_a\": \"cube_shapes.fbx\", \"blend_shapes\": {\"weights\": {\"lift\": \"much\"}}}",
              "bad.json:1:60: error: blend_shapes.weights.lift: expected a finite number [invalid-scene]\n"}}) {
        write_text(dir / "bad.json", scene + "\n");
        const RunResult r = mmm({"render", "--scene", "bad.json", "-o", "bad.png"});
        EXPECT_EQ(r.exit_code, 1) << scene;
        EXPECT_EQ(r.err, message) << scene;
        EXPECT_FALSE(fs::exists(dir / "bad.png")) << scene;
    }
}

/// The proof for Collada: the file drawn through its own morph targets (by order and by name) is
/// the same 8-bit image as its OBJ twins drawn through blend_shapes targets with the same
/// weights, which is the golden collada_morph_obj_twins; without weights, the file's own.
TEST_F(AssimpShapesCli, ColladaMorphTargetsAreTheImageOfTheirObjTwinsAndTheGolden) {
    const std::string golden = pixel_hash(golden_dir() / "collada_morph_obj_twins" / "expected.png");
    const std::string twins_targets = "\"targets\": [\"collada/lift.obj\", \"collada/shear.obj\", \"collada/dip.obj\"]";
    EXPECT_EQ(render("dae_twins", twin_scene("\"mesh_a\": \"collada/base.obj\", \"blend_shapes\": {" + twins_targets +
                                             ", \"weights\": [0.5, 0.75, 0.8]}")),
              golden);
    EXPECT_EQ(render("dae_order", twin_scene("\"mesh_a\": \"collada/cube_morph.dae\", \"blend_shapes\": {\"weights\": [0.5, 0.75, 0.8]}")),
              golden);
    EXPECT_EQ(render("dae_name", twin_scene("\"mesh_a\": \"collada/cube_morph.dae\", \"blend_shapes\": {\"weights\": {\"dip\": 0.8, "
                                            "\"shear\": 0.75, \"lift\": 0.5}}")),
              golden);
    // No weights: the file's MORPH_WEIGHT values, 0.25, 0 and 1.
    EXPECT_EQ(render("dae_file", twin_scene("\"mesh_a\": \"collada/cube_morph.dae\", \"blend_shapes\": {}")),
              render("dae_file_twins", twin_scene("\"mesh_a\": \"collada/base.obj\", \"blend_shapes\": {" + twins_targets +
                                                  ", \"weights\": [0.25, 0, 1]}")));
    // The file alone draws its base.
    EXPECT_EQ(render("dae_base", twin_scene("\"mesh_a\": \"collada/cube_morph.dae\"")),
              render("dae_base_twin", twin_scene("\"mesh_a\": \"collada/base.obj\"")));
}

TEST_F(AssimpShapesCli, InfoListsAColladaFilesMorphTargets) {
    const RunResult r = mmm({"info", "collada/cube_morph.dae"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out,
              "collada/cube_morph.dae\n"
              "  importer   Collada Importer (assimp)\n"
              "  meshes     5\n"
              "  positions  62\n"
              "  texcoords  0\n"
              "  normals    62\n"
              "  vertices   62 (as the importer made them)\n"
              "  triangles  26\n"
              "  materials  3\n"
              "    caps  Kd 0.25 0.5 0.75\n"
              "    ground  Kd 0.5 0.625 0.5\n"
              "    sides  Kd 0.75 0.375 0.25\n"
              "  groups     1\n"
              "  colors     no\n"
              "  warnings   0\n"
              "  shapes     3\n"
              "    lift  weight 0.25\n"
              "    shear  weight 0\n"
              "    dip  weight 1\n");
}

TEST_F(AssimpShapesCli, AMalformedColladaMorphControllerIsALocatedError) {
    std::ifstream in(dir / "collada" / "cube_morph.dae", std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = "count=\"2\">lift shear</IDREF_array>";
    text.replace(text.find(from), from.size(), "count=\"2\">lift floor</IDREF_array>");
    write_text(dir / "broken.dae", text);
    const RunResult r = mmm({"render", "broken.dae", "-o", "broken.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "broken.dae:70:5: error: morph controller 'cube-morph': target 'floor' has 4 vertices; its base 'cube' has 8 "
                     "[malformed-statement]\n");
    EXPECT_FALSE(fs::exists(dir / "broken.png"));
}

}  // namespace
}  // namespace mmm::test

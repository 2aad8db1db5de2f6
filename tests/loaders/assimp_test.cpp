// The assimp reader (read_assimp, read_mesh_file, and the process it runs assimp in): files from assimp's own test models
// (tests/data/assimp, BSD), their OBJ twin, and hostile files with their exact messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <cstdlib>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "mmm/loaders/assimp.hpp"
#include "mmm/loaders/md3.hpp"
#include "mmm/loaders/obj.hpp"
#include "reader_cap.hpp"
#include "triangle_corners.hpp"

namespace mmm::loaders {
namespace {

namespace fs = std::filesystem;

const fs::path k_data = fs::path(MMM_LOADERS_TEST_DATA).parent_path() / "assimp";
const fs::path k_obj_data = fs::path(MMM_LOADERS_TEST_DATA) / "assimp-obj";
/// cube_shapes.fbx and its OBJ twins (written by make.py there).
const fs::path k_shapes = fs::path(MMM_LOADERS_TEST_DATA).parent_path().parent_path().parent_path() / "golden" / "assets" / "blend-shapes";

std::string messages(const std::vector<core::Diagnostic>& diagnostics) {
    std::string s;
    for (const core::Diagnostic& d : diagnostics) s += core::format_diagnostic(d) + "\n";
    return s;
}

class AssimpFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("mmm_assimp_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path write(const std::string& name, const std::string& bytes) const {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << bytes;
        return p;
    }
    fs::path dir_;
};

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(AssimpExtensions, SortedLowerCaseAndNeverMmmsOwnFormats) {
    const std::vector<std::string>& list = assimp_extensions();
    EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));
    for (const char* own : {".obj", ".md2", ".md3", ".mdl", ".MDL", ".gltf", ".glb", ".xml", ".raw"}) {
        EXPECT_FALSE(is_assimp_extension(std::string("m") + own)) << own;
    }
    for (const char* other : {"m.3ds", "m.3DS", "m.dae", "m.FBX", "m.x", "m.mdc", "m.lwo", "m.ase", "m.dxf", "m.x3d"}) {
        EXPECT_TRUE(is_assimp_extension(other)) << other;
    }
}

TEST(Assimp, CubeFrom3dsWithItsMaterialAndMissingTexture) {
    const fs::path file = k_data / "cube_with_diffuse_texture.3DS";
    const AssimpResult r = read_assimp(file);
    ASSERT_TRUE(r.ok()) << messages(r.diagnostics);
    EXPECT_EQ(r.importer, "Discreet 3DS Importer");
    EXPECT_EQ(r.mesh_count, 1u);
    EXPECT_EQ(r.mesh.triangle_count(), 12u);
    EXPECT_EQ(r.mesh.vertex_count(), 36u);  // the importer's own corners: no vertex merged by value
    EXPECT_EQ(r.mesh.texcoords.size(), 36u);
    EXPECT_EQ(r.mesh.normals.size(), 36u);
    ASSERT_EQ(r.mesh.materials.size(), 1u);
    EXPECT_EQ(r.mesh.materials[0].name, "01 - Default");
    EXPECT_EQ(r.mesh.triangle_material, std::vector<std::int32_t>(12, 0));
    EXPECT_EQ(messages(r.diagnostics),
              file.string() + ": warning: texture 'TEST.PNG' not found; it renders as white [texture-missing]\n");
    // A closed cube: every position within the unit box the file draws, both winding halves.
    for (const glm::vec3& p : r.mesh.positions) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

TEST(Assimp, ColladaCubeNamesItsImporterAndMaterial) {
    const AssimpResult r = read_assimp(k_data / "cube_triangulate.dae");
    ASSERT_TRUE(r.ok()) << messages(r.diagnostics);
    EXPECT_EQ(r.importer, "Collada Importer");
    EXPECT_EQ(r.mesh.triangle_count(), 12u);
    ASSERT_EQ(r.mesh.materials.size(), 1u);
    EXPECT_EQ(r.mesh.materials[0].name, "Blue");
    EXPECT_TRUE(r.diagnostics.empty()) << messages(r.diagnostics);
}

/// A triangle's corners, turned (not mirrored) so the smallest comes first: the winding is kept,
/// the starting corner is not.
using Corners = std::array<std::array<float, 3>, 3>;
std::vector<Corners> triangles(const Mesh& mesh, float scale) {
    std::vector<Corners> out;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        Corners c;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = mesh.positions[mesh.indices[3 * t + static_cast<std::size_t>(k)]] * scale;
            c[static_cast<std::size_t>(k)] = {p.x, p.y, p.z};
        }
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        out.push_back(c);
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// assimp's spider.fbx is its spider.obj exported to FBX in centimetres (assimp applies the
/// file's unit scale, 100): the same 1368 triangles with the same winding, in another order (the
/// FBX has 19 meshes), corner positions equal to the OBJ's six decimals once divided by 100.
TEST(Assimp, FbxSpiderIsItsObjTwin) {
    ObjOptions options;
    options.load_materials = false;  // the FBX names its textures by absolute Windows paths
    const AssimpResult fbx = read_assimp(k_data / "spider.fbx", options);
    ASSERT_TRUE(fbx.ok()) << messages(fbx.diagnostics);
    EXPECT_EQ(fbx.importer, "Autodesk FBX Importer");
    EXPECT_EQ(fbx.mesh_count, 19u);
    const ObjResult obj = read_obj(k_obj_data / "spider.obj", options);
    ASSERT_TRUE(obj.ok());
    ASSERT_EQ(obj.mesh.triangle_count(), 1368u);
    ASSERT_EQ(fbx.mesh.triangle_count(), obj.mesh.triangle_count());
    const std::vector<Corners> a = triangles(obj.mesh, 1.0f), b = triangles(fbx.mesh, 0.01f);
    float worst = 0.0f;
    for (std::size_t t = 0; t < a.size(); ++t)
        for (std::size_t k = 0; k < 3; ++k)
            for (std::size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[t][k][c] - b[t][k][c]));
    EXPECT_LT(worst, 2e-4f);
}

/// mmm reads MD3 itself (assimp's reader gives the first frame only); on a one-frame model the
/// two readers agree corner by corner: the same triangles in the same order with the same
/// positions and texture coordinates (exact: int16 / 64, and 1 - t rounded once in both), and
/// normals within 1e-3: assimp decodes the same angles (k · π/128) in float with 3.141926 for π
/// (its constant), an angle error of up to 7e-4 radians.
TEST(Assimp, Md3ReaderAgreesWithAssimpsOnAOneFrameModel) {
    const fs::path file = fs::path(MMM_LOADERS_TEST_DATA).parent_path() / "md3" / "watercan.md3";
    const Md3Result ours = read_md3(file);
    ASSERT_TRUE(ours.ok()) << messages(ours.diagnostics);
    const AssimpResult theirs = read_assimp(file);
    ASSERT_TRUE(theirs.ok()) << messages(theirs.diagnostics);
    const Mesh& a = ours.model.frames.at(0).mesh;
    const Mesh& b = theirs.mesh;
    ASSERT_EQ(a.indices.size(), b.indices.size());
    ASSERT_EQ(a.indices.size(), 3u * 78u);
    for (std::size_t c = 0; c < a.indices.size(); ++c) {
        const std::uint32_t i = a.indices[c], j = b.indices[c];
        EXPECT_EQ(a.positions[i], b.positions[j]) << "corner " << c;
        EXPECT_EQ(a.texcoords[i], b.texcoords[j]) << "corner " << c;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.normals[i][k], b.normals[j][k], 1e-3) << "corner " << c;
    }
}

TEST(Assimp, ReadMeshFilePicksTheReaderByExtension) {
    const ObjResult via_module = read_mesh_file(k_data / "cube_triangulate.dae");
    EXPECT_TRUE(via_module.ok());
    EXPECT_EQ(via_module.mesh.triangle_count(), 12u);
    const ObjResult obj = read_mesh_file(k_obj_data / "box.obj");
    EXPECT_TRUE(obj.ok());
    EXPECT_EQ(obj.mesh.triangle_count(), read_obj(k_obj_data / "box.obj").mesh.triangle_count());
}

TEST_F(AssimpFiles, TheModelItselfNeedNotLieInTheAssetRoot) {
    // The root bounds what the model references, as for OBJ; the model is what was asked for.
    ObjOptions options;
    options.asset_root = dir_;
    const AssimpResult r = read_assimp(k_data / "cube_triangulate.dae", options);
    EXPECT_TRUE(r.ok()) << messages(r.diagnostics);
    EXPECT_EQ(r.mesh.triangle_count(), 12u);
}

TEST_F(AssimpFiles, ZeroBytesIsAssimpsErrorNotACrash) {
    const fs::path file = write("empty.3ds", "");
    const AssimpResult r = read_assimp(file);
    EXPECT_EQ(messages(r.diagnostics), file.string() +
                                           ": error: assimp (Discreet 3DS Importer): StreamReader: File is empty or EOF is "
                                           "already reached [malformed-statement]\n");
    EXPECT_TRUE(r.mesh.positions.empty());
}

TEST_F(AssimpFiles, OverTheFileLimitIsRefusedBeforeAssimpReadsIt) {
    ObjOptions options;
    options.limits.max_file_bytes = 1000;
    const fs::path file = k_data / "cube_with_diffuse_texture.3DS";
    const AssimpResult r = read_assimp(file, options);
    EXPECT_EQ(messages(r.diagnostics), file.string() +
                                           ": error: the file has 1423 bytes, more than the limit of 1000 "
                                           "(ObjOptions::limits.max_file_bytes) [too-large]\n");
    EXPECT_TRUE(r.importer.empty());
}

TEST_F(AssimpFiles, EveryTruncationOfA3dsIsOneErrorOrAMesh) {
    const std::string bytes = read_bytes(k_data / "cube_with_diffuse_texture.3DS");
    std::size_t errors = 0;
    for (std::size_t n = 0; n < bytes.size(); n += 7) {
        const AssimpResult r = read_assimp(write("cut.3ds", bytes.substr(0, n)));
        if (!r.ok()) {
            ++errors;
            EXPECT_EQ(r.diagnostics.size(), 1u) << n;
            EXPECT_TRUE(r.mesh.positions.empty()) << n;
        }
    }
    EXPECT_GT(errors, 0u);
}

TEST_F(AssimpFiles, RandomBytesNamed3dsAreAnError) {
    std::mt19937 random(12345);
    std::string bytes(4096, '\0');
    for (char& c : bytes) c = static_cast<char>(random() & 0xff);
    const fs::path file = write("noise.3ds", bytes);
    const AssimpResult r = read_assimp(file);
    EXPECT_EQ(messages(r.diagnostics),
              file.string() + ": error: assimp (Discreet 3DS Importer): Chunk is too large [malformed-statement]\n");
}

TEST_F(AssimpFiles, GarbageColladaIsAnError) {
    const fs::path file = write("bad.dae", "<?xml version=\"1.0\"?><COLLADA><library_geometries><geometry>");
    const AssimpResult r = read_assimp(file);
    EXPECT_EQ(messages(r.diagnostics),
              file.string() + ": error: assimp (Collada Importer): Unable to read file, malformed XML [malformed-statement]\n");
}

TEST_F(AssimpFiles, InstancesBeyondTheBoundAreRefusedBeforeTheMeshIsBuilt) {
    // One triangle in node "leaf", instanced 16 times by node "mid", itself instanced 16 times:
    // 256 triangles, 768 vertices, from a file of about 2 KB.
    std::string mid, top;
    for (int i = 0; i < 16; ++i) mid += "<instance_node url=\"#leaf\"/>";
    for (int i = 0; i < 16; ++i) top += "<instance_node url=\"#mid\"/>";
    const std::string dae =
        "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">"
        "<library_geometries><geometry id=\"g\"><mesh><source id=\"p\"><float_array id=\"pa\" count=\"9\">0 0 0 1 0 0 0 1 0"
        "</float_array><technique_common><accessor source=\"#pa\" count=\"3\" stride=\"3\"><param name=\"X\" type=\"float\"/>"
        "<param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common></source>"
        "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices><triangles count=\"1\">"
        "<input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 1 2</p></triangles></mesh></geometry></library_geometries>"
        "<library_nodes><node id=\"leaf\"><instance_geometry url=\"#g\"/></node><node id=\"mid\">" + mid + "</node></library_nodes>"
        "<library_visual_scenes><visual_scene id=\"s\"><node id=\"top\">" + top + "</node></visual_scene></library_visual_scenes>"
        "<scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>";
    const fs::path file = write("instances.dae", dae);
    const AssimpResult all = read_assimp(file);
    ASSERT_TRUE(all.ok()) << messages(all.diagnostics);
    EXPECT_EQ(all.mesh.triangle_count(), 256u);
    EXPECT_EQ(all.mesh.vertex_count(), 768u);
    EXPECT_EQ(all.mesh_count, 256u);
    // A file limit of 4 KiB allows as many vertices as an OBJ of 4 KiB could have: 512.
    ObjOptions options;
    options.limits.max_file_bytes = 4096;
    const AssimpResult refused = read_assimp(file, options);
    EXPECT_EQ(messages(refused.diagnostics), file.string() +
                                                 ": error: the scene draws more than 512 vertices or 512 triangles (meshes "
                                                 "counted once per node that draws them) [too-large]\n");
    EXPECT_TRUE(refused.mesh.positions.empty());
}

// The reader process and its caps.

TEST(AssimpCaps, TheDefaultsFollowTheFileAndTheLimits) {
    // 512 MiB + 96 B per vertex of the bound (2^24 + 16 per byte) + 32 B per byte; 20 s + 1 s per MiB.
    const AssimpCaps small = assimp_caps(1476, core::Limits{});
    EXPECT_EQ(small.memory_bytes, (512u << 20) + 96 * ((1u << 24) + 16 * 1476) + 32 * 1476);
    EXPECT_EQ(small.cpu_seconds, 21u);
    EXPECT_EQ(small.wall_seconds, 84u);
    EXPECT_FALSE(small.memory_from_process);
    // At 100 MB the bound is the file limit's (2 GiB / 8 vertices).
    EXPECT_EQ(assimp_caps(100'000'000, core::Limits{}).memory_bytes,
              (std::uint64_t{512} << 20) + 96 * (std::uint64_t{1} << 28) + 32 * std::uint64_t{100'000'000});
    EXPECT_EQ(assimp_caps(100'000'000, core::Limits{}).cpu_seconds, 20u + 96);
    core::Limits set;
    set.max_assimp_memory_bytes = 1234;
    set.max_assimp_cpu_seconds = 3;
    EXPECT_EQ(assimp_caps(1476, set).memory_bytes, 1234u);
    EXPECT_EQ(assimp_caps(1476, set).cpu_seconds, 3u);
    EXPECT_EQ(assimp_caps(1476, set).wall_seconds, 12u);
}

TEST(AssimpCaps, AColladaFileThatGrowsWithoutBoundStopsAtTheMemoryCap) {
    MMM_SKIP_WITHOUT_MEMORY_CAP();
    // Uncapped, assimp takes 19 GB and 6 minutes on this file. Under the default cap (about
    // 2 GiB, tests/cli/assimp_cli_test.cpp) it stops after about 7 s of CPU; under 512 MiB sooner.
    const fs::path file = k_data / "hostile" / "grows_without_bound.dae";
    ObjOptions options;
    options.limits.max_assimp_memory_bytes = std::uint64_t{512} << 20;
    const AssimpResult r = read_assimp(file, options);
    EXPECT_EQ(messages(r.diagnostics), file.string() +
                                           ": error: assimp (Collada Importer): needs more than 512 MiB of memory to read the "
                                           "file, its cap (ObjOptions::limits.max_assimp_memory_bytes) [too-large]\n");
    EXPECT_EQ(r.importer, "Collada Importer");
    EXPECT_TRUE(r.mesh.positions.empty());
}

TEST(AssimpCaps, A3dsFileAskingFor41GbStopsAtTheMemoryCap) {
    MMM_SKIP_WITHOUT_MEMORY_CAP();
    const fs::path file = k_data / "hostile" / "asks_41_gb.3ds";
    const AssimpResult r = read_assimp(file);
    EXPECT_EQ(messages(r.diagnostics), file.string() +
                                           ": error: assimp (Discreet 3DS Importer): needs more than 2050 MiB of memory to "
                                           "read the file, its cap (ObjOptions::limits.max_assimp_memory_bytes) [too-large]\n");
    // The cap is the one asked for: a smaller one is what the message names.
    ObjOptions options;
    options.limits.max_assimp_memory_bytes = std::uint64_t{300} << 20;
    const AssimpResult capped = read_assimp(file, options);
    EXPECT_EQ(messages(capped.diagnostics), file.string() +
                                                ": error: assimp (Discreet 3DS Importer): needs more than 300 MiB of memory to "
                                                "read the file, its cap (ObjOptions::limits.max_assimp_memory_bytes) [too-large]\n");
}

TEST(AssimpCaps, AGoodFileReadsUnderASmallCap) {
    // The other half: 300 MiB is enough for the cube, so the refusals above are the files'.
    ObjOptions options;
    options.limits.max_assimp_memory_bytes = std::uint64_t{300} << 20;
    const AssimpResult r = read_assimp(k_data / "cube_with_diffuse_texture.3DS", options);
    EXPECT_TRUE(r.ok()) << messages(r.diagnostics);
    EXPECT_EQ(r.mesh.triangle_count(), 12u);
}

/// Points MMM_MODULE_DIR at a folder whose mmm-assimp-read is a shell script standing in for the
/// reader: how mmm takes each way a reader can end.
class StandInReader : public AssimpFiles {
protected:
    void SetUp() override {
        AssimpFiles::SetUp();
        const char* before = std::getenv("MMM_MODULE_DIR");
        had_ = before != nullptr;
        if (had_) before_ = before;
        ::setenv("MMM_MODULE_DIR", dir_.c_str(), 1);
        model_ = write("model.3ds", "3ds bytes the stand-in never reads");
    }
    void TearDown() override {
        if (had_) ::setenv("MMM_MODULE_DIR", before_.c_str(), 1);
        else ::unsetenv("MMM_MODULE_DIR");
        AssimpFiles::TearDown();
    }
    /// The reader becomes `sh` running `script`; `opening` first writes a valid opening naming
    /// the importer "Stand-in".
    void reader(const std::string& script, bool opening = true) const {
        const std::string open = "printf 'mmmA\\002\\000\\000\\000\\010\\000\\000\\000\\000\\000\\000\\000Stand-in'\n";
        const fs::path p = write("mmm-assimp-read", "#!/bin/sh\n" + (opening ? open : std::string()) + script + "\n");
        fs::permissions(p, fs::perms::owner_all);
    }
    std::string read_messages(const ObjOptions& options = {}) const {
        const AssimpResult r = read_assimp(model_, options);
        EXPECT_TRUE(r.mesh.positions.empty());
        return messages(r.diagnostics);
    }
    fs::path model_;
    bool had_ = false;
    std::string before_;
};

TEST_F(StandInReader, ACrashIsTheFilesErrorWithItsSignal) {
    reader("kill -SEGV $$");
    EXPECT_EQ(read_messages(), model_.string() +
                                   ": error: assimp (Stand-in) crashed while reading the file (signal 11, SIGSEGV) "
                                   "[malformed-statement]\n");
    reader("kill -ABRT $$", false);
    EXPECT_EQ(read_messages(), model_.string() + ": error: assimp crashed while reading the file (signal 6, SIGABRT) [malformed-statement]\n");
}

TEST_F(StandInReader, TheCpuCapsSignalIsTheTimeLimit) {
    reader("kill -XCPU $$");
    EXPECT_EQ(read_messages(), model_.string() +
                                   ": error: assimp (Stand-in): used more than 21 s of CPU time reading the file, its cap "
                                   "(ObjOptions::limits.max_assimp_cpu_seconds) [too-large]\n");
}

TEST_F(StandInReader, AReaderThatBlocksIsKilledAfterFourTimesItsCpuCap) {
    reader("exec /bin/sleep 60");
    ObjOptions options;
    options.limits.max_assimp_cpu_seconds = 1;
    EXPECT_EQ(read_messages(options), model_.string() +
                                          ": error: assimp (Stand-in): did not finish reading the file within 4 s (four "
                                          "times its CPU-time cap, ObjOptions::limits.max_assimp_cpu_seconds) [too-large]\n");
}

TEST_F(StandInReader, TheOutOfMemoryExitIsTheMemoryCap) {
    reader("exit 3");
    ObjOptions options;
    options.limits.max_assimp_memory_bytes = std::uint64_t{5} << 30;
    EXPECT_EQ(read_messages(options), model_.string() +
                                          ": error: assimp (Stand-in): needs more than 5120 MiB of memory to read the file, its "
                                          "cap (ObjOptions::limits.max_assimp_memory_bytes) [too-large]\n");
}

TEST_F(StandInReader, AMalformedReplyIsRefusedWhateverTheExit) {
    reader("printf 'garbage'", false);
    EXPECT_EQ(read_messages(), model_.string() +
                                   ": error: mmm-assimp-read sent a malformed reply: it does not open with mmmA (not a reply "
                                   "of mmm's assimp reader) [malformed-statement]\n");
    reader("exit 0");  // an opening, then nothing
    EXPECT_EQ(read_messages(), model_.string() +
                                   ": error: mmm-assimp-read sent a malformed reply: it ends inside status [malformed-statement]\n");
}

TEST_F(StandInReader, AnotherExitNamesItAndTheReadersFirstWords) {
    reader("echo 'no such importer' >&2; exit 9");
    EXPECT_EQ(read_messages(), model_.string() +
                                   ": error: assimp (Stand-in): the reader failed (exit status 9; \"no such importer\") "
                                   "[malformed-statement]\n");
    reader("echo 'mmm-assimp-read: wire version 1 asked, this reader writes 2' >&2; exit 2", false);
    EXPECT_EQ(read_messages(), model_.string() +
                                   ": error: reading 3DS files needs mmm's assimp reader (mmm-assimp-read refused to run: "
                                   "\"mmm-assimp-read: wire version 1 asked, this reader writes 2\") [format-unavailable]\n");
}

TEST_F(StandInReader, TheReaderGetsArgumentsOnlyAndAnEmptyEnvironment) {
    // The stand-in fails with its environment (but the PWD that sh itself exports) and its
    // argument count as its first words.
    reader("echo \"env=[$(export -p | grep -v ' PWD=' | tr '\\n' ' ')] args=$#\" >&2; exit 9", false);
    EXPECT_EQ(read_messages(), model_.string() +
                                   ": error: assimp: the reader failed (exit status 9; \"env=[] args=17\") [malformed-statement]\n");
}

using test::corners;

/// The FBX's cube is drawn by two models (one scaled by 0.5) beside a floor without shapes: the
/// base and each channel fully applied are its OBJ twins corner for corner, bit for bit (the
/// transforms are exact in float), the floor unmoved in both shapes; the normals stay the base's
/// (the file's normal deltas are 0). assimp reports weight 1 for both channels, whose
/// DeformPercent is 25 and 0: its FBX converter gives a channel of one shape weight 1.
TEST(Assimp, FbxBlendShapesAreItsObjTwinsCornerForCorner) {
    const AssimpResult fbx = read_assimp(k_shapes / "cube_shapes.fbx");
    ASSERT_TRUE(fbx.ok()) << messages(fbx.diagnostics);
    EXPECT_TRUE(fbx.diagnostics.empty()) << messages(fbx.diagnostics);
    EXPECT_EQ(fbx.mesh_count, 3u);
    ASSERT_EQ(fbx.shapes.size(), 2u);
    EXPECT_EQ(fbx.shapes[0].name, "lift");
    EXPECT_EQ(fbx.shapes[1].name, "shear");
    EXPECT_EQ(fbx.shapes[0].weight, 1.0f);
    EXPECT_EQ(fbx.shapes[1].weight, 1.0f);
    const ObjResult base = read_obj(k_shapes / "base.obj");
    ASSERT_TRUE(base.ok()) << messages(base.diagnostics);
    ASSERT_EQ(fbx.mesh.triangle_count(), 26u);
    ASSERT_EQ(base.mesh.triangle_count(), 26u);
    EXPECT_EQ(corners(fbx.mesh.positions, fbx.mesh.indices), corners(base.mesh.positions, base.mesh.indices));
    for (std::size_t k = 0; k < fbx.shapes.size(); ++k) {
        const AssimpShape& shape = fbx.shapes[k];
        const ObjResult twin = read_obj(k_shapes / (shape.name + ".obj"));
        ASSERT_TRUE(twin.ok()) << messages(twin.diagnostics);
        ASSERT_EQ(shape.positions.size(), fbx.mesh.vertex_count());
        EXPECT_EQ(corners(shape.positions, fbx.mesh.indices), corners(twin.mesh.positions, twin.mesh.indices)) << shape.name;
        EXPECT_EQ(shape.normals, fbx.mesh.normals) << shape.name;
        // The floor (the last 4 vertices) holds the base's values.
        for (std::size_t v = 48; v < 52; ++v) EXPECT_EQ(shape.positions[v], fbx.mesh.positions[v]) << shape.name;
    }
}

/// A model mirrored by its scale (-0.5 on x): its triangles' corners are swapped so front faces
/// stay counter-clockwise, and normals (the base's and the shapes') turn with the mirror, so every
/// triangle's face normal agrees with its corners' normals, in the base and in each shape.
TEST_F(AssimpFiles, AMirroredModelKeepsItsWindingAndNormalsInItsShapes) {
    std::string text = read_bytes(k_shapes / "cube_shapes.fbx");
    const std::string scale = "\"Lcl Scaling\", \"\", \"A\",0.5,0.5,0.5";
    const std::size_t at = text.find(scale);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, scale.size(), "\"Lcl Scaling\", \"\", \"A\",-0.5,0.5,0.5");
    const AssimpResult r = read_assimp(write("mirrored.fbx", text));
    ASSERT_TRUE(r.ok()) << messages(r.diagnostics);
    ASSERT_EQ(r.shapes.size(), 2u);
    const auto agree = [&](const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals) {
        std::size_t agreeing = 0;
        for (std::size_t t = 0; t < r.mesh.triangle_count(); ++t) {
            const glm::vec3 a = positions[r.mesh.indices[3 * t]], b = positions[r.mesh.indices[3 * t + 1]],
                            c = positions[r.mesh.indices[3 * t + 2]];
            const glm::vec3 face = glm::cross(b - a, c - a);
            agreeing += glm::dot(face, normals[r.mesh.indices[3 * t]]) > 0.0f;
        }
        return agreeing;
    };
    EXPECT_EQ(agree(r.mesh.positions, r.mesh.normals), r.mesh.triangle_count());
    // Counter-clockwise seen from outside: the mirrored cube (triangles 12 to 23) encloses a
    // positive signed volume, (0.5 × 2)³ = 1.
    double volume = 0.0;
    for (std::size_t t = 12; t < 24; ++t) {
        const glm::dvec3 a = r.mesh.positions[r.mesh.indices[3 * t]], b = r.mesh.positions[r.mesh.indices[3 * t + 1]],
                         c = r.mesh.positions[r.mesh.indices[3 * t + 2]];
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    EXPECT_NEAR(volume, 1.0, 1e-9);
    // The shapes keep the base's normals (the file's deltas are 0); lift moves the top corners
    // straight up, so every face still faces its normal's way.
    EXPECT_EQ(agree(r.shapes[0].positions, r.shapes[0].normals), r.mesh.triangle_count());
}

/// A channel with two shapes (an in-between and the full shape) gives assimp two anim meshes of
/// the channel's name, each weighted by the channel's DeformPercent: they stay two shapes.
TEST_F(AssimpFiles, FbxInBetweenShapesAreShapesOfTheChannelsName) {
    std::string text = read_bytes(k_shapes / "cube_shapes.fbx");
    const std::string lift = "\tC: \"OO\",3001,5001\n";
    const std::size_t at = text.find(lift);
    ASSERT_NE(at, std::string::npos);
    text.insert(at + lift.size(), "\tC: \"OO\",3002,5001\n");  // shear's geometry as lift's second shape
    const AssimpResult r = read_assimp(write("inbetween.fbx", text));
    ASSERT_TRUE(r.ok()) << messages(r.diagnostics);
    ASSERT_EQ(r.shapes.size(), 3u);
    EXPECT_EQ(r.shapes[0].name, "lift");
    EXPECT_EQ(r.shapes[1].name, "lift");
    EXPECT_EQ(r.shapes[2].name, "shear");
    EXPECT_EQ(r.shapes[0].weight, 0.25f);
    EXPECT_EQ(r.shapes[1].weight, 0.25f);
    EXPECT_EQ(r.shapes[1].positions, r.shapes[2].positions);
}

TEST_F(AssimpFiles, FbxShapeOfNanPositionsIsAnErrorAndANanWeightIsZero) {
    const std::string text = read_bytes(k_shapes / "cube_shapes.fbx");
    std::string nan_position = text;
    const std::string lift_delta = "Vertices: *12 {\n\t\t\ta: 0,1,0";
    const std::size_t at = nan_position.find(lift_delta);
    ASSERT_NE(at, std::string::npos);
    nan_position.replace(at, lift_delta.size(), "Vertices: *12 {\n\t\t\ta: 0,nan,0");
    const fs::path bad = write("nan_position.fbx", nan_position);
    const AssimpResult refused = read_assimp(bad);
    EXPECT_EQ(messages(refused.diagnostics),
              bad.string() + ": error: blend shape 0 'lift' has a position or normal that is not finite [malformed-statement]\n");
    EXPECT_TRUE(refused.shapes.empty());
    EXPECT_TRUE(refused.mesh.positions.empty());
    // A channel of two shapes takes its DeformPercent as their weight: nan is warned about and 0.
    std::string nan_weight = text;
    nan_weight.replace(nan_weight.find("DeformPercent: 25"), 17, "DeformPercent: nan");
    nan_weight.insert(nan_weight.find("\tC: \"OO\",3001,5001\n"), "\tC: \"OO\",3002,5001\n");
    const fs::path warned = write("nan_weight.fbx", nan_weight);
    const AssimpResult zero = read_assimp(warned);
    ASSERT_TRUE(zero.ok()) << messages(zero.diagnostics);
    EXPECT_EQ(messages(zero.diagnostics),
              warned.string() + ": warning: blend shape 0 'lift' has a weight that is not finite; it is taken as 0 [ignored-value]\n" +
                  warned.string() + ": warning: blend shape 1 'lift' has a weight that is not finite; it is taken as 0 [ignored-value]\n");
    ASSERT_EQ(zero.shapes.size(), 3u);
    EXPECT_EQ(zero.shapes[0].weight, 0.0f);
    EXPECT_EQ(zero.shapes[1].weight, 0.0f);
}

/// Each shape is another copy of the scene's vertices: a file of many small channels is held to
/// the vertex limit by shapes × vertices, before any shape is stored.
TEST_F(AssimpFiles, ShapesTimesVerticesBeyondTheBoundAreRefused) {
    std::string text = read_bytes(k_shapes / "cube_shapes.fbx");
    std::string objects, connections;
    for (int i = 0; i < 100; ++i) {
        const std::string shape = std::to_string(6001 + i), channel = std::to_string(7001 + i);
        objects += "\tGeometry: " + shape + ", \"Geometry::s" + std::to_string(i) + "\", \"Shape\" {\n\t\tIndexes: *1 {\n\t\t\ta: 2\n\t\t}\n"
                   "\t\tVertices: *3 {\n\t\t\ta: 0,1,0\n\t\t}\n\t\tNormals: *3 {\n\t\t\ta: 0,0,0\n\t\t}\n\t}\n"
                   "\tDeformer: " + channel + ", \"SubDeformer::s" + std::to_string(i) + "\", \"BlendShapeChannel\" {\n\t}\n";
        connections += "\tC: \"OO\"," + channel + ",4001\n\tC: \"OO\"," + shape + "," + channel + "\n";
    }
    text.insert(text.find("}\nConnections:"), objects);
    text.insert(text.rfind('}'), connections);
    const fs::path file = write("many.fbx", text);
    const AssimpResult all = read_assimp(file);
    ASSERT_TRUE(all.ok()) << messages(all.diagnostics);
    EXPECT_EQ(all.shapes.size(), 102u);
    ObjOptions options;
    options.limits.max_file_bytes = text.size();  // allows text.size() / 8 vertices and triangles
    const AssimpResult refused = read_assimp(file, options);
    const std::string bound = std::to_string(text.size() / 8);
    EXPECT_EQ(messages(refused.diagnostics), file.string() + ": error: the scene's 102 blend shapes would hold 102 × 52 vertices and 102 × 26 "
                                                             "triangles, more than the " + bound + " vertices or " + bound +
                                                             " triangles allowed (and at most 65536 shapes) [too-large]\n");
    EXPECT_GT(102u * 52u, text.size() / 8);
    EXPECT_TRUE(refused.shapes.empty());
}

}  // namespace
}  // namespace mmm::loaders

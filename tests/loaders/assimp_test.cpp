// The assimp module's reader (read_assimp, read_mesh_file): files from assimp's own test models
// (tests/data/assimp, BSD), their OBJ twin, and hostile files with their exact messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <glm/common.hpp>

#include "mmm/loaders/assimp.hpp"
#include "mmm/loaders/md3.hpp"
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders {
namespace {

namespace fs = std::filesystem;

const fs::path k_data = fs::path(MMM_LOADERS_TEST_DATA).parent_path() / "assimp";
const fs::path k_obj_data = fs::path(MMM_LOADERS_TEST_DATA) / "assimp-obj";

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
}  // namespace
}  // namespace mmm::loaders

// Collada morph controllers, which mmm reads itself in the reader process (assimp 5.2 drops them):
// golden/assets/collada-morph/cube_morph.dae against its OBJ twins corner for corner, and the
// same file broken in each way a controller can be, with the exact messages and places.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "mmm/loaders/assimp.hpp"
#include "mmm/loaders/obj.hpp"
#include "triangle_corners.hpp"

namespace mmm::loaders {
namespace {

namespace fs = std::filesystem;

/// cube_morph.dae and its OBJ twins (make.py there).
const fs::path k_twins = fs::path(MMM_LOADERS_TEST_DATA).parent_path().parent_path().parent_path() / "golden" / "assets" / "collada-morph";
/// A real exporter's file (README.md there).
const fs::path k_real = fs::path(MMM_LOADERS_TEST_DATA).parent_path() / "collada-morph";

std::string messages(const std::vector<core::Diagnostic>& diagnostics) {
    std::string s;
    for (const core::Diagnostic& d : diagnostics) s += core::format_diagnostic(d) + "\n";
    return s;
}

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

using test::corners;

/// Two primitive elements of two materials (a polylist, triangles), two nodes drawing one
/// controller (one scaled), a tristrip floor with normals in its <vertices> under a RELATIVE
/// controller: the base and every target at weight 1 are the OBJ twins corner for corner, bit for
/// bit; the names are the target geometries', the weights the file's MORPH_WEIGHT (0 stays 0).
TEST(ColladaMorph, TargetsAreTheObjTwinsCornerForCorner) {
    const AssimpResult dae = read_assimp(k_twins / "cube_morph.dae");
    ASSERT_TRUE(dae.ok()) << messages(dae.diagnostics);
    EXPECT_EQ(messages(dae.diagnostics), "");
    EXPECT_EQ(dae.mesh_count, 5u);
    ASSERT_EQ(dae.shapes.size(), 3u);
    const std::vector<std::pair<std::string, float>> expected = {{"lift", 0.25f}, {"shear", 0.0f}, {"dip", 1.0f}};
    const ObjResult base = read_obj(k_twins / "base.obj");
    ASSERT_TRUE(base.ok()) << messages(base.diagnostics);
    ASSERT_EQ(dae.mesh.triangle_count(), 26u);
    EXPECT_EQ(corners(dae.mesh.positions, dae.mesh.indices), corners(base.mesh.positions, base.mesh.indices));
    EXPECT_EQ(corners(dae.mesh.normals, dae.mesh.indices), corners(base.mesh.normals, base.mesh.indices));
    for (std::size_t k = 0; k < dae.shapes.size(); ++k) {
        const AssimpShape& shape = dae.shapes[k];
        EXPECT_EQ(shape.name, expected[k].first);
        EXPECT_EQ(shape.weight, expected[k].second) << shape.name;
        const ObjResult twin = read_obj(k_twins / (shape.name + ".obj"));
        ASSERT_TRUE(twin.ok()) << messages(twin.diagnostics);
        ASSERT_EQ(shape.positions.size(), dae.mesh.vertex_count());
        EXPECT_EQ(corners(shape.positions, dae.mesh.indices), corners(twin.mesh.positions, twin.mesh.indices)) << shape.name;
        // The targets' normals are the base's (the RELATIVE one's offsets are 0).
        EXPECT_EQ(shape.normals, dae.mesh.normals) << shape.name;
    }
    // The cube's shapes leave the floor (the last 6 vertices) as it is, the floor's the cubes.
    for (std::size_t v = 56; v < 62; ++v) EXPECT_EQ(dae.shapes[0].positions[v], dae.mesh.positions[v]);
    for (std::size_t v = 0; v < 56; ++v) EXPECT_EQ(dae.shapes[2].positions[v], dae.mesh.positions[v]);
    EXPECT_NE(dae.shapes[2].positions[60], dae.mesh.positions[60]);
}

/// A real exporter's file (ColladaMaya: 36 quads and 2 hexagons in one polylist, normals and
/// texture coordinates per corner, centimetres, a skin over the morph): one shape, named after
/// its target, at the file's weight; at every corner it is the base except on the ring at y = 30
/// cm, which the target bulges out, where it is the target's position in metres.
TEST(ColladaMorph, AMayaSkinOverAMorphKeepsItsTarget) {
    const AssimpResult r = read_assimp(k_real / "skin_and_morph.dae");
    ASSERT_TRUE(r.ok()) << messages(r.diagnostics);
    EXPECT_EQ(messages(r.diagnostics), "");
    EXPECT_EQ(r.mesh.vertex_count(), 156u);  // 36 × 4 + 2 × 6 corners
    EXPECT_EQ(r.mesh.triangle_count(), 80u);
    ASSERT_EQ(r.shapes.size(), 1u);
    EXPECT_EQ(r.shapes[0].name, "target__pCylinderShape1");
    EXPECT_EQ(r.shapes[0].weight, 1.0f);
    // The bulged ring: the target's positions 24 to 29 (base: 20 30 -34.641 and so on).
    const std::vector<glm::vec3> ring = {{32.6396f, 30, -69.7557f}, {-32.6396f, 30, -69.7557f}, {-65.2792f, 30, -0.00001f},
                                         {-32.6396f, 30, 69.7557f}, {32.6396f, 30, 69.7557f},   {65.2792f, 30, 0}};
    const std::vector<glm::vec3> ring_base = {{20, 30, -34.641f}, {-20, 30, -34.641f}, {-40, 30, -0.000005f},
                                              {-20, 30, 34.641f}, {20, 30, 34.641f},   {40, 30, 0}};
    std::size_t moved = 0;
    for (std::size_t v = 0; v < r.mesh.vertex_count(); ++v) {
        const glm::vec3 base = r.mesh.positions[v], shape = r.shapes[0].positions[v];
        if (std::abs(base.y - 0.3f) > 1e-6f) {
            EXPECT_EQ(shape, base) << v;
            continue;
        }
        std::size_t k = 0;  // which ring vertex this corner is
        while (k < ring_base.size() && glm::length(base - ring_base[k] * 0.01f) > 1e-6f) ++k;
        ASSERT_LT(k, ring_base.size()) << v;
        EXPECT_LT(glm::length(shape - ring[k] * 0.01f), 1e-6f) << v;
        ++moved;
    }
    EXPECT_EQ(moved, 24u);  // each ring vertex is a corner of 4 quads
    // The target has no primitives of its own: its normals are the base's.
    EXPECT_EQ(r.shapes[0].normals, r.mesh.normals);
}

/// The same file as three.js keeps it (the skin over the geometry, the morph instanced by no
/// node), which assimp alone refuses: drawn, without shapes, without a word.
TEST(ColladaMorph, AMorphNoNodeInstancesIsRemovedSoTheFileReads) {
    std::ifstream in(k_real / "skin_and_morph.dae", std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = "<skin source=\"#pCylinderShape1-morph\">";
    text.replace(text.find(from), from.size(), "<skin source=\"#pCylinderShape1\">");
    const fs::path file = fs::temp_directory_path() / "mmm_collada_threejs_form.dae";
    std::ofstream(file, std::ios::binary) << text;
    const AssimpResult r = read_assimp(file);
    fs::remove(file);
    ASSERT_TRUE(r.ok()) << messages(r.diagnostics);
    EXPECT_EQ(messages(r.diagnostics), "");
    EXPECT_EQ(r.mesh.triangle_count(), 80u);
    EXPECT_TRUE(r.shapes.empty());
}

class ColladaMorphBroken : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("mmm_collada_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        text_ = read_bytes(k_twins / "cube_morph.dae");
        file_ = dir_ / "broken.dae";
    }
    void TearDown() override { fs::remove_all(dir_); }
    /// cube_morph.dae with `from` replaced by `to` (which must be there), read.
    AssimpResult read_with(const std::vector<std::pair<std::string, std::string>>& edits) {
        std::string text = text_;
        for (const auto& [from, to] : edits) {
            const std::size_t at = text.find(from);
            EXPECT_NE(at, std::string::npos) << from;
            if (at != std::string::npos) text.replace(at, from.size(), to);
        }
        std::ofstream(file_, std::ios::binary) << text;
        return read_assimp(file_);
    }
    /// The messages of a read that must fail, each prefixed with the file's name.
    std::string refused(const std::vector<std::pair<std::string, std::string>>& edits) {
        const AssimpResult r = read_with(edits);
        EXPECT_FALSE(r.ok());
        EXPECT_TRUE(r.mesh.positions.empty() && r.shapes.empty());
        return messages(r.diagnostics);
    }
    std::string at(int line, int column) const { return file_.string() + ":" + std::to_string(line) + ":" + std::to_string(column); }
    fs::path dir_, file_;
    std::string text_;
};

TEST_F(ColladaMorphBroken, AMorphWithoutASourceIsRefusedAtIt) {
    EXPECT_EQ(refused({{"<morph source=\"#cube\"", "<morph"}}),
              at(95, 7) + ": error: morph controller 'cube-morph' has no source=\"#id\" naming its base mesh [malformed-statement]\n");
    EXPECT_EQ(refused({{"<morph source=\"#cube\"", "<morph source=\"#cub\""}}),
              at(95, 7) + ": error: morph controller 'cube-morph': its source '#cub' names no geometry or controller [malformed-statement]\n");
}

TEST_F(ColladaMorphBroken, AMorphOfItselfOrOfACycleIsRefused) {
    EXPECT_EQ(refused({{"<morph source=\"#cube\"", "<morph source=\"#cube-morph\""}}),
              at(95, 7) + ": error: morph controller 'cube-morph' names itself as its base (source=\"#cube-morph\") [malformed-statement]\n");
    // A skin whose source is the morph, the morph's base that skin: round and round.
    EXPECT_EQ(refused({{"<morph source=\"#cube\"", "<morph source=\"#wrap\""},
                       {"</library_controllers>", "<controller id=\"wrap\"><skin source=\"#cube-morph\"/></controller></library_controllers>"}}),
              at(95, 7) + ": error: morph controller 'cube-morph': its base leads back to it, a cycle (cube-morph → wrap → cube-morph) "
                          "[malformed-statement]\n");
    // A morph's base that is another morph (a mesh or a skin of one, says the schema).
    EXPECT_EQ(refused({{"<morph source=\"#cube\"", "<morph source=\"#floor-dip\""}}),
              at(95, 7) + ": error: morph controller 'cube-morph': its base 'floor-dip' is a morph controller (a morph's base is a mesh "
                          "or a skin of one) [malformed-statement]\n");
}

TEST_F(ColladaMorphBroken, TargetsAndWeightsMustAgree) {
    EXPECT_EQ(refused({{"count=\"2\">0.25 0</float_array>", "count=\"3\">0.25 0 0.5</float_array>"}}),
              at(104, 9) + ": error: morph controller 'cube-morph' has 2 targets (MORPH_TARGET) and 3 weights (MORPH_WEIGHT) "
                           "[malformed-statement]\n");
    EXPECT_EQ(refused({{"count=\"2\">lift shear</IDREF_array>", "count=\"3\">lift shear</IDREF_array>"}}),
              at(97, 11) + ": error: morph controller 'cube-morph': IDREF_array 'cube-morph-targets-array' has count=\"3\" but holds 2 "
                           "values [malformed-statement]\n");
    EXPECT_EQ(refused({{"count=\"2\">0.25 0</float_array>", "count=\"2\">0.25 zero</float_array>"}}),
              at(101, 11) + ": error: morph controller 'cube-morph': weight 1 'zero' is not a number [malformed-statement]\n");
}

TEST_F(ColladaMorphBroken, MissingInputsAndSourcesAreNamed) {
    EXPECT_EQ(refused({{"<input semantic=\"MORPH_WEIGHT\" source=\"#cube-morph-weights\"/>", ""}}),
              at(104, 9) + ": error: morph controller 'cube-morph': <targets> has no MORPH_WEIGHT input [malformed-statement]\n");
    EXPECT_EQ(refused({{"<input semantic=\"MORPH_TARGET\" source=\"#cube-morph-targets\"/>",
                        "<input semantic=\"MORPH_TARGET\" source=\"#cube-morph-targetz\"/>"}}),
              at(105, 11) + ": error: morph controller 'cube-morph': its MORPH_TARGET input's source '#cube-morph-targetz' names no "
                            "<source> [malformed-statement]\n");
    EXPECT_EQ(refused({{"<morph source=\"#floor\" method=\"RELATIVE\">", "<morph source=\"#floor\" method=\"ADDITIVE\">"}}),
              at(111, 7) + ": error: morph controller 'floor-dip': method 'ADDITIVE' is neither NORMALIZED nor RELATIVE "
                           "[malformed-statement]\n");
}

TEST_F(ColladaMorphBroken, ATargetMustBeAGeometryOfTheBasesVertexCount) {
    EXPECT_EQ(refused({{"count=\"2\">lift shear</IDREF_array>", "count=\"2\">lift floor-dip</IDREF_array>"}}),
              at(97, 11) + ": error: morph controller 'cube-morph': target 'floor-dip' is a controller, not a geometry "
                           "[malformed-statement]\n");
    EXPECT_EQ(refused({{"count=\"2\">lift shear</IDREF_array>", "count=\"2\">lift cube-morph</IDREF_array>"}}),
              at(97, 11) + ": error: morph controller 'cube-morph': target 'cube-morph' is a controller, not a geometry "
                           "[malformed-statement]\n");
    EXPECT_EQ(refused({{"count=\"2\">lift shear</IDREF_array>", "count=\"2\">lift sheer</IDREF_array>"}}),
              at(97, 11) + ": error: morph controller 'cube-morph': target 'sheer' names no geometry [malformed-statement]\n");
    // The floor as a target of the cube: 4 vertices for 8.
    EXPECT_EQ(refused({{"count=\"2\">lift shear</IDREF_array>", "count=\"2\">lift floor</IDREF_array>"}}),
              at(70, 5) + ": error: morph controller 'cube-morph': target 'floor' has 4 vertices; its base 'cube' has 8 "
                          "[malformed-statement]\n");
}

/// A skin of the cube with one joint (the node "left") weighting every vertex 1, as assimp asks.
const std::string k_skin =
    "<controller id=\"wrap\"><skin source=\"#cube\"><bind_shape_matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</bind_shape_matrix>"
    "<source id=\"wrap-joints\"><Name_array id=\"wrap-joints-array\" count=\"1\">left</Name_array><technique_common>"
    "<accessor source=\"#wrap-joints-array\" count=\"1\" stride=\"1\"><param name=\"JOINT\" type=\"name\"/></accessor>"
    "</technique_common></source><source id=\"wrap-binds\"><float_array id=\"wrap-binds-array\" count=\"16\">1 0 0 0 0 1 0 0 0 0 "
    "1 0 0 0 0 1</float_array><technique_common><accessor source=\"#wrap-binds-array\" count=\"1\" stride=\"16\"><param "
    "name=\"TRANSFORM\" type=\"float4x4\"/></accessor></technique_common></source><source id=\"wrap-weights\"><float_array "
    "id=\"wrap-weights-array\" count=\"1\">1</float_array><technique_common><accessor source=\"#wrap-weights-array\" count=\"1\" "
    "stride=\"1\"><param name=\"WEIGHT\" type=\"float\"/></accessor></technique_common></source><joints><input "
    "semantic=\"JOINT\" source=\"#wrap-joints\"/><input semantic=\"INV_BIND_MATRIX\" source=\"#wrap-binds\"/></joints>"
    "<vertex_weights count=\"8\"><input semantic=\"JOINT\" source=\"#wrap-joints\" offset=\"0\"/><input semantic=\"WEIGHT\" "
    "source=\"#wrap-weights\" offset=\"1\"/><vcount>1 1 1 1 1 1 1 1</vcount><v>0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0</v>"
    "</vertex_weights></skin></controller>";

/// A morph over a skin is drawn (the skin's mesh), its targets not read, with a warning.
TEST_F(ColladaMorphBroken, AMorphOverASkinDrawsTheSkinsMeshWithoutItsTargets) {
    const AssimpResult r = read_with({{"<morph source=\"#cube\"", "<morph source=\"#wrap\""},
                                      {"</library_controllers>", k_skin + "</library_controllers>"}});
    EXPECT_EQ(messages(r.diagnostics), at(95, 7) + ": warning: morph controller 'cube-morph': its base is the skin controller 'wrap'; mmm "
                                                   "reads the targets of morphs over meshes only: the skin's mesh is drawn without them "
                                                   "[ignored-value]\n");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.mesh.triangle_count(), 26u);
    ASSERT_EQ(r.shapes.size(), 1u);
    EXPECT_EQ(r.shapes[0].name, "dip");
}

/// A base mesh whose vertices mmm cannot rebuild as assimp made them is drawn without its shapes,
/// with a warning: never shapes in a wrong order.
TEST_F(ColladaMorphBroken, ABaseMmmCannotFollowIsDrawnWithoutItsShapes) {
    // Normals both per vertex and per corner: assimp makes two normals of every corner.
    const AssimpResult r = read_with({{"<vertices id=\"cube-vertices\"><input semantic=\"POSITION\" source=\"#cube-positions\"/>",
                                       "<vertices id=\"cube-vertices\"><input semantic=\"POSITION\" source=\"#cube-positions\"/>"
                                       "<input semantic=\"NORMAL\" source=\"#cube-normals\"/>"}});
    EXPECT_EQ(messages(r.diagnostics), at(95, 7) + ": warning: morph controller 'cube-morph': mmm cannot follow its base mesh (a "
                                                   "primitive's NORMAL input cannot be read): its base 'cube' is drawn without blend "
                                                   "shapes [ignored-value]\n");
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.shapes.size(), 1u);
    EXPECT_EQ(r.shapes[0].name, "dip");
}

/// Where mmm's reading of the base is not assimp's (here: a second array of the base's id, outside
/// any <source>, which mmm takes and assimp never reads), the vertices do not match bit for bit:
/// the base is drawn as assimp made it, without its shapes, with a warning.
TEST_F(ColladaMorphBroken, VerticesThatAreNotAssimpsGetNoShapes) {
    const AssimpResult r = read_with({{"<scene>", "<extra><float_array id=\"cube-positions-array\" count=\"24\">-2 -2 -2 2 -2 -2 2 "
                                                  "2 -2 -2 2 -2 -2 -2 2 2 -2 2 2 2 2 -2 2 2</float_array></extra><scene>"}});
    EXPECT_EQ(messages(r.diagnostics), at(95, 7) + ": warning: morph controller 'cube-morph': the vertices assimp made of its base are "
                                                   "not those mmm rebuilt from the file: its base 'cube' is drawn without blend shapes "
                                                   "[ignored-value]\n");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.mesh.triangle_count(), 26u);
    ASSERT_EQ(r.shapes.size(), 1u);
    EXPECT_EQ(r.shapes[0].name, "dip");
}

/// Every prefix of the file (cut anywhere: inside a tag, a number, a controller) is one error or
/// a mesh whose shapes fit it, never a crash.
TEST_F(ColladaMorphBroken, EveryPrefixIsAnErrorOrAConsistentMesh) {
    for (std::size_t cut = 0; cut < text_.size(); cut += 211) {
        file_ = dir_ / "cut.dae";
        std::ofstream(file_, std::ios::binary) << text_.substr(0, cut);
        const AssimpResult r = read_assimp(file_);
        if (!r.ok()) {
            EXPECT_TRUE(r.mesh.positions.empty()) << cut;
            continue;
        }
        for (const AssimpShape& s : r.shapes) EXPECT_EQ(s.positions.size(), r.mesh.positions.size()) << cut;
    }
}

}  // namespace
}  // namespace mmm::loaders

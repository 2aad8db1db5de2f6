// format_obj: write, read back, identical arrays (same float bits), on inline and real meshes;
// lines and points (an OBJ file's and a glTF file's) read back as the same segments and points,
// and obj_write_warnings says exactly what an `l` or `p` corner cannot hold.
#include <cmath>
#include <cstring>
#include <fstream>

#include <gtest/gtest.h>

#include "mmm/core/diagnostics.hpp"
#include "mmm/loaders/gltf.hpp"
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders {
namespace {

const std::filesystem::path k_data = MMM_LOADERS_TEST_DATA;
const std::filesystem::path k_generated = k_data.parent_path().parent_path().parent_path() / "golden/assets/generated";

/// Bitwise float comparison (so -0 and 0 differ and the test really checks the bits).
template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_round_trip(const Mesh& mesh) {
    const std::string text = format_obj(mesh);
    ObjOptions options;
    options.generate_normals = false;
    const ObjResult back = parse_obj(text, "written.obj", {}, options);
    ASSERT_TRUE(back.ok()) << core::format_diagnostic(back.diagnostics.front());
    EXPECT_TRUE(same_bits(back.mesh.positions, mesh.positions));
    EXPECT_TRUE(same_bits(back.mesh.normals, mesh.normals));
    EXPECT_TRUE(same_bits(back.mesh.texcoords, mesh.texcoords));
    EXPECT_TRUE(same_bits(back.mesh.colors, mesh.colors));
    EXPECT_EQ(back.mesh.indices, mesh.indices);
    ASSERT_EQ(back.mesh.groups.size(), mesh.groups.size());
    for (std::size_t g = 0; g < mesh.groups.size(); ++g) {
        EXPECT_EQ(back.mesh.groups[g].name, mesh.groups[g].name);
        EXPECT_EQ(back.mesh.groups[g].first_triangle, mesh.groups[g].first_triangle);
        EXPECT_EQ(back.mesh.groups[g].triangle_count, mesh.groups[g].triangle_count);
    }
}

TEST(ObjWrite, HardFloatsRoundTripBitForBit) {
    Mesh mesh;
    // Values whose shortest decimal is long, tiny, huge, negative zero and subnormal.
    mesh.positions = {{0.1f, 1.0f / 3.0f, -0.0f}, {3.4028235e38f, 1.17549435e-38f, 1.4e-45f}, {-7.0f, 16777217.0f, 2.5e-7f}};
    mesh.normals = {{0, 0, 1}, {0.57735026f, 0.57735026f, 0.57735026f}, {-1, 0, 0}};
    mesh.texcoords = {{0, 0}, {1, 0}, {0.999999940f, 1.00000012f}};
    mesh.colors = {{1, 0, 0, 1}, {0, 0.5f, 0, 1}, {0.2f, 0.4f, 0.6f, 1}};
    mesh.indices = {0, 1, 2};
    mesh.triangle_material = {-1};
    mesh.groups = {Group{"default", 0, 1}};
    expect_round_trip(mesh);
    EXPECT_NE(format_obj(mesh).find("v 0.1 0.33333334 -0 1 0 0\n"), std::string::npos);
}

TEST(ObjWrite, FaceFormsFollowTheAttributes) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.indices = {0, 1, 2};
    EXPECT_NE(format_obj(mesh).find("\nf 1 2 3\n"), std::string::npos);
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    EXPECT_NE(format_obj(mesh).find("\nf 1//1 2//2 3//3\n"), std::string::npos);
    mesh.texcoords = {{0, 0}, {1, 0}, {0, 1}};
    EXPECT_NE(format_obj(mesh).find("\nf 1/1/1 2/2/2 3/3/3\n"), std::string::npos);
    EXPECT_NE(format_obj(mesh, "morph.mtl").find("mtllib morph.mtl\n"), std::string::npos);
}

TEST(ObjWrite, MaterialsAreWrittenAsUsemtl) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.indices = {0, 1, 2, 0, 2, 1, 1, 2, 0};
    mesh.materials.resize(2);
    mesh.materials[0].name = "red";
    mesh.materials[1].name = "blue";
    mesh.triangle_material = {1, 1, 0};
    EXPECT_NE(format_obj(mesh).find("usemtl blue\nf 1 2 3\nf 1 3 2\nusemtl red\nf 2 3 1\n"), std::string::npos);
}

// fuzz_obj found this: a group or material name that ends in a backslash was written as the last
// byte of its line, so reading it back continued the line and swallowed the next face.
TEST(ObjWrite, NamesEndingInABackslashDoNotContinueTheLine) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.indices = {0, 1, 2, 0, 2, 1};
    mesh.groups = {Group{"dir\\", 0, 1}, Group{"next", 1, 1}};
    mesh.materials.resize(1);
    mesh.materials[0].name = "mat\\";
    mesh.triangle_material = {0, 0};
    const std::string text = format_obj(mesh);
    EXPECT_NE(text.find("g dir\\ \nusemtl mat\\ \nf 1 2 3\n"), std::string::npos) << text;
    expect_round_trip(mesh);
}

template <typename T>
bool same_bits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// Vertex u of `a` and vertex w of `b` hold the same bits in every attribute `a` has (a missing
/// normal array in `b` counts as GL's current normal (0, 0, 1), as the renderer draws it).
::testing::AssertionResult same_vertex(const Mesh& a, std::uint32_t u, const Mesh& b, std::uint32_t w) {
    if (!same_bits(a.positions[u], b.positions[w])) return ::testing::AssertionFailure() << "position of vertex " << u;
    const glm::vec3 normal_b = b.normals.empty() ? glm::vec3(0.0f, 0.0f, 1.0f) : b.normals[w];
    if (!a.normals.empty() && !same_bits(a.normals[u], normal_b)) return ::testing::AssertionFailure() << "normal of vertex " << u;
    if (!a.texcoords.empty() && !same_bits(a.texcoords[u], b.texcoords[w]))
        return ::testing::AssertionFailure() << "texcoord of vertex " << u;
    if (!a.colors.empty() && !same_bits(a.colors[u], b.colors[w])) return ::testing::AssertionFailure() << "colour of vertex " << u;
    return ::testing::AssertionSuccess();
}

/// Every triangle, segment and point of `a` is the one of `b` at the same place, corner by
/// corner, with its material, and the kinds come in the same order.
void expect_same_primitives(const Mesh& a, const Mesh& b) {
    ASSERT_EQ(a.indices.size(), b.indices.size());
    ASSERT_EQ(a.line_indices.size(), b.line_indices.size());
    ASSERT_EQ(a.point_indices.size(), b.point_indices.size());
    for (std::size_t k = 0; k < a.indices.size(); ++k) EXPECT_TRUE(same_vertex(a, a.indices[k], b, b.indices[k])) << "corner " << k;
    for (std::size_t k = 0; k < a.line_indices.size(); ++k)
        EXPECT_TRUE(same_vertex(a, a.line_indices[k], b, b.line_indices[k])) << "segment corner " << k;
    for (std::size_t k = 0; k < a.point_indices.size(); ++k)
        EXPECT_TRUE(same_vertex(a, a.point_indices[k], b, b.point_indices[k])) << "point " << k;
    EXPECT_EQ(a.triangle_material, b.triangle_material);
    EXPECT_EQ(a.line_material, b.line_material);
    EXPECT_EQ(a.point_material, b.point_material);
    EXPECT_EQ(a.primitive_order, b.primitive_order);
}

ObjResult read_back(const Mesh& mesh) {
    ObjOptions options;
    options.generate_normals = false;
    ObjResult back = parse_obj(format_obj(mesh), "written.obj", {}, options);
    EXPECT_TRUE(back.ok()) << core::format_diagnostic(back.diagnostics.front());
    return back;
}

// The wire cube golden's OBJ: faces with vn, edges as `l` chains and single segments, `p`
// points, all without vn (so lit with (0, 0, 1)): nothing is lost, and even the vertex arrays
// come back as they were.
TEST(ObjWrite, TheWireCubesLinesAndPointsReadBackIdentical) {
    const ObjResult r = read_obj(k_generated / "wire_cube.obj");
    ASSERT_TRUE(r.ok());
    const Mesh& mesh = r.mesh;
    ASSERT_EQ(mesh.line_count(), 12u);
    ASSERT_EQ(mesh.point_count(), 26u);
    EXPECT_TRUE(obj_write_warnings(mesh, "out.obj").empty());
    const std::string text = format_obj(mesh);
    // The file's chain round the top face and on down an edge is one statement again; the
    // other edges start elsewhere, each a statement; the points fill two.
    EXPECT_NE(text.find("\nl 25 26 27 28 25 29\nl 26 30\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\np 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48\np 49 "), std::string::npos) << text;
    const ObjResult back = read_back(mesh);
    expect_same_primitives(mesh, back.mesh);
    EXPECT_TRUE(same_bits(back.mesh.positions, mesh.positions));
    EXPECT_TRUE(same_bits(back.mesh.normals, mesh.normals));
    EXPECT_TRUE(same_bits(back.mesh.colors, mesh.colors));
    EXPECT_EQ(back.mesh.line_indices, mesh.line_indices);
    EXPECT_EQ(back.mesh.point_indices, mesh.point_indices);
}

/// The primitives of every mesh the nodes of `model`'s scene 0 draw, one mesh, in file order
/// (each primitive's vertices after the last one's), as a renderer concatenates them.
Mesh concatenated_primitives(const GltfModel& model) {
    Mesh all;
    const GltfPose pose = rest_pose(model);
    for (const GltfDrawItem& item : draw_list(model, pose, 0)) {
        for (const GltfPrimitive& primitive : model.meshes[static_cast<std::size_t>(item.mesh)].primitives) {
            const Mesh& m = primitive.mesh;
            const auto base = static_cast<std::uint32_t>(all.positions.size());
            all.positions.insert(all.positions.end(), m.positions.begin(), m.positions.end());
            const auto append = [base](std::vector<std::uint32_t>& to, const std::vector<std::uint32_t>& from) {
                for (const std::uint32_t i : from) to.push_back(base + i);
            };
            append(all.indices, m.indices);
            all.triangle_material.resize(all.triangle_count(), primitive.material);
            add_primitive_run(all, PrimitiveKind::triangles, static_cast<std::uint32_t>(m.triangle_count()));
            append(all.line_indices, m.line_indices);
            all.line_material.resize(all.line_count(), primitive.material);
            add_primitive_run(all, PrimitiveKind::lines, static_cast<std::uint32_t>(m.line_count()));
            append(all.point_indices, m.point_indices);
            all.point_material.resize(all.point_count(), primitive.material);
            add_primitive_run(all, PrimitiveKind::points, static_cast<std::uint32_t>(m.point_count()));
        }
    }
    return all;
}

// The lines golden's glTF: a triangle, a LINE_LOOP, a LINE_STRIP and POINTS, four materials.
// Written as OBJ and read back: the same segments (the loop closed) and points, in the same
// order and materials.
TEST(ObjWrite, AGltfsLoopStripAndPointsReadBackAsTheSameSegmentsAndPoints) {
    const GltfResult r = read_gltf(k_generated / "lines_points.gltf");
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    Mesh mesh = concatenated_primitives(r.model);
    ASSERT_EQ(mesh.triangle_count(), 1u);
    ASSERT_EQ(mesh.point_count(), 16u);
    const std::size_t loop_segments = 6, strip_segments = mesh.line_count() - loop_segments;
    ASSERT_GT(strip_segments, 1u);
    EXPECT_EQ(mesh.line_indices[2 * loop_segments - 1], mesh.line_indices[0]);  // the loop comes back to its start
    for (std::size_t m = 0; m < r.model.materials.size(); ++m) {
        mesh.materials.emplace_back();
        mesh.materials.back().name = "material" + std::to_string(m);
    }
    EXPECT_TRUE(obj_write_warnings(mesh, "out.obj").empty());
    const std::string text = format_obj(mesh, "out.mtl");
    // The loop is one chain, back to its first vertex (4: after the triangle's three).
    EXPECT_NE(text.find("usemtl material0\nl 4 5 6 7 8 9 4\nusemtl material1\nl 10 "), std::string::npos) << text;
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mmm_obj_write_gltf_lines";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "out.obj", std::ios::binary) << text;
    std::ofstream(dir / "out.mtl", std::ios::binary) << "newmtl material0\nnewmtl material1\nnewmtl material2\nnewmtl material3\n";
    ObjOptions options;
    options.generate_normals = false;
    const ObjResult back = read_obj(dir / "out.obj", options);
    std::filesystem::remove_all(dir);
    ASSERT_TRUE(back.ok()) << core::format_diagnostic(back.diagnostics.front());
    EXPECT_TRUE(back.diagnostics.empty());
    ASSERT_EQ(back.mesh.materials.size(), 4u);
    expect_same_primitives(mesh, back.mesh);
    EXPECT_EQ(back.mesh.line_indices, mesh.line_indices);
    EXPECT_EQ(back.mesh.point_indices, mesh.point_indices);
}

/// A triangle and a segment sharing its first two vertices, and two points on the third and a
/// fourth vertex, with normals and texcoords everywhere.
Mesh lit_textured_wire() {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, 0}};
    mesh.normals = {{0, 0, 1}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}};
    mesh.texcoords = {{0, 0}, {1, 0}, {0, 1}, {-0.0f, 0}};
    mesh.indices = {0, 1, 2};
    mesh.triangle_material = {-1};
    mesh.line_indices = {0, 1};
    mesh.line_material = {-1};
    mesh.point_indices = {2, 3};
    mesh.point_material = {-1, -1};
    add_primitive_run(mesh, PrimitiveKind::lines, 1);
    add_primitive_run(mesh, PrimitiveKind::points, 2);
    return mesh;
}

// What an `l` or `p` corner cannot hold is said once per kind, counting only the vertices it
// changes: vertex 1's normal (0, 1, 0) (vertex 0's is (0, 0, 1) already), vertex 2's texcoord
// (0, 1) and vertex 3's -0 (not the bits of the (0, 0) it reads back as).
TEST(ObjWrite, WhatLinesAndPointsCannotHoldIsWarnedOnce) {
    const Mesh mesh = lit_textured_wire();
    const std::vector<core::Diagnostic> warnings = obj_write_warnings(mesh, "out.obj");
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(core::format_diagnostic(warnings[0]),
              "out.obj: warning: the normals of 1 vertex of lines and points are not written: OBJ's 'l' and 'p' have no "
              "normal slot, so they read back as GL's current normal (0, 0, 1) [ignored-value]");
    EXPECT_EQ(core::format_diagnostic(warnings[1]),
              "out.obj: warning: the texture coordinates of 2 vertices of points are not written: OBJ's 'p' has no texture "
              "slot, so they read back as (0, 0) [ignored-value]");
    const std::string text = format_obj(mesh);
    EXPECT_NE(text.find("\nf 1/1/1 2/2/2 3/3/3\nl 1/1 2/2\np 3 4\n"), std::string::npos) << text;
    // Read back: the triangle as it was; the segment's and points' corners are vertices of
    // their own with the values the warnings name.
    const ObjResult back = read_back(mesh);
    const Mesh& b = back.mesh;
    ASSERT_EQ(b.vertex_count(), 7u);
    EXPECT_EQ(b.indices, mesh.indices);
    EXPECT_EQ(b.line_indices, (std::vector<std::uint32_t>{3, 4}));
    EXPECT_EQ(b.point_indices, (std::vector<std::uint32_t>{5, 6}));
    EXPECT_EQ(b.normals[4], glm::vec3(0, 0, 1));
    EXPECT_TRUE(same_bits(b.texcoords[4], mesh.texcoords[1]));
    EXPECT_TRUE(same_bits(b.texcoords[5], glm::vec2(0.0f)));
    for (std::uint32_t u = 3; u < 7; ++u) EXPECT_EQ(b.positions[u], mesh.positions[u == 3 ? 0 : u == 4 ? 1 : u - 3]);
    // Without those values there is nothing to say, and the round trip is exact.
    Mesh plain = mesh;
    plain.normals[1] = {0, 0, 1};
    plain.texcoords[2] = plain.texcoords[3] = {0, 0};
    EXPECT_TRUE(obj_write_warnings(plain, "out.obj").empty());
    expect_same_primitives(plain, read_back(plain).mesh);
}

// Long chains and runs of points continue in the next statement, which reads back the same;
// a change of material starts a new one.
TEST(ObjWrite, LongChainsAndMaterialChangesSplitStatements) {
    Mesh mesh;
    for (int i = 0; i < 40; ++i) mesh.positions.push_back({float(i), 0, 0});
    for (std::uint32_t i = 0; i + 1 < 40; ++i) mesh.line_indices.insert(mesh.line_indices.end(), {i, i + 1});
    mesh.line_material.assign(39, 0);
    for (std::size_t s = 30; s < 39; ++s) mesh.line_material[s] = 1;
    for (std::uint32_t i = 0; i < 40; ++i) mesh.point_indices.push_back(i);
    mesh.point_material.assign(40, 1);
    mesh.materials.resize(2);
    mesh.materials[0].name = "a";
    mesh.materials[1].name = "b";
    const std::string text = format_obj(mesh);
    EXPECT_NE(text.find("usemtl a\nl 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16\nl 16 17 "), std::string::npos) << text;
    EXPECT_NE(text.find(" 31\nusemtl b\nl 31 32 "), std::string::npos) << text;
    EXPECT_NE(text.find("\np 33 34 35 36 37 38 39 40\n"), std::string::npos) << text;
    const ObjResult back = read_back(mesh);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.mesh.line_indices, mesh.line_indices);  // (the materials: no MTL is read here)
    EXPECT_EQ(back.mesh.point_indices, mesh.point_indices);
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, RealMeshReadsBackIdentical) {
    const ObjResult r = read_obj(k_data / GetParam());
    ASSERT_TRUE(r.ok());
    expect_round_trip(r.mesh);
}

INSTANTIATE_TEST_SUITE_P(Files, RoundTrip,
                         ::testing::Values("assimp-obj/spider.obj", "spot/spot_quadrangulated.obj", "smpl/human_man.obj",
                                           "assimp-obj/cube_with_vertexcolors.obj",
                                           "khronos/AnimatedMorphCube/AnimatedMorphCube_suv_base.obj",
                                           "tinyobjloader/models/issue-161-inconsistent-f.obj"));

}  // namespace
}  // namespace mmm::loaders

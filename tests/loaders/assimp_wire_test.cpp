// The reply of mmm-assimp-read (assimp_wire.hpp), read back from bytes: a scene round-trips
// exactly, and every way the bytes can be wrong (cut short, a count over the bounds, an index
// past the vertices, a bad magic, version, flag or text, bytes after the end) is refused with a
// reason that names the field, never a crash.
#include <gtest/gtest.h>

#include <cstring>
#include <string_view>
#include <string>
#include <vector>

#include "assimp_wire.hpp"

namespace mmm::assimp_wire {
namespace {

/// A two-triangle scene with every array, one material and one shape: its data and the view.
struct Sample {
    std::vector<float> positions{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    std::vector<float> texcoords{0, 0, 1, 0, 1, 1, 0, 1};
    std::vector<float> colors = std::vector<float>(16, 0.5f);
    std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
    std::vector<std::int32_t> materials_of_triangles{0, 0};
    std::vector<float> shape_positions{0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    mmm_assimp_material material{{0.2f, 0.2f, 0.2f}, {0.8f, 0.1f, 0.1f}, {0, 0, 0}, {0, 0, 0}, 32.0f, 1.0f, "red", "red.png"};
    mmm_assimp_shape shape{"raise", 0.25f, nullptr, nullptr};
    mmm_assimp_scene scene{};

    Sample() {
        shape.positions = shape_positions.data();
        scene.error = "";
        scene.importer = "Test Importer";
        scene.vertex_count = 4;
        scene.positions = positions.data();
        scene.normals = normals.data();
        scene.texcoords = texcoords.data();
        scene.colors = colors.data();
        scene.triangle_count = 2;
        scene.indices = indices.data();
        scene.triangle_material = materials_of_triangles.data();
        scene.material_count = 1;
        scene.materials = &material;
        scene.mesh_count = 1;
        scene.shape_count = 1;
        scene.shapes = &shape;
    }
    std::string bytes() const {
        StringSink sink;
        EXPECT_TRUE(write_opening(sink, "Test Importer"));
        EXPECT_TRUE(write_scene(sink, scene));
        return sink.bytes;
    }
};

constexpr Bounds k_bounds{100, 100, 10};
constexpr std::string_view k_importer = "Test Importer";

ReadResult read_all(const std::string& bytes, Reply& reply, const Bounds& bounds = k_bounds) {
    StringSource source(bytes);
    ReadResult r = read_opening(source, reply);
    return r.ok() ? read_scene(source, bounds, reply) : r;
}

/// The byte offset of the scene's first field (after "mmmA", the version and the importer text).
constexpr std::size_t k_scene_at = 4 + 4 + 8 + k_importer.size();

void put_u64(std::string& bytes, std::size_t at, std::uint64_t value) { std::memcpy(bytes.data() + at, &value, sizeof value); }

TEST(AssimpWire, ASceneComesBackFieldForField) {
    const Sample sample;
    Reply reply;
    const ReadResult r = read_all(sample.bytes(), reply);
    ASSERT_TRUE(r.ok()) << r.why;
    const mmm_assimp_scene& s = reply.scene;
    EXPECT_EQ(reply.importer, "Test Importer");
    EXPECT_STREQ(s.importer, "Test Importer");
    EXPECT_EQ(s.vertex_count, 4u);
    EXPECT_EQ(std::vector<float>(s.positions, s.positions + 12), sample.positions);
    EXPECT_EQ(std::vector<float>(s.normals, s.normals + 12), sample.normals);
    EXPECT_EQ(std::vector<float>(s.texcoords, s.texcoords + 8), sample.texcoords);
    EXPECT_EQ(std::vector<float>(s.colors, s.colors + 16), sample.colors);
    EXPECT_EQ(std::vector<std::uint32_t>(s.indices, s.indices + 6), sample.indices);
    ASSERT_EQ(s.material_count, 1u);
    EXPECT_STREQ(s.materials[0].name, "red");
    EXPECT_STREQ(s.materials[0].diffuse_texture, "red.png");
    EXPECT_EQ(s.materials[0].diffuse[0], 0.8f);
    EXPECT_EQ(s.materials[0].shininess, 32.0f);
    ASSERT_EQ(s.shape_count, 1u);
    EXPECT_STREQ(s.shapes[0].name, "raise");
    EXPECT_EQ(s.shapes[0].weight, 0.25f);
    EXPECT_EQ(std::vector<float>(s.shapes[0].positions, s.shapes[0].positions + 12), sample.shape_positions);
    EXPECT_EQ(s.shapes[0].normals, nullptr);  // absent stays absent
    // Written again, the same bytes.
    StringSink again;
    ASSERT_TRUE(write_opening(again, reply.importer.c_str()) && write_scene(again, s));
    EXPECT_EQ(again.bytes, sample.bytes());
}

TEST(AssimpWire, EveryCutIsTruncatedAndNamesTheField) {
    const std::string bytes = Sample().bytes();
    for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
        Reply reply;
        const ReadResult r = read_all(bytes.substr(0, cut), reply);
        ASSERT_EQ(r.status, ReadStatus::truncated) << cut;
        EXPECT_TRUE(r.why.starts_with("it ends inside ")) << r.why;
    }
    Reply reply;
    EXPECT_EQ(read_all(bytes.substr(0, k_scene_at + 3), reply).why, "it ends inside status");
    Reply reply2;
    EXPECT_EQ(read_all(bytes.substr(0, bytes.size() - 1), reply2).why, "it ends inside the end mark");
}

TEST(AssimpWire, CountsOverTheBoundsAreRefusedBeforeAnythingIsAllocated) {
    std::string bytes = Sample().bytes();
    // status (8), error text (8 + 0), importer text (8 + 13), then the vertex count.
    const std::size_t vertex_count_at = k_scene_at + 8 + 8 + 8 + k_importer.size();
    put_u64(bytes, vertex_count_at, std::uint64_t{1} << 62);
    Reply reply;
    const ReadResult r = read_all(bytes, reply);
    EXPECT_EQ(r.status, ReadStatus::over_limit);
    EXPECT_EQ(r.why, "vertex count is 4611686018427387904, above the bound of 100");
    EXPECT_TRUE(reply.float_arrays.empty());
    // Shapes × vertices are held to the vertex bound: 26 shapes of 4 vertices exceed 100.
    std::string shapes = Sample().bytes();
    put_u64(shapes, vertex_count_at + 3 * 8, 26);
    Reply reply2;
    EXPECT_EQ(read_all(shapes, reply2).why, "shape count is 26, above the bound of 25");
}

TEST(AssimpWire, AClaimedArrayCostsOnlyTheBytesThatCame) {
    // A reply claiming the bound's vertices but ending at once takes at most the first step.
    std::string bytes = Sample().bytes();
    const std::size_t vertex_count_at = k_scene_at + 8 + 8 + 8 + k_importer.size();
    put_u64(bytes, vertex_count_at, 1u << 24);
    Reply reply;
    const ReadResult r = read_all(bytes.substr(0, vertex_count_at + 8 * 7 + 1 + 64), reply, Bounds{1u << 24, 100, 10});
    EXPECT_EQ(r.status, ReadStatus::truncated);
    EXPECT_EQ(r.why, "it ends inside positions");
    ASSERT_EQ(reply.float_arrays.size(), 1u);
    EXPECT_LE(reply.float_arrays[0].size(), (std::size_t{1} << 20) / sizeof(float));
}

TEST(AssimpWire, WhatNoWriterWritesIsMalformed) {
    const std::string good = Sample().bytes();
    const auto refusal = [](std::string bytes) {
        Reply reply;
        const ReadResult r = read_all(bytes, reply);
        EXPECT_EQ(r.status, ReadStatus::malformed) << r.why;
        return r.why;
    };
    std::string magic = good;
    magic[0] = 'x';
    EXPECT_EQ(refusal(magic), "it does not open with mmmA (not a reply of mmm's assimp reader)");
    std::string version = good;
    const std::uint32_t nine = 9;
    std::memcpy(version.data() + 4, &nine, sizeof nine);
    EXPECT_EQ(refusal(version), "wire version 9, this mmm reads 2");
    std::string status = good;
    put_u64(status, k_scene_at, 7);
    EXPECT_EQ(refusal(status), "status is 7");
    std::string text = good;
    put_u64(text, k_scene_at + 8, std::uint64_t{1} << 40);
    EXPECT_EQ(refusal(text), "error is 1099511627776 bytes, more than 65536");
    std::string nul = good;
    nul[4 + 4 + 8 + 2] = '\0';  // inside the opening's importer name: a C string cannot hold it
    EXPECT_EQ(refusal(nul), "importer holds a NUL byte");
    EXPECT_EQ(refusal(good + "x"), "bytes follow the end of the scene");
    std::string end = good;
    end.back() = '!';
    EXPECT_EQ(refusal(end), "the scene does not end with end.");
}

TEST(AssimpWire, IndicesAndMaterialsMustLieWithinTheScene) {
    Sample past_vertices;
    past_vertices.indices[4] = 4;
    Reply reply;
    EXPECT_EQ(read_all(past_vertices.bytes(), reply).why, "index 4 is 4, past the 4 vertices");
    Sample past_materials;
    past_materials.materials_of_triangles[1] = 1;
    Reply reply2;
    EXPECT_EQ(read_all(past_materials.bytes(), reply2).why, "triangle 1 has material 1 of 1");
}

TEST(AssimpWire, APresenceByteOtherThanZeroOrOneIsMalformed) {
    std::string bytes = Sample().bytes();
    // The positions' presence byte follows the three texts, five counts and three integers.
    const std::size_t positions_at = k_scene_at + 8 + 8 + 8 + k_importer.size() + 8 * 8;
    ASSERT_EQ(bytes[positions_at], 1);
    bytes[positions_at] = 2;
    Reply reply;
    EXPECT_EQ(read_all(bytes, reply).why, "positions: presence byte 2");
    bytes[positions_at] = 0;  // positions are required
    Reply reply2;
    EXPECT_EQ(read_all(bytes, reply2).why, "positions: presence byte 0");
}

TEST(AssimpWire, ASceneMissingARequiredArrayIsNotWritten) {
    Sample sample;
    sample.scene.indices = nullptr;
    StringSink sink;
    EXPECT_FALSE(write_scene(sink, sample.scene));
}

}  // namespace
}  // namespace mmm::assimp_wire

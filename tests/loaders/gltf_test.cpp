// The glTF reader: the Khronos morph samples (exact counts, SimpleMorph's numbers, the converted
// OBJ twins), animation sampling, the accessor encodings (sparse, normalized, quantized) from
// small files written here, and hostile files, each with its exact error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "mmm/loaders/gltf.hpp"

namespace mmm::loaders {
namespace {

const std::filesystem::path k_data = std::filesystem::path(MMM_LOADERS_TEST_DATA) / ".." / "gltf";

std::filesystem::path sample(const std::string& name) { return k_data / name / "glTF" / (name + ".gltf"); }

/// The `v` lines of an OBJ file in file order (the converter wrote one per glTF vertex, in the
/// glTF's order; read_obj would renumber them by first use in the faces).
std::vector<glm::vec3> obj_v_lines(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::vector<glm::vec3> out;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("v ", 0) != 0) continue;
        std::istringstream fields(line.substr(2));
        std::string x, y, z;
        fields >> x >> y >> z;
        out.push_back({std::strtof(x.c_str(), nullptr), std::strtof(y.c_str(), nullptr), std::strtof(z.c_str(), nullptr)});
    }
    return out;
}

bool same_bits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Every primitive of the first mesh morphed with target `k` at weight 1 (k < 0: the base),
/// placed by its node's world matrix, concatenated in primitive order.
std::vector<glm::vec3> placed_positions(const GltfModel& model, int k) {
    const GltfPose pose = rest_pose(model);
    std::vector<glm::vec3> out;
    for (const GltfDrawItem& item : draw_list(model, pose, model.default_scene)) {
        std::vector<float> weights(model.meshes[static_cast<std::size_t>(item.mesh)].target_count(), 0.0f);
        if (k >= 0) weights[static_cast<std::size_t>(k)] = 1.0f;
        for (const GltfPrimitive& p : model.meshes[static_cast<std::size_t>(item.mesh)].primitives) {
            const Mesh placed = transform_mesh(morph_primitive(p, weights), item.world);
            out.insert(out.end(), placed.positions.begin(), placed.positions.end());
        }
    }
    return out;
}

struct Counts {
    std::string name;
    std::size_t meshes, nodes, animations, materials, images;
    std::vector<std::array<std::size_t, 2>> primitives;  // vertices, triangles
    std::size_t targets;
};

TEST(GltfSamples, EveryKhronosSampleGivesItsExactCounts) {
    const std::vector<Counts> expected = {
        {"AnimatedMorphCube", 1, 1, 1, 1, 0, {{24, 12}}, 2},
        {"AnimatedMorphSphere", 1, 1, 1, 1, 0, {{1876, 960}}, 2},
        {"MorphPrimitivesTest", 1, 2, 0, 2, 1, {{21, 24}, {9, 8}}, 1},
        {"MorphStressTest", 1, 1, 3, 2, 3, {{24, 12}, {1504, 2400}}, 8},
        {"SimpleMorph", 1, 1, 1, 0, 0, {{3, 1}}, 2},
    };
    for (const Counts& c : expected) {
        SCOPED_TRACE(c.name);
        const GltfResult r = read_gltf(sample(c.name));
        ASSERT_TRUE(r.ok());
        const GltfModel& m = r.model;
        EXPECT_EQ(m.meshes.size(), c.meshes);
        EXPECT_EQ(m.nodes.size(), c.nodes);
        EXPECT_EQ(m.animations.size(), c.animations);
        EXPECT_EQ(m.materials.size(), c.materials);
        EXPECT_EQ(m.images.size(), c.images);
        EXPECT_EQ(m.default_scene, 0);
        ASSERT_EQ(m.meshes[0].primitives.size(), c.primitives.size());
        EXPECT_EQ(m.meshes[0].target_count(), c.targets);
        for (std::size_t i = 0; i < c.primitives.size(); ++i) {
            const GltfPrimitive& p = m.meshes[0].primitives[i];
            EXPECT_EQ(p.mesh.vertex_count(), c.primitives[i][0]);
            EXPECT_EQ(p.mesh.triangle_count(), c.primitives[i][1]);
            EXPECT_EQ(p.targets.size(), c.targets);
        }
    }
}

TEST(GltfSamples, TangentDeltasAreIgnoredWithAWarningPerTarget) {
    const GltfResult r = read_gltf(sample("AnimatedMorphCube"));
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.diagnostics.size(), 2u);
    EXPECT_EQ(core::format_diagnostic(r.diagnostics[1]),
              sample("AnimatedMorphCube").string() +
                  ":230:15: warning: meshes[0].primitives[0].targets[1].TANGENT: ignored (only POSITION and NORMAL deltas "
                  "are read) [unsupported-statement]");
}

TEST(GltfSamples, MorphStressTestNamesItsTargetsAndAnimations) {
    const GltfResult r = read_gltf(sample("MorphStressTest"));
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.model.meshes[0].target_names,
              (std::vector<std::string>{"Key 1", "Key 2", "Key 3", "Key 4", "Key 5", "Key 6", "Key 7", "Key 8"}));
    ASSERT_EQ(r.model.animations.size(), 3u);
    EXPECT_EQ(r.model.animations[0].name, "Individuals");
    EXPECT_EQ(r.model.animations[1].name, "TheWave");
    EXPECT_EQ(r.model.animations[2].name, "Pulse");
    EXPECT_EQ(r.model.images[1].path, (k_data / "MorphStressTest/glTF/TinyGrid.png").lexically_normal().string());
    EXPECT_TRUE(r.model.images[1].bytes.empty());
}

TEST(GltfSamples, SimpleMorphPositionsDeltasWeightsAndKeysExactly) {
    const GltfResult r = read_gltf(sample("SimpleMorph"));
    ASSERT_TRUE(r.ok());
    const GltfMesh& mesh = r.model.meshes[0];
    const GltfPrimitive& p = mesh.primitives[0];
    EXPECT_EQ(p.mesh.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0.5f, 0.5f, 0}}));
    EXPECT_EQ(p.mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(p.targets[0].position_deltas, (std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0}, {-1, 1, 0}}));
    EXPECT_EQ(p.targets[1].position_deltas, (std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0}, {1, 1, 0}}));
    EXPECT_TRUE(p.targets[0].normal_deltas.empty());
    EXPECT_EQ(mesh.weights, (std::vector<float>{0.5f, 0.5f}));
    // The default weights 0.5, 0.5: the third vertex moves by 0.5·(−1, 1) + 0.5·(1, 1) = (0, 1).
    EXPECT_EQ(morph_primitive(p, mesh.weights).positions[2], glm::vec3(0.5f, 1.5f, 0.0f));
    const GltfSampler& s = r.model.animations[0].samplers[0];
    EXPECT_EQ(s.times, (std::vector<float>{0, 1, 2, 3, 4}));
    EXPECT_EQ(s.values, (std::vector<float>{0, 0, 0, 1, 1, 1, 1, 0, 0, 0}));
    EXPECT_EQ(r.model.animations[0].end, 4.0f);
}

// The converter (see tests/data/gltf/README.md) applied the node transform in double precision
// from the JSON's decimal TRS; mmm keeps TRS as float and composes in float (glm), as the
// renderer will. Where the transform is the identity the twins are bit-identical; where it is not
// (AnimatedMorph*: scale 100 and a 90° rotation) they differ by at most 4.8e-7 (measured).
void expect_twin(const std::string& model, int target, const std::string& obj, bool bit_identical) {
    SCOPED_TRACE(obj);
    const GltfResult r = read_gltf(sample(model));
    ASSERT_TRUE(r.ok());
    const std::vector<glm::vec3> ours = placed_positions(r.model, target);
    const std::vector<glm::vec3> twin = obj_v_lines(k_data / model / "obj" / obj);
    ASSERT_EQ(ours.size(), twin.size());
    std::size_t differing = 0;
    float worst = 0.0f;
    for (std::size_t i = 0; i < ours.size(); ++i) {
        differing += same_bits(ours[i], twin[i]) ? 0 : 1;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(ours[i][c] - twin[i][c]));
    }
    if (bit_identical) {
        EXPECT_EQ(differing, 0u);
    }
    EXPECT_LE(worst, 1e-6f);
}

TEST(GltfSamples, IdentityPlacedTwinsAreBitIdentical) {
    expect_twin("SimpleMorph", -1, "SimpleMorph_base.obj", true);
    expect_twin("SimpleMorph", 0, "SimpleMorph_target0.obj", true);
    expect_twin("SimpleMorph", 1, "SimpleMorph_target1.obj", true);
    expect_twin("MorphPrimitivesTest", -1, "MorphPrimitivesTest_base.obj", true);
    expect_twin("MorphPrimitivesTest", 0, "MorphPrimitivesTest_target0.obj", true);
    expect_twin("MorphStressTest", -1, "MorphStressTest_base.obj", true);
    expect_twin("MorphStressTest", 0, "MorphStressTest_target0_Key_1.obj", true);
    expect_twin("MorphStressTest", 7, "MorphStressTest_target7_Key_8.obj", true);
}

TEST(GltfSamples, RotatedAndScaledTwinsAgreeWithin5e7) {
    for (const char* m : {"AnimatedMorphCube", "AnimatedMorphSphere"}) {
        expect_twin(m, -1, std::string(m) + "_base.obj", false);
        expect_twin(m, 0, std::string(m) + "_target0.obj", false);
        expect_twin(m, 1, std::string(m) + "_target1.obj", false);
    }
}

TEST(GltfAnimation, SamplingAtEveryKeyTimeGivesTheKeyExactly) {
    for (const char* m : {"AnimatedMorphCube", "AnimatedMorphSphere", "MorphStressTest", "SimpleMorph"}) {
        SCOPED_TRACE(m);
        const GltfResult r = read_gltf(sample(m));
        ASSERT_TRUE(r.ok());
        for (const GltfAnimation& a : r.model.animations) {
            const GltfChannel& c = a.channels[0];
            const GltfSampler& s = a.samplers[static_cast<std::size_t>(c.sampler)];
            for (std::size_t k = 0; k < s.times.size(); ++k) {
                GltfPose pose = rest_pose(r.model);
                sample_animation(r.model, a, s.times[k], pose);
                const std::vector<float> key(s.values.begin() + static_cast<std::ptrdiff_t>(k * s.components),
                                             s.values.begin() + static_cast<std::ptrdiff_t>((k + 1) * s.components));
                ASSERT_EQ(pose.weights[static_cast<std::size_t>(c.node)], key) << "key " << k;
            }
        }
    }
}

TEST(GltfAnimation, LinearWeightsBetweenKeysAndClampingOutside) {
    const GltfResult r = read_gltf(sample("SimpleMorph"));
    ASSERT_TRUE(r.ok());
    GltfPose pose = rest_pose(r.model);
    sample_animation(r.model, r.model.animations[0], 0.25f, pose);  // keys (0,0) at 0 and (0,1) at 1
    EXPECT_EQ(pose.weights[0], (std::vector<float>{0.0f, 0.25f}));
    sample_animation(r.model, r.model.animations[0], 9.0f, pose);
    EXPECT_EQ(pose.weights[0], (std::vector<float>{0.0f, 0.0f}));
    sample_animation(r.model, r.model.animations[0], -1.0f, pose);
    EXPECT_EQ(pose.weights[0], (std::vector<float>{0.0f, 0.0f}));
}

// ---- Small files written here ----

std::string base64(const std::string& bytes) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t v = 0;
        for (std::size_t j = 0; j < 3; ++j) v = v << 8 | (j < n ? static_cast<unsigned char>(bytes[i + j]) : 0u);
        for (std::size_t j = 0; j < 4; ++j) out += j <= n ? k[(v >> (18 - 6 * j)) & 63] : '=';
    }
    return out;
}

template <class T>
void put(std::string& bin, std::initializer_list<T> values) {
    for (const T v : values) bin.append(reinterpret_cast<const char*>(&v), sizeof v);
}

std::string data_uri(const std::string& bin) { return "data:application/octet-stream;base64," + base64(bin); }

GltfResult parse(const std::string& json) { return parse_gltf(json, "t.gltf", {}); }

/// The one error of a failed parse, formatted.
std::string only_error(const std::string& json) {
    const GltfResult r = parse(json);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.model.meshes.empty() && r.model.nodes.empty());
    std::string out;
    for (const core::Diagnostic& d : r.diagnostics)
        if (d.severity == core::Severity::error) out += core::format_diagnostic(d);
    return out;
}

/// A triangle file around one buffer: `accessors` and `extra` are spliced into the JSON.
std::string triangle_file(const std::string& bin, const std::string& views, const std::string& accessors,
                          const std::string& attributes, const std::string& extra = "") {
    return R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" + std::to_string(bin.size()) + R"(,"uri":")" +
           data_uri(bin) + R"("}],"bufferViews":)" + views + R"(,"accessors":)" + accessors +
           R"(,"meshes":[{"primitives":[{"attributes":)" + attributes + R"(}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}])" +
           extra + "}";
}

TEST(GltfAccessors, QuantizedNormalizedAndSparseDecodeAsTheSpecSays) {
    std::string bin;
    put<std::uint16_t>(bin, {0, 0, 0, 9, 2, 0, 0, 9, 0, 65535, 0, 9});  // POSITION u16 (KHR_mesh_quantization), padded to 8 B
    put<std::int8_t>(bin, {0, 0, 127, 0, -128, 0, -127, 0, 64, 0, 0, 0});  // NORMAL i8 normalized, 3 × 4 B (padded)
    put<std::uint8_t>(bin, {0, 255, 51, 102, 255, 0, 0, 0});        // TEXCOORD_0 u8 normalized, 6 B + 2 pad
    put<std::uint8_t>(bin, {2, 0, 0, 0});                           // sparse index of the target
    put<float>(bin, {0.25f, -0.5f, 1.0f});                          // sparse value
    const std::string views = R"([{"buffer":0,"byteLength":24,"byteStride":8},
        {"buffer":0,"byteOffset":24,"byteLength":12,"byteStride":4},{"buffer":0,"byteOffset":36,"byteLength":6},
        {"buffer":0,"byteOffset":44,"byteLength":1},{"buffer":0,"byteOffset":48,"byteLength":12}])";
    const std::string accessors = R"([{"bufferView":0,"componentType":5123,"count":3,"type":"VEC3"},
        {"bufferView":1,"componentType":5120,"normalized":true,"count":3,"type":"VEC3"},
        {"bufferView":2,"componentType":5121,"normalized":true,"count":3,"type":"VEC2"},
        {"componentType":5126,"count":3,"type":"VEC3","sparse":{"count":1,
          "indices":{"bufferView":3,"componentType":5121},"values":{"bufferView":4}}}])";
    const std::string json = triangle_file(bin, views, accessors,
                                           R"({"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"targets":[{"POSITION":3}])");
    const GltfResult r = parse(json);
    ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : core::format_diagnostic(r.diagnostics[0]));
    const GltfPrimitive& p = r.model.meshes[0].primitives[0];
    EXPECT_EQ(p.mesh.positions, (std::vector<glm::vec3>{{0, 0, 0}, {2, 0, 0}, {0, 65535, 0}}));
    // −128 and −127 both give −1 (the clamp)
    EXPECT_EQ(p.mesh.normals, (std::vector<glm::vec3>{{0, 0, 1}, {-1, 0, -1}, {64.0f / 127.0f, 0, 0}}));
    EXPECT_EQ(p.mesh.texcoords, (std::vector<glm::vec2>{{0, 1}, {0.2f, 0.4f}, {1, 0}}));
    EXPECT_EQ(p.targets[0].position_deltas, (std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0}, {0.25f, -0.5f, 1.0f}}));
    EXPECT_EQ(p.mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

/// A unit square, its corners 0 (0,0), 1 (1,0), 2 (0,1), 3 (1,1), drawn with `mode` from the
/// indices `order` (none: the vertices in order, 0 1 2 3).
std::string square_file(int mode, std::initializer_list<std::uint16_t> order) {
    std::string bin;
    put<float>(bin, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    put<std::uint16_t>(bin, order);
    const bool indexed = order.size() > 0;
    const std::string views = R"([{"buffer":0,"byteLength":48})" +
                              (indexed ? R"(,{"buffer":0,"byteOffset":48,"byteLength":)" + std::to_string(2 * order.size()) + "}"
                                       : std::string()) + "]";
    const std::string accessors = R"([{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"})" +
                                  (indexed ? R"(,{"bufferView":1,"componentType":5123,"count":)" +
                                                 std::to_string(order.size()) + R"(,"type":"SCALAR"})"
                                           : std::string()) + "]";
    const std::string indices = indexed ? R"(,"indices":1)" : "";
    return triangle_file(bin, views, accessors, R"({"POSITION":0},"mode":)" + std::to_string(mode) + indices);
}

/// The z of the cross product of each triangle's edges: > 0 for counter-clockwise.
std::vector<float> windings(const Mesh& mesh) {
    std::vector<float> out;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[i]], b = mesh.positions[mesh.indices[i + 1]],
                        c = mesh.positions[mesh.indices[i + 2]];
        out.push_back(glm::cross(b - a, c - a).z);
    }
    return out;
}

// Strips and fans are triangle lists in the specification's corner order, every triangle
// wound as the first.
TEST(GltfTopology, StripsAndFansBecomeTrianglesWoundAsTheFirst) {
    const GltfResult strip = parse(square_file(5, {0, 1, 2, 3}));
    ASSERT_TRUE(strip.ok()) << core::format_diagnostic(strip.diagnostics.at(0));
    const GltfPrimitive& s = strip.model.meshes[0].primitives[0];
    EXPECT_EQ(s.mode, 5);
    EXPECT_EQ(s.mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2}));
    EXPECT_EQ(windings(s.mesh), (std::vector<float>{1, 1}));
    EXPECT_EQ(s.mesh.triangle_material.size(), 2u);

    const GltfResult unindexed = parse(square_file(5, {}));
    ASSERT_TRUE(unindexed.ok());
    EXPECT_EQ(unindexed.model.meshes[0].primitives[0].mesh.indices, s.mesh.indices);

    const GltfResult fan = parse(square_file(6, {0, 1, 3, 2}));
    ASSERT_TRUE(fan.ok());
    const GltfPrimitive& f = fan.model.meshes[0].primitives[0];
    EXPECT_EQ(f.mesh.indices, (std::vector<std::uint32_t>{1, 3, 0, 3, 2, 0}));
    EXPECT_EQ(windings(f.mesh), (std::vector<float>{1, 1}));
}

TEST(GltfTopology, ShortStripsFail) {
    EXPECT_NE(only_error(square_file(6, {0, 1}))
                  .find(": error: meshes[0].primitives[0].indices: 2 indices make no triangle (a strip or fan needs at "
                        "least 3) [face-too-few-vertices]"),
              std::string::npos);
}

// Modes 0 to 3: points, lines, a loop closed, a strip chained (glTF 2.0 §3.7.2.1).
TEST(GltfTopology, PointsLinesLoopsAndStripsBecomePointAndSegmentLists) {
    using K = PrimitiveKind;
    const GltfResult points = parse(square_file(0, {0, 2, 3}));
    ASSERT_TRUE(points.ok()) << core::format_diagnostic(points.diagnostics.at(0));
    const Mesh& p = points.model.meshes[0].primitives[0].mesh;
    EXPECT_EQ(p.point_indices, (std::vector<std::uint32_t>{0, 2, 3}));
    EXPECT_EQ(p.point_material.size(), 3u);
    EXPECT_EQ(p.primitive_order, (std::vector<PrimitiveRun>{{K::points, 3}}));
    EXPECT_TRUE(p.indices.empty());

    const GltfResult lines = parse(square_file(1, {0, 1, 2, 3}));
    ASSERT_TRUE(lines.ok());
    EXPECT_EQ(lines.model.meshes[0].primitives[0].mesh.line_indices, (std::vector<std::uint32_t>{0, 1, 2, 3}));
    const GltfResult loop = parse(square_file(2, {0, 1, 3, 2}));
    ASSERT_TRUE(loop.ok());
    EXPECT_EQ(loop.model.meshes[0].primitives[0].mesh.line_indices,
              (std::vector<std::uint32_t>{0, 1, 1, 3, 3, 2, 2, 0}));
    const GltfResult strip = parse(square_file(3, {}));  // no indices: 0, 1, 2, 3
    ASSERT_TRUE(strip.ok());
    const Mesh& s = strip.model.meshes[0].primitives[0].mesh;
    EXPECT_EQ(s.line_indices, (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 3}));
    EXPECT_EQ(s.line_material.size(), 3u);
    EXPECT_EQ(s.primitive_order, (std::vector<PrimitiveRun>{{K::lines, 3}}));
}

TEST(GltfTopology, LinesThatMakeNoWholeSegmentFail) {
    EXPECT_NE(only_error(square_file(1, {0, 1, 2}))
                  .find(": error: meshes[0].primitives[0].indices: 3 indices is not a whole number of lines "
                        "[face-too-few-vertices]"),
              std::string::npos);
    EXPECT_NE(only_error(square_file(3, {0}))
                  .find(": error: meshes[0].primitives[0].indices: 1 indices make no line (a strip or loop needs at "
                        "least 2) [face-too-few-vertices]"),
              std::string::npos);
    EXPECT_NE(only_error(square_file(2, {1}))
                  .find("make no line"),
              std::string::npos);
}

std::string float_bin(std::initializer_list<float> values) {
    std::string bin;
    put<float>(bin, values);
    return bin;
}

/// One triangle, one node with an animation of `sampler_json` over accessors 1 (times) and 2.
std::string animated_file(std::initializer_list<float> times, std::initializer_list<float> values,
                          const std::string& output_type, const std::string& sampler, const std::string& path) {
    std::string bin = float_bin({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t t_at = bin.size();
    put<float>(bin, times);
    const std::size_t v_at = bin.size();
    put<float>(bin, values);
    const std::size_t components = output_type == "VEC4" ? 4 : 3;
    const std::string views = R"([{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":)" + std::to_string(t_at) +
                              R"(,"byteLength":)" + std::to_string(v_at - t_at) + R"(},{"buffer":0,"byteOffset":)" +
                              std::to_string(v_at) + R"(,"byteLength":)" + std::to_string(bin.size() - v_at) + "}]";
    const std::string accessors = R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
        {"bufferView":1,"componentType":5126,"count":)" + std::to_string(times.size()) + R"(,"type":"SCALAR"},
        {"bufferView":2,"componentType":5126,"count":)" + std::to_string(values.size() / components) +
                                  R"(,"type":")" + output_type + R"("}])";
    return triangle_file(bin, views, accessors, R"({"POSITION":0})",
                         R"(,"animations":[{"samplers":[{"input":1,"output":2,"interpolation":")" + sampler +
                             R"("}],"channels":[{"sampler":0,"target":{"node":0,"path":")" + path + R"("}}]}])");
}

TEST(GltfAnimation, CubicSplineFollowsTheHermiteFormula) {
    // Keys at 0 and 2: value (0,0,0) with out-tangent (1,0,0); value (4,0,0) with in-tangent (0,2,0).
    const GltfResult r = parse(animated_file({0, 2}, {9, 9, 9, 0, 0, 0, 1, 0, 0, 0, 2, 0, 4, 0, 0, 9, 9, 9}, "VEC3",
                                             "CUBICSPLINE", "translation"));
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.at(0));
    GltfPose pose = rest_pose(r.model);
    sample_animation(r.model, r.model.animations[0], 1.0f, pose);
    // u = 0.5, td = 2: h00 = 0.5, h10 = 2·0.125 = 0.25, h01 = 0.5, h11 = 2·(−0.125) = −0.25:
    // 0.25·(1,0,0) + 0.5·(4,0,0) − 0.25·(0,2,0) = (2.25, −0.5, 0).
    EXPECT_EQ(pose.transforms[0].translation, glm::vec3(2.25f, -0.5f, 0.0f));
    sample_animation(r.model, r.model.animations[0], 2.0f, pose);
    EXPECT_EQ(pose.transforms[0].translation, glm::vec3(4.0f, 0.0f, 0.0f));
}

TEST(GltfAnimation, StepHoldsTheEarlierKey) {
    const GltfResult r = parse(animated_file({0, 1, 2}, {1, 1, 1, 2, 2, 2, 3, 3, 3}, "VEC3", "STEP", "scale"));
    ASSERT_TRUE(r.ok());
    GltfPose pose = rest_pose(r.model);
    sample_animation(r.model, r.model.animations[0], 1.999f, pose);
    EXPECT_EQ(pose.transforms[0].scale, glm::vec3(2.0f));
    sample_animation(r.model, r.model.animations[0], 2.0f, pose);
    EXPECT_EQ(pose.transforms[0].scale, glm::vec3(3.0f));
}

TEST(GltfAnimation, LinearRotationIsASlerpAlongTheShorterArc) {
    // Identity to 180° about z, the second key given as −q: half way is 90° about z.
    const GltfResult r = parse(animated_file({0, 1}, {0, 0, 0, 1, 0, 0, -1, 0}, "VEC4", "LINEAR", "rotation"));
    ASSERT_TRUE(r.ok());
    GltfPose pose = rest_pose(r.model);
    sample_animation(r.model, r.model.animations[0], 0.5f, pose);
    const glm::quat q = pose.transforms[0].rotation;
    EXPECT_FLOAT_EQ(q.w, std::sqrt(0.5f));
    EXPECT_FLOAT_EQ(q.z, -std::sqrt(0.5f));
    EXPECT_EQ(q.x, 0.0f);
    sample_animation(r.model, r.model.animations[0], 0.0f, pose);
    EXPECT_EQ(pose.transforms[0].rotation, glm::quat(1, 0, 0, 0));
}

TEST(GltfNodes, WorldMatricesComposeParentsAndTheDrawListFollowsTheScene) {
    const std::string bin = float_bin({0, 0, 0, 1, 0, 0, 0, 1, 0});
    std::string json = triangle_file(bin, R"([{"buffer":0,"byteLength":36}])",
                                     R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}])", R"({"POSITION":0})");
    json.replace(json.find(R"("nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}])"), 45,
                 R"("nodes":[{"translation":[10,0,0],"children":[1]},{"mesh":0,"scale":[2,2,2],"children":[2]},
                    {"mesh":0,"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,5,1]}],"scenes":[{"nodes":[0]}],"scene":0)");
    const GltfResult r = parse(json);
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.at(0));
    const std::vector<GltfDrawItem> items = draw_list(r.model, rest_pose(r.model), 0);
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[0].node, 1);
    EXPECT_EQ(items[1].node, 2);
    const Mesh placed = transform_mesh(r.model.meshes[0].primitives[0].mesh, items[1].world);
    EXPECT_EQ(placed.positions[1], glm::vec3(12.0f, 0.0f, 10.0f));  // (1,0,0) + (0,0,5), × 2, + (10,0,0)
    EXPECT_EQ(r.model.nodes[2].parent, 1);
}

TEST(GltfFiles, GlbWithABinChunkReadsLikeTheText) {
    const std::string bin = float_bin({0, 0, 0, 1, 0, 0, 0, 1, 0});
    std::string json = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
    while (json.size() % 4 != 0) json += ' ';
    std::string glb = "glTF";
    put<std::uint32_t>(glb, {2, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()),
                             static_cast<std::uint32_t>(json.size()), 0x4E4F534Au});
    glb += json;
    put<std::uint32_t>(glb, {static_cast<std::uint32_t>(bin.size()), 0x004E4942u});
    glb += bin;
    const GltfResult r = parse_gltf(glb, "t.glb", {});
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.at(0));
    EXPECT_EQ(r.model.meshes[0].primitives[0].mesh.positions[2], glm::vec3(0, 1, 0));
    glb[8] = static_cast<char>(glb[8] + 4);  // the header's length no longer the file's
    EXPECT_EQ(core::format_diagnostic(parse_gltf(glb, "t.glb", {}).diagnostics.at(0)),
              "t.glb: error: GLB: header length " + std::to_string(glb.size() + 4) + " is not the file size " +
                  std::to_string(glb.size()) + " [malformed-statement]");
}

TEST(GltfFiles, AnEmbeddedImageKeepsItsEncodedBytesUndecoded) {
    const std::string bin = float_bin({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::string png = "\x89PNG not really";
    const std::string json = triangle_file(bin, R"([{"buffer":0,"byteLength":36}])",
                                           R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}])",
                                           R"({"POSITION":0},"material":0)",
                                           R"(,"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1],
                                               "baseColorTexture":{"index":0}}}],"textures":[{"source":0}],
                                               "images":[{"uri":"data:image/png;base64,)" + base64(png) + R"("}])");
    const GltfResult r = parse(json);
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.at(0));
    ASSERT_EQ(r.model.images.size(), 1u);
    EXPECT_EQ(std::string(r.model.images[0].bytes.begin(), r.model.images[0].bytes.end()), png);
    EXPECT_EQ(r.model.materials[0].base_color_factor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_EQ(r.model.materials[0].base_color_texture.image, 0);
    EXPECT_EQ(r.model.meshes[0].primitives[0].material, 0);
}

// ---- Hostile files: each gives one exact error and an empty model ----

const std::string k_tri = float_bin({0, 0, 0, 1, 0, 0, 0, 1, 0});
const std::string k_view = R"([{"buffer":0,"byteLength":36}])";
const std::string k_acc = R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}])";

TEST(GltfHostile, AnAccessorPastItsBufferView) {
    EXPECT_EQ(only_error(triangle_file(k_tri, k_view,
                                       R"([{"bufferView":0,"byteOffset":4,"componentType":5126,"count":3,"type":"VEC3"}])",
                                       R"({"POSITION":0})")),
              "t.gltf:1:210: error: accessors[0]: byteOffset 4 + count 3 × stride 12 exceeds bufferViews[0] (byteLength 36) "
              "[index-out-of-range]");
}

TEST(GltfHostile, ABufferViewPastItsBuffer) {
    EXPECT_EQ(only_error(triangle_file(k_tri, R"([{"buffer":0,"byteOffset":8,"byteLength":36}])", k_acc, R"({"POSITION":0})")),
              "t.gltf:1:167: error: bufferViews[0]: byteOffset 8 + byteLength 36 exceeds buffers[0] (36 bytes) [index-out-of-range]");
}

TEST(GltfHostile, AMissingAccessor) {
    EXPECT_EQ(only_error(triangle_file(k_tri, k_view, k_acc, R"({"POSITION":0,"NORMAL":7})")),
              "t.gltf:1:326: error: meshes[0].primitives[0].attributes.NORMAL: accessors[7] does not exist (1 accessors) "
              "[index-out-of-range]");
}

TEST(GltfHostile, AnAttributeShorterThanPosition) {
    const std::string json = triangle_file(k_tri, k_view,
                                           R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                                               {"bufferView":0,"componentType":5126,"count":2,"type":"VEC3"}])",
                                           R"({"POSITION":0,"NORMAL":1})");
    EXPECT_EQ(only_error(json), "t.gltf:2:164: error: meshes[0].primitives[0].attributes.NORMAL: accessors[1] has 2 elements, "
                                "POSITION has 3 [mesh-mismatch]");
}

TEST(GltfHostile, AVertexIndexPastTheVertices) {
    std::string bin = k_tri;
    put<std::uint16_t>(bin, {0, 1, 3, 0});
    const std::string json = triangle_file(bin, R"([{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}])",
                                           R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                                               {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}])",
                                           R"({"POSITION":0},"indices":1)");
    EXPECT_EQ(only_error(json),
              "t.gltf:2:48: error: accessors[1]: index 3 at element 2 is not below the vertex count 3 [index-out-of-range]");
}

TEST(GltfHostile, SparseIndicesThatDoNotIncrease) {
    std::string bin = k_tri;
    put<std::uint8_t>(bin, {1, 1, 0, 0});
    put<float>(bin, {1, 1, 1, 2, 2, 2});
    const std::string json = triangle_file(
        bin, R"([{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":2},{"buffer":0,"byteOffset":40,"byteLength":24}])",
        R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","sparse":{"count":2,
             "indices":{"bufferView":1,"componentType":5121},"values":{"bufferView":2}}}])",
        R"({"POSITION":0})");
    EXPECT_EQ(only_error(json), "t.gltf:2:14: error: accessors[0].sparse.indices[1]: 1 does not increase strictly [index-out-of-range]");
}

TEST(GltfHostile, AnUnbackedAccessorOverTheLimit) {
    EXPECT_EQ(only_error(triangle_file(k_tri, k_view, R"([{"componentType":5126,"count":100000000,"type":"VEC3"}])",
                                       R"({"POSITION":0})")),
              "t.gltf:1:210: error: accessors[0]: count 100000000 without a bufferView exceeds the limit of 16777216 floats [too-large]");
}

TEST(GltfHostile, NodeCycleSelfChildAndTwoParents) {
    const std::string head = triangle_file(k_tri, k_view, k_acc, R"({"POSITION":0})");
    auto with_nodes = [&](const std::string& nodes) {
        std::string json = head;
        json.replace(json.find(R"("nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}])"), 45, nodes);
        return json;
    };
    EXPECT_EQ(only_error(with_nodes(R"("nodes":[{"children":[1]},{"children":[0]}])")),
              "t.gltf:1:340: error: nodes[0]: the node hierarchy has a cycle through this node [malformed-statement]");
    EXPECT_EQ(only_error(with_nodes(R"("nodes":[{"children":[0]}])")),
              "t.gltf:1:353: error: nodes[0].children[0]: nodes[0] already has a parent (itself); the node hierarchy must be a "
              "forest [malformed-statement]");
    EXPECT_EQ(only_error(with_nodes(R"("nodes":[{"children":[2]},{"children":[2]},{}])")),
              "t.gltf:1:370: error: nodes[1].children[0]: nodes[2] already has a parent (nodes[0]); the node hierarchy must be a "
              "forest [malformed-statement]");
    EXPECT_EQ(only_error(with_nodes(R"("nodes":[{"children":[5]}])")),
              "t.gltf:1:353: error: nodes[0].children[0]: nodes[5] does not exist (1 nodes) [index-out-of-range]");
    EXPECT_EQ(only_error(with_nodes(R"("nodes":[{"children":[1]},{}],"scenes":[{"nodes":[1]}])")),
              "t.gltf:1:381: error: scenes[0].nodes[0]: nodes[1] is not a root (its parent is nodes[0]) [malformed-statement]");
}

TEST(GltfHostile, SamplerOutputOfTheWrongLength) {
    EXPECT_EQ(only_error(animated_file({0, 1}, {1, 1, 1}, "VEC3", "LINEAR", "translation")),
              "t.gltf:3:214: error: animations[0].samplers[0].output: 3 floats, 2 keys × 3 expected [mesh-mismatch]");
    EXPECT_EQ(only_error(animated_file({1, 0}, {1, 1, 1, 2, 2, 2}, "VEC3", "LINEAR", "translation")),
              "t.gltf:3:204: error: animations[0].samplers[0].input[1]: time 0 s is not after the one before (1 s) "
              "[malformed-statement]");
    EXPECT_EQ(only_error(animated_file({-0.5f, 1}, {1, 1, 1, 2, 2, 2}, "VEC3", "LINEAR", "translation")),
              "t.gltf:3:204: error: animations[0].samplers[0].input[0]: time -0.5 s is negative [malformed-statement]");
    EXPECT_EQ(only_error(animated_file({0, 1}, {1, 1, 1, 2, 2, 2}, "VEC3", "LINEAR", "weights")),
              "t.gltf:3:264: error: animations[0].channels[0]: weights of nodes[0], which has no morph targets [mesh-mismatch]");
}

TEST(GltfHostile, AnImageBufferViewOutsideItsBuffer) {
    const std::string json = triangle_file(k_tri, R"([{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":30,"byteLength":1000}])",
                                           k_acc, R"({"POSITION":0})", R"(,"images":[{"bufferView":1,"mimeType":"image/png"}])");
    EXPECT_EQ(only_error(json), "t.gltf:1:434: error: images[0]: bufferViews[1] (byteOffset 30, byteLength 1000) is not inside "
                                "its buffer (36 bytes) [index-out-of-range]");
}

TEST(GltfHostile, NotJsonAnExternalBufferWithoutAFolderAndARequiredExtension) {
    EXPECT_EQ(only_error("{\"asset\":"), "t.gltf: error: not valid JSON [malformed-statement]");
    const std::string external = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"x.bin"}]})";
    EXPECT_EQ(only_error(external), "t.gltf:1:56: error: buffers[0].uri: external files are not read here (only data "
                                    "URIs and a GLB's BIN chunk) [asset-refused]");
    EXPECT_EQ(only_error(R"({"asset":{"version":"2.0"},"extensionsRequired":["KHR_draco_mesh_compression"],
                            "extensionsUsed":["KHR_draco_mesh_compression"]})"),
              "t.gltf:1:28: error: extensionsRequired: KHR_draco_mesh_compression is not supported [format-unavailable]");
}

TEST(GltfHostile, AFileOverTheSizeLimitIsNotRead) {
    GltfOptions options;
    options.limits.max_file_bytes = 100;
    const GltfResult r = read_gltf(sample("AnimatedMorphCube"), options);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].code, core::DiagCode::too_large);
}

}  // namespace
}  // namespace mmm::loaders

// The MD2 reader: sydney.md2 against its frames converted to OBJ by an outside script, the normal
// table, the animation grouping, hostile headers built byte by byte, each with its message, and
// which skin is used from the files next to a model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <tuple>

#include <unistd.h>

#include <glm/geometric.hpp>

#include "mmm/loaders/md2.hpp"

namespace mmm::loaders {
namespace {

const std::filesystem::path k_data = std::filesystem::path(MMM_LOADERS_TEST_DATA).parent_path() / "md2";

/// sydney.md2's animations as its frame names give them (frame names listed in the file).
const std::vector<std::tuple<std::string, std::size_t, std::size_t>> k_sydney_animations = {
    {"stand", 0, 40},    {"run", 40, 6},      {"attack", 46, 8},   {"pain", 54, 12},   {"jump", 66, 6},
    {"flip", 72, 12},    {"salute", 84, 11},  {"taunt", 95, 17},   {"wave", 112, 11},  {"point", 123, 12},
    {"crstnd", 135, 19}, {"crwalk", 154, 6},  {"crattak", 160, 9}, {"crpain", 169, 4}, {"crdeth", 173, 5},
    {"death", 178, 20},
};

Md2Result read_sydney(Md2Normals normals = Md2Normals::table) {
    Md2Options options;
    options.normals = normals;
    return read_md2(k_data / "sydney.md2", options);
}

TEST(Md2, SydneyCountsAndAnimations) {
    const Md2Result r = read_sydney();
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    const Md2Model& m = r.model;
    EXPECT_EQ(m.frames.size(), 198u);
    EXPECT_EQ(m.md2_vertex_count, 342u);
    EXPECT_EQ(m.texcoord_count, 456u);
    EXPECT_EQ(m.skin_width, 308);
    EXPECT_EQ(m.skin_height, 193);
    EXPECT_TRUE(m.skins.empty());
    // It names no skin; the BMP beside it in tests/data/md2 is named after it.
    EXPECT_EQ(m.skin, (k_data / "sydney.bmp").string());
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].code, core::DiagCode::skin_inferred);
    EXPECT_EQ(m.frames[0].name, "stand1");
    EXPECT_EQ(m.frames[40].name, "run001");
    EXPECT_EQ(m.frames[197].name, "death20");
    for (const Md2Frame& f : m.frames) {
        EXPECT_EQ(f.mesh.triangle_count(), 679u);
        EXPECT_EQ(f.mesh.vertex_count(), 482u);
        EXPECT_EQ(f.mesh.indices, m.frames[0].mesh.indices);
        EXPECT_EQ(f.mesh.texcoords, m.frames[0].mesh.texcoords);
        EXPECT_EQ(f.mesh.normals.size(), 482u);
    }
    ASSERT_EQ(m.animations.size(), k_sydney_animations.size());
    for (std::size_t i = 0; i < m.animations.size(); ++i) {
        const auto& [name, first, count] = k_sydney_animations[i];
        EXPECT_EQ(m.animations[i].name, name);
        EXPECT_EQ(m.animations[i].first_frame, first);
        EXPECT_EQ(m.animations[i].frame_count, count);
    }
    const std::vector<const Mesh*> run = m.animation_meshes("run");
    ASSERT_EQ(run.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(run[i], &m.frames[40 + i].mesh);
    EXPECT_TRUE(m.animation_meshes("walk").empty());
    EXPECT_EQ(m.find_animation("walk"), nullptr);
}

/// The OBJ frames are written with 6 significant digits (%g), so each OBJ value is within half a
/// unit of its 6th digit, 5e-6 of its magnitude, of the float it was printed from. Normals are
/// compared absolutely: the script computed its own (in a different order of operations), and
/// they agree with mmm's generator within 2e-6 per component on these frames.
bool within_print_precision(float obj, float md2) {
    return std::abs(double(obj) - double(md2)) <= 5.5e-6 * std::abs(double(obj)) + 1e-7;
}

void expect_matches_obj(const Mesh& md2, const std::filesystem::path& obj_path, bool compare_normals) {
    ObjOptions options;
    options.load_materials = false;
    const ObjResult obj = read_obj(obj_path, options);
    ASSERT_TRUE(obj.ok());
    // Same corner order (a, c, b) and the same (v, vt) pairs, so the unified layouts coincide.
    ASSERT_EQ(obj.mesh.vertex_count(), md2.vertex_count());
    EXPECT_EQ(obj.mesh.indices, md2.indices);
    std::size_t positions = 0, texcoords = 0, normals = 0;
    for (std::size_t u = 0; u < md2.vertex_count(); ++u) {
        for (int k = 0; k < 3; ++k) {
            positions += !within_print_precision(obj.mesh.positions[u][k], md2.positions[u][k]);
            normals += std::abs(obj.mesh.normals[u][k] - md2.normals[u][k]) > 4e-6f;
        }
        for (int k = 0; k < 2; ++k) texcoords += !within_print_precision(obj.mesh.texcoords[u][k], md2.texcoords[u][k]);
    }
    EXPECT_EQ(positions, 0u);
    EXPECT_EQ(texcoords, 0u);
    if (compare_normals) {
        EXPECT_EQ(normals, 0u);
    }
}

TEST(Md2, Frame0MatchesTheObjConversion) {
    const Md2Result r = read_sydney(Md2Normals::area_weighted);
    ASSERT_TRUE(r.ok());
    expect_matches_obj(r.model.frames[0].mesh, k_data / "sydney_f000_stand1.obj", true);
    expect_matches_obj(r.model.frames[40].mesh, k_data / "sydney_f040_run001.obj", true);
    EXPECT_TRUE(r.model.frames[0].mesh.normals_generated);
}

/// The largest differences between run001/run002 read from sydney.md2 with area-weighted
/// normals and their OBJ conversions in golden/assets: what separates the golden
/// sydney_10to60_frame3_md2 from its OBJ twin sydney_10to60_frame3 (golden/README.md).
TEST(Md2, TheTwinGoldensKeysDifferFromTheirObjFramesByThePrintPrecision) {
    const std::filesystem::path assets = k_data.parent_path().parent_path().parent_path() / "golden/assets/md2-irrlicht";
    const Md2Result r = read_md2(assets / "sydney.md2", [] {
        Md2Options o;
        o.normals = Md2Normals::area_weighted;
        o.skin = "unused.png";
        return o;
    }());
    ASSERT_TRUE(r.ok());
    double position = 0, normal = 0, texcoord = 0;
    for (const auto& [frame, file] : {std::pair{40, "sydney_f040_run001.obj"}, std::pair{41, "sydney_f041_run002.obj"}}) {
        ObjOptions options;
        options.load_materials = false;
        const ObjResult obj = read_obj(assets / file, options);
        ASSERT_TRUE(obj.ok());
        const Mesh& md2 = r.model.frames[std::size_t(frame)].mesh;
        ASSERT_EQ(obj.mesh.indices, md2.indices);
        for (std::size_t u = 0; u < md2.vertex_count(); ++u) {
            for (int k = 0; k < 3; ++k) {
                position = std::max(position, std::abs(double(obj.mesh.positions[u][k]) - double(md2.positions[u][k])));
                normal = std::max(normal, std::abs(double(obj.mesh.normals[u][k]) - double(md2.normals[u][k])));
            }
            for (int k = 0; k < 2; ++k)
                texcoord = std::max(texcoord, std::abs(double(obj.mesh.texcoords[u][k]) - double(md2.texcoords[u][k])));
        }
    }
    // Positions: the OBJ's 6 significant digits on coordinates up to about 30 units (measured
    // 4.96e-5). Normals: the script's generator against mmm's, same formula, another order of
    // operations (1.52e-6). Texcoords: s / skinwidth printed to 6 digits (5.4e-7).
    EXPECT_GT(position, 4.9e-5);
    EXPECT_LE(position, 5e-5);
    EXPECT_GT(normal, 1.5e-6);
    EXPECT_LE(normal, 1.6e-6);
    EXPECT_GT(texcoord, 5.3e-7);
    EXPECT_LE(texcoord, 5.4e-7);
}

TEST(Md2, TableAndGeneratedNormalsShareTheLayoutAndRoughlyAgree) {
    const Md2Result table = read_sydney(Md2Normals::table);
    const Md2Result generated = read_sydney(Md2Normals::area_weighted);
    ASSERT_TRUE(table.ok() && generated.ok());
    double dot_sum = 0;
    std::size_t n = 0;
    for (std::size_t f = 0; f < table.model.frames.size(); ++f) {
        const Mesh& a = table.model.frames[f].mesh;
        const Mesh& b = generated.model.frames[f].mesh;
        ASSERT_EQ(a.positions, b.positions);
        ASSERT_EQ(a.texcoords, b.texcoords);
        ASSERT_EQ(a.indices, b.indices);
        for (std::size_t u = 0; u < a.vertex_count(); ++u, ++n) dot_sum += glm::dot(a.normals[u], b.normals[u]);
    }
    // The stored indices are a quantised version of smooth normals: a table entry in the wrong
    // place, or the wrong axis convention, drags the mean cosine far below this.
    EXPECT_GT(dot_sum / double(n), 0.9);
}

TEST(Md2, FrontFacesAreCounterClockwise) {
    // The mesh is closed enough that its signed volume tells the winding: positive = outward CCW.
    const Md2Result r = read_sydney();
    ASSERT_TRUE(r.ok());
    const Mesh& mesh = r.model.frames[0].mesh;
    double volume = 0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a(mesh.positions[mesh.indices[t]]), b(mesh.positions[mesh.indices[t + 1]]),
            c(mesh.positions[mesh.indices[t + 2]]);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    EXPECT_GT(volume, 0.0);
}

TEST(Md2, NormalTableHasUnitDistinctEntries) {
    const auto table = md2_normal_table();
    std::set<std::tuple<float, float, float>> distinct;
    for (const glm::vec3& n : table) {
        EXPECT_NEAR(glm::length(glm::dvec3(n)), 1.0, 1e-5);
        distinct.insert({n.x, n.y, n.z});
    }
    EXPECT_EQ(distinct.size(), 162u);
    EXPECT_EQ(table[5], glm::vec3(0, 0, 1));
    EXPECT_EQ(table[0], glm::vec3(-0.525731f, 0.0f, 0.850651f));
    EXPECT_EQ(table[161], glm::vec3(-0.688191f, -0.587785f, -0.425325f));
}

TEST(Md2, AnimationsGroupByNameWithoutTrailingDigits) {
    const std::vector<std::string> names = {"run001", "run002", "jump1", "run3", "007", "a1b2", "a1b3", ""};
    const std::vector<Md2Animation> a = group_md2_animations(names);
    ASSERT_EQ(a.size(), 6u);
    EXPECT_EQ(std::tie(a[0].name, a[0].first_frame, a[0].frame_count), std::make_tuple(std::string("run"), 0u, 2u));
    EXPECT_EQ(std::tie(a[1].name, a[1].first_frame, a[1].frame_count), std::make_tuple(std::string("jump"), 2u, 1u));
    EXPECT_EQ(std::tie(a[2].name, a[2].first_frame, a[2].frame_count), std::make_tuple(std::string("run"), 3u, 1u));
    EXPECT_EQ(std::tie(a[3].name, a[3].first_frame, a[3].frame_count), std::make_tuple(std::string("007"), 4u, 1u));
    EXPECT_EQ(std::tie(a[4].name, a[4].first_frame, a[4].frame_count), std::make_tuple(std::string("a1b"), 5u, 2u));
    EXPECT_EQ(std::tie(a[5].name, a[5].first_frame, a[5].frame_count), std::make_tuple(std::string(""), 7u, 1u));
}

// ---- hostile input, on a small valid file written byte by byte ----

void put32(std::string& b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = static_cast<char>(v >> (8 * i));
}
void put16(std::string& b, std::size_t at, std::uint16_t v) {
    b[at] = static_cast<char>(v);
    b[at + 1] = static_cast<char>(v >> 8);
}
void putf(std::string& b, std::size_t at, float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    put32(b, at, u);
}

/// 1 skin "s.pcx", 3 vertices, 3 st, 1 triangle, 2 frames "go1", "go2"; 8x4 skin; no GL commands.
/// Layout: header 0..67, skin 68..131, st 132..143, triangle 144..155, frames 156..(+52 each).
std::string tiny_md2() {
    std::string b(156 + 2 * 52, '\0');
    std::memcpy(b.data(), "IDP2", 4);
    const std::uint32_t header[16] = {8, 8, 4, 52, 1, 3, 3, 1, 0, 2, 68, 132, 144, 156, 260, 260};
    for (std::size_t i = 0; i < 16; ++i) put32(b, 4 + 4 * i, header[i]);
    std::memcpy(b.data() + 68, "s.pcx", 5);
    const std::uint16_t st[6] = {0, 0, 8, 0, 0, 4};
    for (std::size_t i = 0; i < 6; ++i) put16(b, 132 + 2 * i, st[i]);
    const std::uint16_t tri[6] = {0, 1, 2, 0, 1, 2};
    for (std::size_t i = 0; i < 6; ++i) put16(b, 144 + 2 * i, tri[i]);
    for (std::size_t f = 0; f < 2; ++f) {
        const std::size_t at = 156 + 52 * f;
        for (std::size_t k = 0; k < 3; ++k) putf(b, at + 4 * k, 1.0f);
        for (std::size_t k = 0; k < 3; ++k) putf(b, at + 12 + 4 * k, float(f));
        std::memcpy(b.data() + at + 24, f == 0 ? "go1" : "go2", 3);
        const unsigned char v[12] = {0, 0, 0, 5, 2, 0, 0, 5, 0, 2, 0, 5};
        std::memcpy(b.data() + at + 40, v, 12);
    }
    return b;
}

std::string error_of(const std::string& bytes) {
    const Md2Result r = parse_md2(bytes, "m.md2");
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.model.frames.empty());
    return r.diagnostics.empty() ? "" : core::format_diagnostic(r.diagnostics.front());
}

TEST(Md2, TinyFileDecodes) {
    const Md2Result r = parse_md2(tiny_md2(), "m.md2");
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    ASSERT_EQ(r.model.frames.size(), 2u);
    EXPECT_EQ(r.model.skins, std::vector<std::string>{"s.pcx"});
    EXPECT_EQ(r.model.skin, "s.pcx");
    const Mesh& m = r.model.frames[1].mesh;
    // Triangle (0, 1, 2) is visited as (0, 2, 1); MD2 (x, y, z) = byte + 1 becomes (x, z, -y).
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(m.positions, (std::vector<glm::vec3>{{1, 1, -1}, {1, 1, -3}, {3, 1, -1}}));
    EXPECT_EQ(m.texcoords, (std::vector<glm::vec2>{{0, 1}, {0, 0}, {1, 1}}));
    EXPECT_EQ(m.normals[0], glm::vec3(0, 1, 0));  // table entry 5, MD2's +Z
    // Where each mesh vertex came from (for a trace back to the file): MD2 vertex and st pairs.
    EXPECT_EQ(r.model.vertex_xyz, (std::vector<std::uint16_t>{0, 2, 1}));
    EXPECT_EQ(r.model.vertex_st, (std::vector<std::uint16_t>{0, 2, 1}));
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.materials[0].map_Kd.path, "s.pcx");
    Md2Options options;
    options.skin = "other.png";
    EXPECT_EQ(parse_md2(tiny_md2(), "m.md2", options).model.frames[0].mesh.materials[0].map_Kd.path, "other.png");
}

TEST(Md2, HostileHeadersGiveExactErrors) {
    EXPECT_EQ(error_of(tiny_md2().substr(0, 60)),
              "m.md2: error: byte 0: the file is shorter than the 68-byte MD2 header (the file has 60 bytes) "
              "[malformed-statement]");
    std::string b = tiny_md2();
    b[3] = '3';
    EXPECT_EQ(error_of(b), "m.md2: error: byte 0: not an MD2 file (the magic number is not \"IDP2\") [wrong-format]");
    b = tiny_md2();
    put32(b, 4, 7);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 4: MD2 version 7, expected 8 [wrong-format]");
    b = tiny_md2();
    put32(b, 40, 70000);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 40: num_frames 70000 exceeds the file (70000 frames of 52 bytes from "
                           "byte 156 end at byte 3640156, the file has 260 bytes) [malformed-statement]");
    b = tiny_md2();
    put32(b, 40, 0x80000000u);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 40: num_frames -2147483648 is not in 1..2147483647 [malformed-statement]");
    b = tiny_md2();
    put32(b, 24, 100000);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 24: num_xyz 100000 is not in 1..65536 [malformed-statement]");
    b = tiny_md2();
    put32(b, 8, 0);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 8: skinwidth 0 is not in 1..32768 [malformed-statement]");
    b = tiny_md2();
    put32(b, 16, 53);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 16: framesize 53 does not match num_xyz 3 (40 + 4 * num_xyz = 52) "
                           "[malformed-statement]");
    b = tiny_md2();
    put32(b, 48, 261);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 48: ofs_st 261 is outside the file (the file has 260 bytes) "
                           "[malformed-statement]");
    b = tiny_md2();
    put32(b, 52, 250);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 32: num_tris 1 exceeds the file (1 triangles of 12 bytes from byte 250 "
                           "end at byte 262, the file has 260 bytes) [malformed-statement]");
    b = tiny_md2();
    put32(b, 36, 1);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 36: num_glcmds 1 exceeds the file (1 GL commands of 4 bytes from byte "
                           "260 end at byte 264, the file has 260 bytes) [malformed-statement]");
}

TEST(Md2, HostileContentGivesExactErrors) {
    std::string b = tiny_md2();
    put16(b, 148, 3);  // the third vertex index
    EXPECT_EQ(error_of(b), "m.md2: error: byte 148: triangle 0: vertex index 3 is out of range (num_xyz 3) "
                           "[index-out-of-range]");
    b = tiny_md2();
    put16(b, 150, 0xffff);  // the first st index
    EXPECT_EQ(error_of(b), "m.md2: error: byte 150: triangle 0: st index 65535 is out of range (num_st 3) "
                           "[index-out-of-range]");
    b = tiny_md2();
    std::memset(b.data() + 68, 'x', 64);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 68: the name of skin 0 has no NUL within its 64 bytes "
                           "[malformed-statement]");
    b = tiny_md2();
    std::memset(b.data() + 208 + 24, 'x', 16);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 232: the name of frame 1 has no NUL within its 16 bytes "
                           "[malformed-statement]");
    b = tiny_md2();
    b[208 + 40 + 4 * 2 + 3] = static_cast<char>(162);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 259: frame 1, vertex 2: normal index 162 is not in the 162-entry "
                           "table [index-out-of-range]");
    b = tiny_md2();
    putf(b, 208 + 16, std::nanf(""));
    EXPECT_EQ(error_of(b), "m.md2: error: byte 224: frame 1: translate is not finite [non-finite-number]");
    b = tiny_md2();
    putf(b, 208 + 4, 2e36f);  // 255 * 2e36 is beyond FLT_MAX (3.4e38)
    EXPECT_EQ(error_of(b), "m.md2: error: byte 212: frame 1: scale and translate overflow a float [non-finite-number]");
}

TEST(Md2, OutputIsBoundedBeforeItIsAllocated) {
    // 20000 frames of one vertex and 70 triangles of 210 distinct corners: a 0.9 MB file whose
    // meshes would be 4.2M vertices.
    const std::size_t tris = 70, frames = 20000, frame_bytes = 44;
    std::string b(68 + 4 * 210 + 12 * tris + frames * frame_bytes, '\0');
    std::memcpy(b.data(), "IDP2", 4);
    const std::uint32_t st_at = 68, tri_at = st_at + 4 * 210, frame_at = tri_at + 12 * tris;
    const std::uint32_t end = static_cast<std::uint32_t>(b.size());
    const std::uint32_t header[16] = {8, 8, 8, 44, 0, 1, 210, tris, 0, frames, 68, st_at, tri_at, frame_at, end, end};
    for (std::size_t i = 0; i < 16; ++i) put32(b, 4 + 4 * i, header[i]);
    for (std::size_t t = 0; t < tris; ++t)
        for (std::size_t k = 0; k < 3; ++k) put16(b, tri_at + 12 * t + 6 + 2 * k, static_cast<std::uint16_t>(3 * t + k));
    EXPECT_EQ(error_of(b), "m.md2: error: byte 40: num_frames 20000 x 210 vertices per frame = 4200000 vertices, "
                           "over the reader's limit of 4194304 [too-large]");
}

TEST(Md2, TrianglesAreBoundedToo) {
    // 1000 frames of one vertex and 5000 triangles all on it: one mmm vertex, 5M triangles.
    const std::size_t tris = 5000, frames = 1000;
    std::string b(68 + 4 + 12 * tris + frames * 44, '\0');
    std::memcpy(b.data(), "IDP2", 4);
    const std::uint32_t tri_at = 72, frame_at = tri_at + 12 * tris, end = static_cast<std::uint32_t>(b.size());
    const std::uint32_t header[16] = {8, 8, 8, 44, 0, 1, 1, tris, 0, frames, 68, 68, tri_at, frame_at, end, end};
    for (std::size_t i = 0; i < 16; ++i) put32(b, 4 + 4 * i, header[i]);
    EXPECT_EQ(error_of(b), "m.md2: error: byte 40: num_frames 1000 x 5000 triangles per frame = 5000000 triangles, "
                           "over the reader's limit of 4194304 [too-large]");
}

TEST(Md2, FileSizeLimitIsCheckedFirst) {
    Md2Options options;
    options.limits.max_file_bytes = 1000;
    const Md2Result r = read_md2(k_data / "sydney.md2", options);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].code, core::DiagCode::too_large);
    EXPECT_TRUE(r.model.frames.empty());
    EXPECT_EQ(read_md2(k_data / "missing.md2").diagnostics.at(0).code, core::DiagCode::file_unreadable);
}

TEST(Md2, EveryTruncationIsAnErrorNotACrash) {
    const std::string whole = tiny_md2();
    for (std::size_t n = 0; n < whole.size(); ++n) {
        const Md2Result r = parse_md2(whole.substr(0, n), "m.md2");
        EXPECT_FALSE(r.ok()) << n;
    }
}

/// A folder holding m.md2 (tiny_md2 with the skin name `skin`, or none when it is empty) and the
/// files a test touches: how read_md2 picks the skin next to the model.
class Md2Skin : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() / ("mmm_md2skin_" + std::to_string(::getpid()) + "_" +
                                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    void touch(const std::string& name) const {
        std::filesystem::create_directories((dir_ / name).parent_path());
        std::ofstream(dir_ / name) << "x";
    }
    Md2Result read(const std::string& skin, const Md2Options& options = {}) const {
        std::string b = tiny_md2();
        std::memset(b.data() + 68, 0, 64);
        std::memcpy(b.data() + 68, skin.data(), skin.size());
        if (skin.empty()) put32(b, 20, 0);  // num_skins 0: the 64 bytes stay, unused
        std::ofstream(dir_ / "m.md2", std::ios::binary) << b;
        return read_md2(dir_ / "m.md2", options);
    }
    std::string in_dir(const std::string& name) const { return (dir_ / name).string(); }
    /// Every diagnostic as format_diagnostic prints it, with the folder written as DIR.
    std::vector<std::string> messages(const Md2Result& r) const {
        std::vector<std::string> out;
        for (const core::Diagnostic& d : r.diagnostics) {
            std::string text = core::format_diagnostic(d);
            const std::string folder = dir_.string() + "/";
            for (std::size_t at; (at = text.find(folder)) != std::string::npos;) text.replace(at, folder.size(), "DIR/");
            out.push_back(text);
        }
        return out;
    }
    /// The skin and every frame's material agree.
    static void expect_skin(const Md2Result& r, const std::string& path) {
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r.model.skin, path);
        for (const Md2Frame& f : r.model.frames) {
            ASSERT_EQ(f.mesh.materials.size(), 1u);
            EXPECT_EQ(f.mesh.materials[0].map_Kd.path, path);
            EXPECT_EQ(f.mesh.triangle_material, std::vector<std::int32_t>{0});
        }
    }

    std::filesystem::path dir_;
};

TEST_F(Md2Skin, TheStoredPathRelativeToTheModelComesFirst) {
    touch("models/x/skin.pcx");
    touch("skin.pcx");
    const Md2Result r = read("models/x/skin.pcx");
    expect_skin(r, in_dir("models/x/skin.pcx"));
    EXPECT_EQ(messages(r), std::vector<std::string>{});
}

TEST_F(Md2Skin, AQuakePathIsFoundByItsNameNextToTheModel) {
    touch("skin.pcx");
    touch("Skin.pcx");  // a case variant is not looked at when the name itself is there
    const Md2Result r = read("models/x/skin.pcx");
    expect_skin(r, in_dir("skin.pcx"));
    EXPECT_EQ(messages(r), std::vector<std::string>{});
}

TEST_F(Md2Skin, ANameInAnotherLetterCaseIsUsedWithAWarningNamingBoth) {
    touch("Skin.PCX");
    Md2Result r = read("models/x/skin.pcx");
    expect_skin(r, in_dir("Skin.PCX"));
    EXPECT_EQ(messages(r), std::vector<std::string>{
                               "DIR/m.md2: warning: skin 'models/x/skin.pcx' not found; using 'Skin.PCX' next to the "
                               "model, whose name differs only in letter case [texture-case-mismatch]"});
    touch("SKIN.pcx");
    r = read("skin.pcx");
    expect_skin(r, in_dir("SKIN.pcx"));  // 'K' (0x4B) sorts before 'k' (0x6B)
    EXPECT_EQ(messages(r), std::vector<std::string>{
                               "DIR/m.md2: warning: skin 'skin.pcx' not found; using 'SKIN.pcx' next to the model, "
                               "whose name differs only in letter case (the first in byte order of 'SKIN.pcx' "
                               "'Skin.PCX') [texture-case-mismatch]"});
}

TEST_F(Md2Skin, AMissingSkinIsTheStoredPathWithAWarning) {
    touch("other.pcx");
    Md2Result r = read("models/x/skin.pcx");
    expect_skin(r, in_dir("models/x/skin.pcx"));
    EXPECT_EQ(messages(r), std::vector<std::string>{
                               "DIR/m.md2: warning: skin 'models/x/skin.pcx' not found, nor 'skin.pcx' next to the "
                               "model; it renders as white [texture-missing]"});
    r = read("skin.pcx");
    expect_skin(r, in_dir("skin.pcx"));
    EXPECT_EQ(messages(r), std::vector<std::string>{
                               "DIR/m.md2: warning: skin 'skin.pcx' not found next to the model; it renders as white "
                               "[texture-missing]"});
}

TEST_F(Md2Skin, NoSkinNameTakesTheFirstImageNamedAfterTheModel) {
    touch("m.tga");
    touch("m.png");
    touch("m.jpg");
    touch("n.pcx");
    Md2Result r = read("");
    expect_skin(r, in_dir("m.png"));
    EXPECT_EQ(messages(r), std::vector<std::string>{
                               "DIR/m.md2: warning: names no skin; using 'm.png' next to it, the first image named "
                               "after the model (m.pcx, .png, .bmp, .jpg, .tga, in that order) [skin-inferred]"});
    EXPECT_EQ(r.diagnostics[0].code, core::DiagCode::skin_inferred);
    // The extensions' order comes before the letter case: M.PCX is a .pcx.
    touch("M.PCX");
    r = read("");
    expect_skin(r, in_dir("M.PCX"));
    EXPECT_EQ(messages(r), std::vector<std::string>{
                               "DIR/m.md2: warning: names no skin; using 'M.PCX' next to it, the first image named "
                               "after the model (m.pcx, .png, .bmp, .jpg, .tga, in that order) [skin-inferred]"});
}

TEST_F(Md2Skin, NoSkinNameAndNoImageIsNoSkin) {
    touch("n.png");
    touch("m.gif");
    const Md2Result r = read("");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.model.skin, "");
    EXPECT_TRUE(r.model.frames[0].mesh.materials.empty());
    EXPECT_EQ(r.model.frames[0].mesh.triangle_material, std::vector<std::int32_t>{-1});
    EXPECT_EQ(messages(r), std::vector<std::string>{});
}

TEST_F(Md2Skin, AGivenSkinIsUsedAsGivenAndNothingIsLookedFor) {
    touch("m.png");
    Md2Options options;
    options.skin = "elsewhere/given.bmp";
    for (const std::string& stored : {std::string(), std::string("models/x/skin.pcx")}) {
        const Md2Result r = read(stored, options);
        expect_skin(r, "elsewhere/given.bmp");
        EXPECT_EQ(messages(r), std::vector<std::string>{}) << stored;
    }
}

}  // namespace
}  // namespace mmm::loaders

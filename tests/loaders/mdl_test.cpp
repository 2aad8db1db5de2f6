// The Quake I MDL reader: files built byte by byte (mdl_builder.hpp) decoded value by value
// (poses, seam split, winding, axes, texel-centre texcoords, table normals, frame and skin groups,
// bounds, animations), palettes and skins painted with them, two real models of the Free Models
// Project, the formats that share the extension, and hostile headers and sections, each with its
// message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "mdl_builder.hpp"
#include "mmm/loaders/mdl.hpp"

namespace mmm::loaders {
namespace {

using test::build_mdl;
using test::flag_spec;
using test::MdlFrame;
using test::MdlPose;
using test::MdlSpec;
using test::with_u32;

const std::filesystem::path k_tests_data = std::filesystem::path(MMM_LOADERS_TEST_DATA).parent_path();

std::string error_of(const std::string& bytes) { return test::the_error(parse_mdl(bytes, "m.mdl")); }

/// The flag's three poses, the last two as a frame group "flap" with intervals 0.1, 0.3.
MdlSpec grouped_flag() {
    MdlSpec spec = flag_spec({0, 1, 2});
    test::group_last_frames(spec, {0.1f, 0.3f}, {"flap1", "flap2"});
    return spec;
}

TEST(Mdl, PosesSeamSplitWindingAndTexcoords) {
    MdlSpec spec = flag_spec({0, 3});
    spec.scale = {0.5f, 1.0f, 0.25f};
    spec.translate = {-1.0f, 0.0f, 2.0f};
    const MdlResult r = parse_mdl(build_mdl(spec).bytes, "m.mdl");
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    const MdlModel& m = r.model;
    ASSERT_EQ(m.frames.size(), 2u);
    // Corner 2 is on the seam and used by the front triangle and the back one: two vertices.
    EXPECT_EQ(m.vertex_mdl, (std::vector<std::uint32_t>{0, 2, 3, 1, 2}));
    EXPECT_EQ(m.vertex_back, (std::vector<std::uint8_t>{0, 0, 0, 0, 1}));
    const Mesh& mesh = m.frames[1].mesh;
    // Triangles (0, 3, 2) and (0, 2, 1) visited as (a, c, b).
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 3, 4}));
    EXPECT_EQ(m.frames[0].mesh.indices, mesh.indices);
    // u = (s + 0.5) / 8, v = 1 - (t + 0.5) / 4; the back copy of corner 2 has s + 8 / 2.
    EXPECT_EQ(mesh.texcoords, (std::vector<glm::vec2>{{0.0625f, 0.125f}, {0.4375f, 0.875f}, {0.0625f, 0.875f},
                                                       {0.4375f, 0.125f}, {0.9375f, 0.875f}}));
    // byte * scale + translate in MDL's (x, y, z), then mmm's (x, z, -y): corner 2 in pose 1 is
    // bytes (2, 0, 2 + 3).
    EXPECT_EQ(mesh.positions[1], glm::vec3(2 * 0.5f - 1.0f, 5 * 0.25f + 2.0f, -0.0f));
    EXPECT_EQ(mesh.positions[4], mesh.positions[1]);
    EXPECT_EQ(m.frames[0].mesh.positions[1], glm::vec3(0.0f, 2.5f, -0.0f));
    EXPECT_EQ(mesh.positions[0], glm::vec3(-1.0f, 2.0f, -0.0f));
    // Table entry 104, MDL's (0, -1, 0), is mmm's +z: towards a default camera.
    for (const glm::vec3& n : mesh.normals) EXPECT_EQ(n, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(mesh.triangle_material, (std::vector<std::int32_t>{-1, -1}));  // no skin image given
    EXPECT_EQ(mesh.position_count, 4u);
    EXPECT_EQ(m.frames[1].name, "wave2");
    ASSERT_EQ(m.animations.size(), 1u);
    EXPECT_EQ(m.animations[0].name, "wave");
    EXPECT_EQ(m.animations[0].frame_count, 2u);
    // The header as stored.
    EXPECT_EQ(m.scale, glm::vec3(0.5f, 1.0f, 0.25f));
    EXPECT_EQ(m.eye_position, glm::vec3(0.0f, 0.0f, 0.75f));
    EXPECT_EQ(m.bounding_radius, 2.5f);
    EXPECT_EQ(m.size, 1.5f);
    EXPECT_EQ(m.flags, 8);
    EXPECT_EQ(m.skin_width, 8);
    EXPECT_EQ(m.mdl_vertex_count, 4u);
    // Pose 1's box: bytes (0..2, 0..0, 0..5).
    EXPECT_EQ(m.pose_bounds[1].min, glm::vec3(-1.0f, 0.0f, 2.0f));
    EXPECT_EQ(m.pose_bounds[1].max, glm::vec3(0.0f, 0.0f, 3.25f));
    const MdlResult flat = parse_mdl(build_mdl(spec).bytes, "m.mdl", MdlOptions{false, "", true, {}});
    EXPECT_EQ(flat.model.frames[1].mesh.positions[1], glm::vec3(0.0f, 0.0f, 3.25f));
    EXPECT_EQ(flat.model.frames[1].mesh.normals[0], glm::vec3(0.0f, -1.0f, 0.0f));
}

TEST(Mdl, FrameGroupsExpandIntoPosesWithTheirIntervals) {
    const MdlResult r = parse_mdl(build_mdl(grouped_flag()).bytes, "m.mdl");
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    const MdlModel& m = r.model;
    ASSERT_EQ(m.frames.size(), 3u);
    ASSERT_EQ(m.frame_entries.size(), 2u);
    EXPECT_FALSE(m.frame_entries[0].group);
    EXPECT_EQ(m.frame_entries[0].pose_count, 1u);
    EXPECT_TRUE(m.frame_entries[1].group);
    EXPECT_EQ(m.frame_entries[1].first_pose, 1u);
    EXPECT_EQ(m.frame_entries[1].pose_count, 2u);
    EXPECT_EQ(m.frame_entries[1].intervals, (std::vector<float>{0.1f, 0.3f}));
    EXPECT_EQ(m.frame_entries[1].bounds.max, glm::vec3(255.0f));
    EXPECT_EQ(m.frames[2].name, "flap2");
    EXPECT_EQ(m.frames[2].mesh.positions[1], glm::vec3(2.0f, 4.0f, -0.0f));
    ASSERT_EQ(m.animations.size(), 2u);
    EXPECT_EQ(m.animations[1].name, "flap");
    EXPECT_EQ(m.animations[1].first_frame, 1u);
}

TEST(Mdl, SkinGroupsAndAPalettePaintTheIndices) {
    MdlSpec spec = flag_spec({0});
    test::MdlSkinSpec group{true, {0.5f, 1.0f}, {spec.skins[0].pictures[0], std::vector<std::uint8_t>(32, 255)}};
    spec.skins.push_back(group);
    const MdlResult r = parse_mdl(build_mdl(spec).bytes, "m.mdl");
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    ASSERT_EQ(r.model.skins.size(), 2u);
    EXPECT_FALSE(r.model.skins[0].group);
    EXPECT_TRUE(r.model.skins[1].group);
    EXPECT_EQ(r.model.skins[1].intervals, (std::vector<float>{0.5f, 1.0f}));
    ASSERT_EQ(r.model.skins[1].pictures.size(), 2u);
    EXPECT_EQ(r.model.skins[1].pictures[1], std::vector<std::uint8_t>(32, 255));
    MdlPalette palette{};
    for (std::size_t i = 0; i < 256; ++i)
        palette[i] = {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(255 - i), static_cast<std::uint8_t>(i / 2)};
    const core::Image image = mdl_skin_image(r.model, 0, 0, palette);
    ASSERT_EQ(image.width, 8);
    ASSERT_EQ(image.height, 4);
    // Texel 9 (row 1, column 1) holds index 9.
    EXPECT_EQ(image.rgba[4 * 9 + 0], 9.0f / 255.0f);
    EXPECT_EQ(image.rgba[4 * 9 + 1], 246.0f / 255.0f);
    EXPECT_EQ(image.rgba[4 * 9 + 2], 4.0f / 255.0f);
    EXPECT_EQ(image.rgba[4 * 9 + 3], 1.0f);
}

TEST(Mdl, PalettesFromALmpOrAnImageOf256Pixels) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mmm_mdl_palette";
    std::filesystem::create_directories(dir);
    std::string lmp;
    for (int i = 0; i < 768; ++i) lmp.push_back(static_cast<char>(i % 251));
    std::ofstream(dir / "palette.LMP", std::ios::binary) << lmp;
    const MdlPaletteResult p = read_mdl_palette(dir / "palette.LMP");
    ASSERT_TRUE(p.ok()) << core::format_diagnostic(p.diagnostics.front());
    EXPECT_EQ(p.palette[100], (std::array<std::uint8_t, 3>{49, 50, 51}));  // bytes 300..302 mod 251
    std::ofstream(dir / "short.lmp", std::ios::binary) << lmp.substr(0, 700);
    const MdlPaletteResult bad = read_mdl_palette(dir / "short.lmp");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(core::format_diagnostic(bad.diagnostics[0]),
              (dir / "short.lmp").string() +
                  ": error: a palette .lmp has 768 bytes (256 x R, G, B); this one has 700 [malformed-statement]");
    std::filesystem::remove_all(dir);
}

TEST(Mdl, ASkinImageNamedAfterTheModelIsFound) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mmm_mdl_skin";
    std::filesystem::create_directories(dir);
    const std::string bytes = build_mdl(flag_spec({0})).bytes;
    std::ofstream(dir / "flag.mdl", std::ios::binary) << bytes;
    const MdlResult bare = read_mdl(dir / "flag.mdl");
    ASSERT_TRUE(bare.ok());
    EXPECT_TRUE(bare.diagnostics.empty());
    EXPECT_TRUE(bare.model.frames[0].mesh.materials.empty());
    std::ofstream(dir / "flag.png", std::ios::binary) << "not read here";
    const MdlResult found = read_mdl(dir / "flag.mdl");
    ASSERT_TRUE(found.ok());
    ASSERT_EQ(found.diagnostics.size(), 1u);
    EXPECT_EQ(found.diagnostics[0].code, core::DiagCode::skin_inferred);
    EXPECT_EQ(found.model.skin, (dir / "flag.png").string());
    EXPECT_EQ(found.model.frames[0].mesh.materials.at(0).map_Kd.path, (dir / "flag.png").string());
    EXPECT_EQ(found.model.frames[0].mesh.triangle_material, (std::vector<std::int32_t>{0, 0}));
    MdlOptions no_lookup;
    no_lookup.find_skin = false;
    EXPECT_TRUE(read_mdl(dir / "flag.mdl", no_lookup).diagnostics.empty());
    std::filesystem::remove_all(dir);
}

/// The names of the poses of `m`, in order.
std::vector<std::string> pose_names(const MdlModel& m) {
    std::vector<std::string> names;
    for (const Md2Frame& f : m.frames) names.push_back(f.name);
    return names;
}

// The Free Models Project's stegosaur (tests/data/mdl): one single frame, a skin of one index,
// and a QMEX block after the frames that Quake ME wrote and the reader leaves alone. The counts
// are the file's own (its header and sections, read by hand when it was added).
TEST(Mdl, TheStegosaurIsOneFrameAndASkinOfOneIndex) {
    const MdlResult r = read_mdl(k_tests_data / "mdl" / "steg.mdl");
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    EXPECT_TRUE(r.diagnostics.empty());
    const MdlModel& m = r.model;
    EXPECT_EQ(pose_names(m), (std::vector<std::string>{"base"}));
    ASSERT_EQ(m.frame_entries.size(), 1u);
    EXPECT_FALSE(m.frame_entries[0].group);
    EXPECT_EQ(m.mdl_vertex_count, 197u);
    EXPECT_EQ(m.frames[0].mesh.vertex_count(), 348u);  // 151 seam vertices used from the back too
    EXPECT_EQ(m.frames[0].mesh.triangle_count(), 305u);
    EXPECT_EQ(m.skin_width, 12);
    EXPECT_EQ(m.skin_height, 10);
    ASSERT_EQ(m.skins.size(), 1u);
    EXPECT_EQ(m.skins[0].pictures, (std::vector<std::vector<std::uint8_t>>{std::vector<std::uint8_t>(120, 7)}));
    EXPECT_EQ(m.synctype, 1);
}

// The Free Models Project's tekmechbot (golden/assets/fmp-mdl, the goldens' model): 22 single
// frames mech1 .. mech22, no frame group, so one animation "mech" of all of them.
TEST(Mdl, TheTekmechbotIsTwentyTwoSingleFramesOfOneAnimation) {
    const std::filesystem::path file = k_tests_data.parent_path().parent_path() / "golden/assets/fmp-mdl/tekmechbot.MDL";
    const MdlResult r = read_mdl(file);
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    EXPECT_TRUE(r.diagnostics.empty());
    const MdlModel& m = r.model;
    std::vector<std::string> names;
    for (int f = 1; f <= 22; ++f) names.push_back("mech" + std::to_string(f));
    EXPECT_EQ(pose_names(m), names);
    ASSERT_EQ(m.frame_entries.size(), 22u);
    for (std::size_t e = 0; e < m.frame_entries.size(); ++e) {
        EXPECT_FALSE(m.frame_entries[e].group);
        EXPECT_EQ(m.frame_entries[e].first_pose, e);
    }
    EXPECT_EQ(m.mdl_vertex_count, 910u);
    EXPECT_EQ(m.frames[0].mesh.vertex_count(), 1480u);
    EXPECT_EQ(m.frames[21].mesh.triangle_count(), 1748u);
    EXPECT_EQ(m.skin_width, 56);
    EXPECT_EQ(m.skin_height, 36);
    ASSERT_EQ(m.animations.size(), 1u);
    EXPECT_EQ(m.animations[0].name, "mech");
    EXPECT_EQ(m.animations[0].first_frame, 0u);
    EXPECT_EQ(m.animations[0].frame_count, 22u);
}

TEST(Mdl, OtherFormatsOfTheExtensionAreNamed) {
    std::string b = build_mdl(flag_spec({0})).bytes;
    std::memcpy(b.data(), "IDST", 4);
    EXPECT_EQ(error_of(b), "m.mdl: error: byte 0: a Half-Life MDL (magic \"IDST\"), not Quake I's [wrong-format]");
    std::memcpy(b.data(), "MDL5", 4);
    EXPECT_EQ(error_of(b), "m.mdl: error: byte 0: a 3D GameStudio MDL (magic \"MDL5\"), not Quake I's [wrong-format]");
    std::memcpy(b.data(), "IDP2", 4);
    EXPECT_EQ(error_of(b), "m.mdl: error: byte 0: not a Quake I MDL file (the magic number is not \"IDPO\") [wrong-format]");
}

TEST(Mdl, HostileHeadersGiveExactErrors) {
    const test::MdlFile file = build_mdl(grouped_flag());
    const std::string& good = file.bytes;
    EXPECT_EQ(error_of(good.substr(0, 80)),
              "m.mdl: error: byte 0: the file is shorter than the 84-byte MDL header (the file has 80 bytes) [malformed-statement]");
    EXPECT_EQ(error_of(with_u32(good, 4, 8)), "m.mdl: error: byte 4: MDL version 8, expected 6 [wrong-format]");
    EXPECT_EQ(error_of(with_u32(good, 68, 0)),
              "m.mdl: error: byte 68: numframes 0 is not in 1..65536 [malformed-statement]");
    EXPECT_EQ(error_of(with_u32(good, 48, 33)), "m.mdl: error: byte 48: numskins 33 is not in 1..32 [malformed-statement]");
    EXPECT_EQ(error_of(with_u32(good, 60, 65537)),
              "m.mdl: error: byte 60: numverts 65537 is not in 1..65536 [malformed-statement]");
    // Scale x = inf.
    EXPECT_EQ(error_of(with_u32(good, 8, 0x7f800000u)), "m.mdl: error: byte 8: scale is not finite [non-finite-number]");
    // Scale x = 1.7e38: byte 255 overflows.
    EXPECT_EQ(error_of(with_u32(good, 8, 0x7f000000u)),
              "m.mdl: error: byte 8: scale and translate overflow a float [non-finite-number]");
    // Skinwidth 30000: the skin runs past the end.
    EXPECT_EQ(error_of(with_u32(good, 52, 30000)),
              "m.mdl: error: byte 52: skin 0 (skinwidth x skinheight = 120000 bytes from byte 88) ends at "
                  "byte 120088, past the end of the file (the file has " +
                  std::to_string(good.size()) + " bytes) [malformed-statement]");
}

TEST(Mdl, HostileSectionsGiveExactErrors) {
    const test::MdlFile file = build_mdl(grouped_flag());
    // Skin 0's type.
    EXPECT_EQ(error_of(with_u32(file.bytes, 84, 2)),
              "m.mdl: error: byte 84: skin 0: type 2 is neither 0 (single) nor 1 (group) [malformed-statement]");
    // Triangle 0's second vertex.
    EXPECT_EQ(error_of(with_u32(file.bytes, file.ofs_tris + 4 + 4, 4)),
              "m.mdl: error: byte " + std::to_string(file.ofs_tris + 8) +
                  ": triangle 0: vertex index 4 is out of range (numverts 4) [index-out-of-range]");
    EXPECT_EQ(error_of(with_u32(file.bytes, file.ofs_tris + 4, 0xffffffffu)),
              "m.mdl: error: byte " + std::to_string(file.ofs_tris + 4) +
                  ": triangle 0: vertex index -1 is out of range (numverts 4) [index-out-of-range]");
    const std::size_t pose0 = file.ofs_frames + 4;
    std::string b = file.bytes;
    b[pose0 + 24 + 4 * 2 + 3] = static_cast<char>(162);
    EXPECT_EQ(error_of(b), "m.mdl: error: byte " + std::to_string(pose0 + 24 + 11) +
                               ": frame 0, vertex 2: normal index 162 is not in the 162-entry table [index-out-of-range]");
    b = file.bytes;
    std::memset(b.data() + pose0 + 8, 'x', 16);
    EXPECT_EQ(error_of(b), "m.mdl: error: byte " + std::to_string(pose0 + 8) +
                               ": the name of frame 0 has no NUL within its 16 bytes [malformed-statement]");
    const std::size_t group = pose0 + 24 + 16;  // frame 1's type
    EXPECT_EQ(error_of(with_u32(file.bytes, group + 4, 0)),
              "m.mdl: error: byte " + std::to_string(group + 4) +
                  ": the frame group's pose count 0 is not in 1..65536 [malformed-statement]");
    const std::string past = "m.mdl: error: byte " + std::to_string(group + 4) + ": frame 1's intervals (4000 bytes from byte " +
                             std::to_string(group + 16) + ") ends at byte ";
    EXPECT_EQ(error_of(with_u32(file.bytes, group + 4, 1000)).substr(0, past.size()), past);  // intervals past the end
    // Interval 1 = -1.
    EXPECT_EQ(error_of(with_u32(file.bytes, group + 16 + 4, 0xbf800000u)),
              "m.mdl: error: byte " + std::to_string(group + 20) +
                  ": frame 1: interval 1 is not a positive finite number [malformed-statement]");
    const std::size_t size = file.bytes.size() - 1;  // the last pose cut short
    EXPECT_EQ(error_of(file.bytes.substr(0, size)),
              "m.mdl: error: byte " + std::to_string(group + 4) + ": frame 1, pose 1 (24 + 4 x numverts = 40 bytes from byte " +
                  std::to_string(size - 39) + ") ends at byte " + std::to_string(size + 1) +
                  ", past the end of the file (the file has " + std::to_string(size) + " bytes) [malformed-statement]");
}

TEST(Mdl, ManyPosesOfManyVerticesAreOverTheOutputLimit) {
    // 65536 vertices in 65 poses: 4.2M vertices, over the 4M limit, refused before decoding.
    MdlSpec spec;
    spec.skins.push_back({false, {}, {std::vector<std::uint8_t>(32, 0)}});
    spec.texcoords.assign(65536, {});
    spec.triangles.clear();
    for (std::int32_t t = 0; t + 2 < 65536; t += 3) spec.triangles.push_back({1, {t, t + 1, t + 2}});
    spec.triangles.push_back({1, {65533, 65534, 65535}});
    for (int f = 0; f < 65; ++f) spec.frames.push_back(MdlFrame{false, {}, {MdlPose{"f", std::vector<test::MdlVertex>(65536)}}});
    EXPECT_EQ(error_of(build_mdl(spec).bytes),
              "m.mdl: error: byte 68: num_frames 65 x 65536 vertices per frame = 4259840 vertices, over the reader's limit "
              "of 4194304 [too-large]");
}

}  // namespace
}  // namespace mmm::loaders

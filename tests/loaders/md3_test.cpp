// The MD3 reader: files built byte by byte (md3_builder.hpp) decoded value by value (frames,
// surfaces, winding, axes, texcoords, normals, animations), a real Quake III model with its
// shader's image found next to it, and hostile headers and surfaces, each with its message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "md3_builder.hpp"
#include "mmm/loaders/md3.hpp"

namespace mmm::loaders {
namespace {

using test::build_md3;
using test::Md3Surface;
using test::rising_box;
using test::with_u32;

const std::filesystem::path k_data = std::filesystem::path(MMM_LOADERS_TEST_DATA).parent_path() / "md3";

/// Two surfaces (a box whose top rises, and one triangle), frames "wave1", "wave2", "idle1".
std::string animated_md3() {
    Md3Surface tri;
    tri.name = "flag";
    tri.triangles = {{0, 1, 2}};
    tri.st = {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f}};
    for (std::int16_t f = 0; f < 3; ++f) tri.frames.push_back({{0, 0, 128}, {64, 0, 128}, {0, static_cast<std::int16_t>(64 * f), 192}});
    return build_md3({"wave1", "wave2", "idle1"}, {rising_box({0, 32, 64}), tri}).bytes;
}

std::string error_of(const std::string& bytes) { return test::the_error(parse_md3(bytes, "m.md3")); }

TEST(Md3, FramesSurfacesAndAnimations) {
    const Md3Result r = parse_md3(animated_md3(), "m.md3");
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    const Md3Model& m = r.model;
    ASSERT_EQ(m.frames.size(), 3u);
    EXPECT_EQ(m.surfaces, (std::vector<std::string>{"body", "flag"}));
    EXPECT_EQ(m.shaders, (std::vector<std::string>{"", ""}));
    EXPECT_EQ(m.surface_triangles, (std::vector<std::size_t>{12, 1}));
    ASSERT_EQ(m.animations.size(), 2u);
    EXPECT_EQ(m.animations[0].name, "wave");
    EXPECT_EQ(m.animations[0].frame_count, 2u);
    EXPECT_EQ(m.animations[1].name, "idle");
    EXPECT_EQ(m.animations[1].first_frame, 2u);
    for (const Md2Frame& f : m.frames) {
        EXPECT_EQ(f.mesh.vertex_count(), 11u);  // 8 + 3: the surfaces one after another
        EXPECT_EQ(f.mesh.indices, m.frames[0].mesh.indices);
        EXPECT_EQ(f.mesh.texcoords, m.frames[0].mesh.texcoords);
        EXPECT_EQ(f.mesh.triangle_material, std::vector<std::int32_t>(13, -1));  // no shaders: GL's default
    }
    const Mesh& last = m.frames[2].mesh;
    // The flag's triangle (0, 1, 2) after the box's 8 vertices, visited as (0, 2, 1).
    EXPECT_EQ(std::vector<std::uint32_t>(last.indices.end() - 3, last.indices.end()), (std::vector<std::uint32_t>{8, 10, 9}));
    // The box's first triangle (0, 1, 3) as (0, 3, 1).
    EXPECT_EQ(std::vector<std::uint32_t>(last.indices.begin(), last.indices.begin() + 3), (std::vector<std::uint32_t>{0, 3, 1}));
    // MD3 (x, y, z) / 64 becomes (x, z, -y): flag vertex 2 of frame 2 is (0, 128, 192) / 64.
    EXPECT_EQ(last.positions[10], glm::vec3(0.0f, 3.0f, -2.0f));
    // Box corner 7 (+x, +y, top) rose by 64 / 64 in frame 2.
    EXPECT_EQ(last.positions[7], glm::vec3(1.0f, 2.0f, -1.0f));
    EXPECT_EQ(m.frames[0].mesh.positions[7], glm::vec3(1.0f, 1.0f, -1.0f));
    // (s, t) becomes (s, 1 - t).
    EXPECT_EQ(last.texcoords[0], glm::vec2(0.0f, 0.25f));
    EXPECT_EQ(last.texcoords[3], glm::vec2(1.0f, 0.75f));
    // Stored normal 0 is MD3's +Z: mmm's +Y, exactly.
    EXPECT_EQ(last.normals[0], glm::vec3(0.0f, 1.0f, 0.0f));
    const Md3Result flat = parse_md3(animated_md3(), "m.md3", Md3Options{false, "", {}, {}});
    EXPECT_EQ(flat.model.frames[2].mesh.positions[10], glm::vec3(0.0f, 2.0f, 3.0f));
}

/// Every latitude and longitude byte decodes to (cos lat sin lng, sin lat sin lng, cos lng) in
/// MD3's axes, as libm's double functions give it to within float rounding.
TEST(Md3, NormalsDecodeLatitudeAndLongitude) {
    Md3Surface s = rising_box({0});
    s.st.assign(256 * 4, {0.0f, 0.0f});
    s.frames[0].clear();
    for (std::uint32_t n = 0; n < 256 * 4; ++n) {
        const std::uint32_t lat = n % 256, lng = (n * 37) % 256;  // every latitude, 4 longitudes each
        s.frames[0].push_back(test::Md3Vertex{0, 0, 0, static_cast<std::uint16_t>(lat << 8 | lng)});
    }
    const Md3Result r = parse_md3(build_md3({"f"}, {s}).bytes, "m.md3", Md3Options{false, "", {}, {}});
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    const std::vector<glm::vec3>& normals = r.model.frames[0].mesh.normals;
    const double step = 3.14159265358979323846 / 128.0;  // 2π/256, as Quake III decodes them
    for (std::uint32_t n = 0; n < 256 * 4; ++n) {
        const double lat = (n % 256) * step, lng = ((n * 37) % 256) * step;
        const glm::vec3 want(static_cast<float>(std::cos(lat) * std::sin(lng)), static_cast<float>(std::sin(lat) * std::sin(lng)),
                             static_cast<float>(std::cos(lng)));
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(normals[n][k], want[k], 1e-7) << "normal " << n;
    }
}

TEST(Md3, AShaderIsTheSurfacesSkinFoundNextToTheModel) {
    const Md3Result r = read_md3(k_data / "watercan.md3");
    ASSERT_TRUE(r.ok()) << core::format_diagnostic(r.diagnostics.front());
    EXPECT_TRUE(r.diagnostics.empty());
    const Md3Model& m = r.model;
    ASSERT_EQ(m.frames.size(), 1u);
    EXPECT_EQ(m.shaders, (std::vector<std::string>{"models/mapobjects/kt_utilities/water_can.tga"}));
    const Mesh& mesh = m.frames[0].mesh;
    EXPECT_EQ(mesh.vertex_count(), 92u);
    EXPECT_EQ(mesh.triangle_count(), 78u);
    ASSERT_EQ(mesh.materials.size(), 1u);
    EXPECT_EQ(mesh.materials[0].name, "watercan");
    EXPECT_EQ(mesh.materials[0].map_Kd.path, (k_data / "water_can.tga").string());
    EXPECT_EQ(mesh.triangle_material, std::vector<std::int32_t>(78, 0));
    Md3Options options;
    options.skin = "other.png";
    EXPECT_EQ(read_md3(k_data / "watercan.md3", options).model.frames[0].mesh.materials[0].map_Kd.path, "other.png");
}

TEST(Md3, AMissingShaderImageIsAWarningAndWhite) {
    const Md3Result r = parse_md3(build_md3({"f"}, {rising_box({0}, "models/x/none.tga")}).bytes, "m.md3");
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r.model.frames[0].mesh.materials.empty());  // parse_md3 looks for no image
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mmm_md3_missing_shader";
    std::filesystem::create_directories(dir);
    {
        std::FILE* f = std::fopen((dir / "m.md3").string().c_str(), "wb");
        const std::string bytes = build_md3({"f"}, {rising_box({0}, "models/x/none.tga")}).bytes;
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
    }
    const Md3Result read = read_md3(dir / "m.md3");
    ASSERT_TRUE(read.ok());
    ASSERT_EQ(read.diagnostics.size(), 1u);
    EXPECT_EQ(core::format_diagnostic(read.diagnostics[0]),
              (dir / "m.md3").string() + ": warning: skin 'models/x/none.tga' not found, nor 'none.tga' next to the "
                                         "model; it renders as white [texture-missing]");
    std::filesystem::remove_all(dir);
}

TEST(Md3, HostileHeadersGiveExactErrors) {
    const std::string good = animated_md3();
    EXPECT_EQ(error_of(good.substr(0, 100)), "m.md3: error: byte 0: the file is shorter than the 108-byte MD3 header "
                                             "(the file has 100 bytes) [malformed-statement]");
    std::string b = good;
    b[3] = '2';
    EXPECT_EQ(error_of(b), "m.md3: error: byte 0: not an MD3 file (the magic number is not \"IDP3\") [wrong-format]");
    EXPECT_EQ(error_of(with_u32(good, 4, 8)), "m.md3: error: byte 4: MD3 version 8, expected 15 [wrong-format]");
    EXPECT_EQ(error_of(with_u32(good, 76, 5000)),
              "m.md3: error: byte 76: num_frames 5000 is not in 1..1024 [malformed-statement]");
    EXPECT_EQ(error_of(with_u32(good, 84, 0)),
              "m.md3: error: byte 84: num_surfaces 0 is not in 1..32 [malformed-statement]");
    EXPECT_EQ(error_of(with_u32(good, 100, static_cast<std::uint32_t>(good.size() + 1))),
              "m.md3: error: byte 100: ofs_surfaces " + std::to_string(good.size() + 1) +
                  " is outside the file (the file has " + std::to_string(good.size()) + " bytes) [malformed-statement]");
    b = good;
    std::memset(b.data() + 108 + 40, 'x', 16);  // frame 0's name
    EXPECT_EQ(error_of(b), "m.md3: error: byte 148: the name of frame 0 has no NUL within its 16 bytes [malformed-statement]");
}

TEST(Md3, HostileSurfacesGiveExactErrors) {
    const test::Md3File file = build_md3({"wave1", "wave2", "idle1"}, {rising_box({0, 32, 64})});
    const std::size_t s = file.surface_starts[0];
    EXPECT_EQ(error_of(with_u32(file.bytes, s + 72, 2)),
              "m.md3: error: byte " + std::to_string(s + 72) +
                  ": surface 0: num_frames 2 differs from the header's 3 [malformed-statement]");
    // Triangle 0's first index; the box has 8 vertices.
    EXPECT_EQ(error_of(with_u32(file.bytes, s + 108, 8)),
              "m.md3: error: byte " + std::to_string(s + 108) +
                  ": surface 0, triangle 0: vertex index 8 is out of range (num_verts 8) [index-out-of-range]");
    // Num_verts 4000: the vertices of 3 frames run past the end.
    const std::string past = "m.md3: error: byte " + std::to_string(s + 80) +
                             ": num_verts 4000 exceeds the file (4000 texture coordinates of 8 bytes from byte ";
    EXPECT_EQ(error_of(with_u32(file.bytes, s + 80, 4000)).substr(0, past.size()), past);
    EXPECT_EQ(error_of(with_u32(file.bytes, s + 80, 5000)),
              "m.md3: error: byte " + std::to_string(s + 80) + ": num_verts 5000 is not in 1..4096 [malformed-statement]");
    std::string b = file.bytes;
    b[s + 1] = 'X';
    EXPECT_EQ(error_of(b), "m.md3: error: byte " + std::to_string(s) + ": surface 0: the magic number is not \"IDP3\" [malformed-statement]");
    b = file.bytes;
    const float nan = std::nanf("");
    std::memcpy(b.data() + s + 108 + 12 * 12 + 4, &nan, 4);  // vertex 0's t
    EXPECT_EQ(error_of(b), "m.md3: error: byte " + std::to_string(s + 108 + 12 * 12 + 4) +
                               ": surface 0, vertex 0: texture coordinate is not finite [non-finite-number]");
}

TEST(Md3, TwoSurfacesChainByTheirEnds) {
    const test::Md3File file = build_md3({"f"}, {rising_box({0}), rising_box({0})});
    // Ofs_end 0: the next surface would be this one again.
    EXPECT_EQ(error_of(with_u32(file.bytes, file.surface_starts[0] + 104, 0)),
              "m.md3: error: byte " + std::to_string(file.surface_starts[0] + 104) +
                  ": surface 0: ofs_end does not lead past the surface's start [malformed-statement]");
    const Md3Result r = parse_md3(file.bytes, "m.md3");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.model.frames[0].mesh.vertex_count(), 16u);
    EXPECT_EQ(r.model.frames[0].mesh.indices[36], 8u);  // the second box's first triangle starts at vertex 8
}

}  // namespace
}  // namespace mmm::loaders

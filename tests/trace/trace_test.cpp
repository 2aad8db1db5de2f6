// `mmm trace` and raster::trace_pixel: the trace reports the very pixel the render writes.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include <glm/common.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mmm/imageio/imageio.hpp"
#include "mmm/raster/trace.hpp"
#include "mmm/scene/scene.hpp"
#include "run_mmm.hpp"

namespace {

namespace fs = std::filesystem;
using mmm::test::run_mmm;

std::vector<std::string> golden_scenes()
{
    std::vector<std::string> names;
    for (const fs::directory_entry& entry : fs::directory_iterator(MMM_GOLDEN_DIR)) {
        if (fs::is_regular_file(entry.path() / "scene.json")) names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

// SplitMix64 (Steele, Lea, Flood 2014): the same pixels on every platform, unlike the standard
// distributions, whose algorithms the library chooses.
struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next()
    {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

constexpr int k_pixels_per_scene = 20;

std::array<std::uint8_t, 4> png_pixel(const mmm::core::Image& image, int x, int y)
{
    std::array<std::uint8_t, 4> out{};
    const std::size_t p = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 4;
    // An 8-bit PNG decodes to byte / 255 exactly; * 255 and rounding gives the byte back.
    for (std::size_t c = 0; c < 4; ++c) out[c] = static_cast<std::uint8_t>(image.rgba[p + c] * 255.0f + 0.5f);
    return out;
}

class GoldenTrace : public testing::TestWithParam<std::string> {};

// For each golden scene: `mmm render` to a PNG, read back; trace_pixel at 20 pseudo-random
// pixels plus the centre must give the PNG's bytes, and `mmm trace --json` at the centre too.
TEST_P(GoldenTrace, TracedColourIsTheRenderedPixel)
{
    const std::string name = GetParam();
    const fs::path scene_file = fs::path(MMM_GOLDEN_DIR) / name / "scene.json";
    mmm::test::TempDir dir;
    const fs::path png = dir / "render.png";
    const mmm::test::RunResult render = run_mmm({"render", "--scene", scene_file.string(), "-o", png.string(), "-q"}, dir.path());
    ASSERT_EQ(render.exit_code, 0) << render.err;
    const mmm::imageio::ImageResult decoded = mmm::imageio::read_image(png);
    ASSERT_TRUE(decoded.ok());
    const mmm::core::Image& image = decoded.image;

    const mmm::scene::SceneSpecResult spec = mmm::scene::load_scene_json(scene_file);
    ASSERT_TRUE(spec.ok());
    const mmm::scene::PreparedScene prepared = mmm::scene::prepare_scene(spec.spec);
    ASSERT_TRUE(prepared.ok());
    ASSERT_EQ(prepared.scene.width, image.width);
    ASSERT_EQ(prepared.scene.height, image.height);

    SplitMix64 random{0x5EED0000u + name.size()};
    std::vector<std::array<int, 2>> pixels{{image.width / 2, image.height / 2}};
    for (int i = 0; i < k_pixels_per_scene; ++i) pixels.push_back({random.below(image.width), random.below(image.height)});
    int background = 0, covered = 0;
    for (const auto& [x, y] : pixels) {
        const mmm::raster::PixelTrace trace = mmm::raster::trace_pixel(prepared.mesh(), prepared.scene, x, y);
        ASSERT_TRUE(trace.inside);
        EXPECT_EQ(trace.rgba8, png_pixel(image, x, y)) << name << " pixel " << x << "," << y;
        (trace.winner < 0 ? background : covered) += 1;
    }
    RecordProperty("covered", covered);
    RecordProperty("background", background);

    const std::string centre = std::to_string(image.width / 2) + "," + std::to_string(image.height / 2);
    const mmm::test::RunResult traced = run_mmm({"trace", "--scene", scene_file.string(), "--pixel", centre, "--json"}, dir.path());
    ASSERT_EQ(traced.exit_code, 0) << traced.err;
    const nlohmann::json j = nlohmann::json::parse(traced.out);
    const auto bytes = png_pixel(image, image.width / 2, image.height / 2);
    EXPECT_EQ(j["rgba8"], nlohmann::json(bytes)) << name;
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenTrace, testing::ValuesIn(golden_scenes()),
                         [](const testing::TestParamInfo<std::string>& scene) { return scene.param; });

// Across the golden scenes the pixels picked above include both kinds, so the comparison above
// covers shaded pixels and the background alike.
TEST(GoldenTracePixels, IncludeBackgroundAndCoveredPixels)
{
    int background = 0, covered = 0;
    for (const std::string& name : {std::string("cube_t050"), std::string("debug_depth")}) {
        const mmm::scene::SceneSpecResult spec = mmm::scene::load_scene_json(fs::path(MMM_GOLDEN_DIR) / name / "scene.json");
        ASSERT_TRUE(spec.ok());
        const mmm::scene::PreparedScene prepared = mmm::scene::prepare_scene(spec.spec);
        SplitMix64 random{0x5EED0000u + name.size()};
        for (int i = 0; i < k_pixels_per_scene; ++i) {
            const int x = random.below(prepared.scene.width), y = random.below(prepared.scene.height);
            (mmm::raster::trace_pixel(prepared.mesh(), prepared.scene, x, y).winner < 0 ? background : covered) += 1;
        }
    }
    EXPECT_GT(background, 0);
    EXPECT_GT(covered, 0);
}

// The lighting terms a corner reports are the ones its colour was summed from: base, then per
// light (ambient + diffuse + specular) * attenuation * spot, clamped (single colour control).
TEST(TraceLighting, TermsSumToTheLitColour)
{
    for (const std::string& name : {std::string("lights_spot_cone"), std::string("cube_t050"),
                                    std::string("lights_attenuation_local_viewer")}) {
        const mmm::scene::SceneSpecResult spec = mmm::scene::load_scene_json(fs::path(MMM_GOLDEN_DIR) / name / "scene.json");
        ASSERT_TRUE(spec.ok());
        const mmm::scene::PreparedScene prepared = mmm::scene::prepare_scene(spec.spec);
        ASSERT_EQ(prepared.scene.color_control, mmm::raster::ColorControl::single_color) << name;
        const mmm::raster::PixelTrace trace =
            mmm::raster::trace_pixel(prepared.mesh(), prepared.scene, prepared.scene.width / 2, prepared.scene.height / 2);
        ASSERT_GE(trace.winner, 0) << name;
        for (const mmm::raster::TraceCorner& c : trace.winner_corners) {
            ASSERT_TRUE(c.lit);
            ASSERT_EQ(c.lights.size(), prepared.scene.lights.size());
            glm::vec3 sum = c.lighting_base;
            for (const mmm::raster::TraceLight& l : c.lights) {
                if (l.spot == 0.0f) continue;
                sum += (l.ambient_diffuse + l.specular) * (l.attenuation * l.spot);
            }
            const glm::vec3 clamped = glm::clamp(sum, glm::vec3(0.0f), glm::vec3(1.0f));
            EXPECT_EQ(clamped, glm::vec3(c.primary)) << name << " vertex " << c.vertex;
        }
    }
}

std::string expected_text(const std::string& file)
{
    const fs::path path = fs::path(MMM_TRACE_EXPECTED_DIR) / file;
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void check_against_expected(const std::string& file, const std::string& actual)
{
    if (std::getenv("MMM_UPDATE_TRACE_EXPECTED") != nullptr) {
        std::ofstream(fs::path(MMM_TRACE_EXPECTED_DIR) / file, std::ios::binary) << actual;
    }
    EXPECT_EQ(actual, expected_text(file));
}

// The text for people, whole: two triangles covering the centre of the half-morphed cube, the
// nearer one visible, two bilinear texture units.
TEST(TraceText, CubeCentreIsAsExpected)
{
    // A relative scene path (from the golden folder) keeps the files' places the same everywhere.
    const mmm::test::RunResult r = run_mmm({"trace", "--scene", "cube_t050/scene.json", "--pixel", "128,128"}, MMM_GOLDEN_DIR);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    check_against_expected("cube_t050_128_128.txt", r.out);
}

TEST(TraceText, BackgroundPixelSaysSo)
{
    const fs::path scene_file = fs::path(MMM_GOLDEN_DIR) / "cube_t050" / "scene.json";
    const mmm::test::RunResult r = run_mmm({"trace", "--scene", scene_file.string(), "--pixel", "2,2"}, MMM_GOLDEN_DIR);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "pixel (2, 2) of 256x256, debug view none\n"
                     "triangles whose bounding box holds the centre, in drawing order: 0\n"
                     "nothing is visible here: the background\n"
                     "framebuffer (0, 0, 0, 1) -> 8-bit (0, 0, 0, 255) = round(clamp(c, 0, 1) * 255)\n");
}

TEST(TraceJson, CubeCentreIsAsExpected)
{
    const mmm::test::RunResult r =
        run_mmm({"trace", "--scene", "cube_t050/scene.json", "--pixel", "128,128", "--json"}, MMM_GOLDEN_DIR);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    check_against_expected("cube_t050_128_128.json", r.out);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["winner"], 4);
    EXPECT_EQ(j["triangle"], 8);
    EXPECT_EQ(j["candidates"].size(), 8u);
}

/// Line `n` (1-based) of a text file.
std::string line_of(const fs::path& file, std::uint32_t n)
{
    std::ifstream in(file);
    std::string line;
    for (std::uint32_t i = 0; i < n && std::getline(in, line); ++i) {
    }
    return line;
}

// Each place an OBJ trace names is the statement the renderer read: the visible triangle's `f`
// line lists, at its corners, the `v`/`vt`/`vn` numbers whose lines the corners name; in both
// files of the morph.
TEST(TraceSources, ObjPlacesAreTheStatementsOfBothMorphFiles)
{
    const mmm::test::RunResult r =
        run_mmm({"trace", "--scene", "cube_t050/scene.json", "--pixel", "128,128", "--json"}, MMM_GOLDEN_DIR);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const nlohmann::json& faces = j["triangle_sources"];
    ASSERT_EQ(faces.size(), 2u);
    EXPECT_EQ(faces[0]["file"], "assets/generated/cube.obj");
    EXPECT_EQ(faces[1]["file"], "assets/generated/cube_twisted.obj");
    for (const nlohmann::json& face : faces) {
        EXPECT_EQ(face["what"], "f");
        const fs::path file = fs::path(MMM_GOLDEN_DIR) / face["file"].get<std::string>();
        const std::string f_line = line_of(file, face["line"].get<std::uint32_t>());
        ASSERT_EQ(f_line.rfind("f ", 0), 0u) << f_line;
        for (const nlohmann::json& corner : j["input_corners"]) {
            int found = 0;
            for (const nlohmann::json& place : corner["sources"]) {
                if (place["file"] != face["file"]) continue;
                const std::string what = place["what"];  // "v 17"
                const std::string keyword = what.substr(0, what.find(' '));
                const std::string statement = line_of(file, place["line"].get<std::uint32_t>());
                EXPECT_EQ(statement.rfind(keyword + " ", 0), 0u) << what << ": " << statement;
                ++found;
            }
            EXPECT_EQ(found, 3) << "v, vt and vn of vertex " << corner["vertex"];
            // The corner's v/vt/vn triple is one of the f line's corners.
            const std::string v = corner["sources"][0]["what"].get<std::string>().substr(2);
            const std::string vt = corner["sources"][1]["what"].get<std::string>().substr(3);
            const std::string vn = corner["sources"][2]["what"].get<std::string>().substr(3);
            EXPECT_NE((f_line + " ").find(" " + v + "/" + vt + "/" + vn + " "), std::string::npos) << f_line;
        }
    }
}

// An MD2 triangle names the file's triangle and the two frames it is morphed between; a glTF
// one the node, mesh and primitive by their JSON paths and the indices accessor's elements.
TEST(TraceSources, Md2AndGltfPlaces)
{
    const mmm::test::RunResult md2 =
        run_mmm({"trace", "--scene", "sydney_10to60_frame3_md2/scene.json", "--pixel", "128,128", "--json"}, MMM_GOLDEN_DIR);
    ASSERT_EQ(md2.exit_code, 0) << md2.err;
    const nlohmann::json m = nlohmann::json::parse(md2.out);
    ASSERT_FALSE(m["winner"].is_null());
    ASSERT_EQ(m["triangle_sources"].size(), 3u);
    EXPECT_EQ(m["triangle_sources"][0]["what"], "triangle " + std::to_string(m["triangle"].get<int>()));
    EXPECT_EQ(m["triangle_sources"][1]["what"], "frame 40 (run001)");
    EXPECT_EQ(m["triangle_sources"][2]["what"], "frame 41 (run002)");
    EXPECT_TRUE(m["triangle_sources"][0]["line"].is_null());
    EXPECT_EQ(m["input_corners"][0]["sources"][0]["what"].get<std::string>().rfind("vertex ", 0), 0u);

    const mmm::test::RunResult gltf =
        run_mmm({"trace", "--scene", "gltf_hierarchy_sway_f90/scene.json", "--pixel", "128,128"}, MMM_GOLDEN_DIR);
    ASSERT_EQ(gltf.exit_code, 0) << gltf.err;
    EXPECT_NE(gltf.out.find("  written at  assets/gltf-hierarchy/hierarchy.gltf: nodes[0] (Plate), meshes[0] "
                            "(Plate).primitives[0], triangle 5: indices accessor 2, elements 15 to 17\n"),
              std::string::npos)
        << gltf.out;
    EXPECT_NE(gltf.out.find("    written at  assets/gltf-hierarchy/hierarchy.gltf: nodes[0] (Plate), meshes[0] "
                            "(Plate).primitives[0], vertex 8 (POSITION accessor 0)\n"),
              std::string::npos)
        << gltf.out;
}

// --vertex N: the vertex's own trace is the corner the pixel trace showed for it.
TEST(TraceVertex, IsTheCornerThePixelTraceShows)
{
    const fs::path scene_file = fs::path(MMM_GOLDEN_DIR) / "cube_t050" / "scene.json";
    const mmm::test::RunResult pixel =
        run_mmm({"trace", "--scene", scene_file.string(), "--pixel", "128,128", "--json"}, MMM_GOLDEN_DIR);
    ASSERT_EQ(pixel.exit_code, 0) << pixel.err;
    const nlohmann::json corners = nlohmann::json::parse(pixel.out)["input_corners"];
    ASSERT_EQ(corners.size(), 3u);
    for (const nlohmann::json& corner : corners) {
        const std::string v = std::to_string(corner["vertex"].get<int>());
        const mmm::test::RunResult r = run_mmm({"trace", "--scene", scene_file.string(), "--vertex", v, "--json"}, MMM_GOLDEN_DIR);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(nlohmann::json::parse(r.out), corner) << "vertex " << v;
    }
    const mmm::test::RunResult text = run_mmm({"trace", "--scene", "cube_t050/scene.json", "--vertex", "16"}, MMM_GOLDEN_DIR);
    ASSERT_EQ(text.exit_code, 0) << text.err;
    EXPECT_EQ(text.out.rfind("vertex 16 of 24 (transform and lighting, viewport, snapping in a 256x256 image):\n"
                             "  mesh vertex 16\n"
                             "    written at  assets/generated/cube.obj:20 (v 17)\n"
                             "                assets/generated/cube.obj:44 (vt 17)\n"
                             "                assets/generated/cube.obj:68 (vn 17)\n"
                             "                assets/generated/cube_twisted.obj:20 (v 17)\n"
                             "                assets/generated/cube_twisted.obj:44 (vt 17)\n"
                             "                assets/generated/cube_twisted.obj:68 (vn 17)\n"
                             "    position    (-0.60355353, -0.5, 0.25)\n", 0), 0u) << text.out;
}

TEST(TraceVertex, OutsideTheMeshIsAUsageError)
{
    const fs::path scene_file = fs::path(MMM_GOLDEN_DIR) / "cube_t050" / "scene.json";
    const mmm::test::RunResult r = run_mmm({"trace", "--scene", scene_file.string(), "--vertex", "24"}, MMM_GOLDEN_DIR);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("mmm trace: error: vertex 24 is outside the mesh's 24 vertices [usage]\n"), std::string::npos) << r.err;
    const mmm::test::RunResult both =
        run_mmm({"trace", "--scene", scene_file.string(), "--vertex", "1", "--pixel", "1,1"}, MMM_GOLDEN_DIR);
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_EQ(both.err, "mmm trace: error: --pixel excludes --vertex [usage]\nrun 'mmm trace --help' for usage\n");
}

struct BadPixel {
    const char* pixel;
    const char* message;
};

void PrintTo(const BadPixel& bad, std::ostream* out) { *out << "--pixel " << bad.pixel; }

class TraceBadPixel : public testing::TestWithParam<BadPixel> {};

TEST_P(TraceBadPixel, IsAUsageError)
{
    const fs::path scene_file = fs::path(MMM_GOLDEN_DIR) / "cube_t050" / "scene.json";
    const mmm::test::RunResult r = run_mmm({"trace", "--scene", scene_file.string(), "--pixel", GetParam().pixel}, MMM_GOLDEN_DIR);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, std::string("mmm trace: error: ") + GetParam().message + " [usage]\nrun 'mmm trace --help' for usage\n");
}

INSTANTIATE_TEST_SUITE_P(
    Pixels, TraceBadPixel,
    testing::Values(BadPixel{"256,0", "pixel 256,0 is outside the 256x256 image"},
                    BadPixel{"0,256", "pixel 0,256 is outside the 256x256 image"},
                    BadPixel{"-1,5", "pixel -1,5 is outside the 256x256 image"},
                    BadPixel{"12", "--pixel wants X,Y (two whole numbers), not '12'"},
                    BadPixel{"1,2,3", "--pixel wants X,Y (two whole numbers), not '1,2,3'"},
                    BadPixel{"x,1", "--pixel wants X,Y (two whole numbers), not 'x,1'"}));

TEST(TraceBadInput, MissingPixelIsAUsageError)
{
    const fs::path scene_file = fs::path(MMM_GOLDEN_DIR) / "cube_t050" / "scene.json";
    const mmm::test::RunResult r = run_mmm({"trace", "--scene", scene_file.string()}, MMM_GOLDEN_DIR);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("mmm trace: error: "), std::string::npos) << r.err;
    EXPECT_EQ(r.err, "mmm trace: error: give --pixel X,Y (or --vertex N) [usage]\nrun 'mmm trace --help' for usage\n");
}

TEST(TraceBadInput, OutsideTheImageInTheLibraryIsReported)
{
    mmm::raster::Scene scene;
    scene.width = 8;
    scene.height = 4;
    const mmm::raster::DrawMesh mesh;
    EXPECT_FALSE(mmm::raster::trace_pixel(mesh, scene, 8, 0).inside);
    EXPECT_FALSE(mmm::raster::trace_pixel(mesh, scene, 0, -1).inside);
    const mmm::raster::PixelTrace inside = mmm::raster::trace_pixel(mesh, scene, 7, 3);
    EXPECT_TRUE(inside.inside);
    EXPECT_EQ(inside.winner, -1);
    EXPECT_EQ(inside.rgba8, (std::array<std::uint8_t, 4>{0, 0, 0, 255}));
}

// ---- lines and points ------------------------------------------------------------------------

/// Every pixel of a golden scene traced: the traced bytes are the rendered ones everywhere, and
/// the visible primitives of each kind counted.
struct KindCounts {
    int triangles = 0, lines = 0, points = 0, background = 0;
    std::array<int, 2> line_pixel{-1, -1}, point_pixel{-1, -1};
};
KindCounts trace_every_pixel(const std::string& name)
{
    KindCounts counts;
    const fs::path dir = fs::path(MMM_GOLDEN_DIR) / name;
    const fs::path png = fs::path(testing::TempDir()) / (name + "_every_pixel.png");
    const mmm::test::RunResult render = run_mmm({"render", "--scene", (dir / "scene.json").string(), "-o", png.string(), "-q"}, dir);
    EXPECT_EQ(render.exit_code, 0) << render.err;
    const mmm::imageio::ImageResult decoded = mmm::imageio::read_image(png);
    const mmm::scene::SceneSpecResult spec = mmm::scene::load_scene_json(dir / "scene.json");
    if (!decoded.ok() || !spec.ok()) {
        ADD_FAILURE() << name << ": render or scene unreadable";
        return counts;
    }
    const mmm::scene::PreparedScene prepared = mmm::scene::prepare_scene(spec.spec);
    const mmm::raster::DrawMesh mesh = prepared.mesh();
    int mismatches = 0;
    for (int y = 0; y < decoded.image.height; ++y) {
        for (int x = 0; x < decoded.image.width; ++x) {
            const mmm::raster::PixelTrace t = mmm::raster::trace_pixel(mesh, prepared.scene, x, y);
            if (t.rgba8 != png_pixel(decoded.image, x, y) && ++mismatches <= 5) ADD_FAILURE() << name << " pixel " << x << "," << y;
            if (t.winner < 0) {
                ++counts.background;
                continue;
            }
            const mmm::raster::TraceCandidate& c = t.candidates[static_cast<std::size_t>(t.winner)];
            if (c.kind == mmm::raster::TracePrimitive::triangle) ++counts.triangles;
            if (c.kind == mmm::raster::TracePrimitive::line && counts.lines++ == 0) counts.line_pixel = {x, y};
            if (c.kind == mmm::raster::TracePrimitive::point && counts.points++ == 0) counts.point_pixel = {x, y};
            EXPECT_EQ(t.winner_corner_count, c.corner_count);
        }
    }
    EXPECT_EQ(mismatches, 0) << name;
    return counts;
}

// The two golden scenes with lines and points, every pixel: what the trace says is visible
// gives the rendered byte, and segments and points are among the winners (the wire cube's
// edges in front and its 26 points, the glTF loop, strip and ring).
TEST(TraceLinesPoints, EveryPixelOfTheLineGoldensIsTheRenderedOne)
{
    for (const char* name : {"lines_obj_wire_cube", "lines_gltf_loop_strip_points"}) {
        const KindCounts counts = trace_every_pixel(name);
        EXPECT_GT(counts.triangles, 100) << name;
        EXPECT_GT(counts.lines, 100) << name;
        EXPECT_GT(counts.points, 5) << name;
        EXPECT_GT(counts.background, 1000) << name;
    }
}

/// `mmm trace --json` of pixel (x, y) of a golden scene.
nlohmann::json trace_json_at(const std::string& name, std::array<int, 2> pixel)
{
    const mmm::test::RunResult r = run_mmm({"trace", "--scene", name + "/scene.json", "--pixel",
                                            std::to_string(pixel[0]) + "," + std::to_string(pixel[1]), "--json"},
                                           MMM_GOLDEN_DIR);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
}

// A segment's pixel names the `l` statement it came from and its two ends' `v` statements, which
// are among the `l` line's vertices; a point's pixel its `p` statement and its one `v`.
TEST(TraceLinesPoints, ObjSegmentsAndPointsNameTheirStatements)
{
    const KindCounts counts = trace_every_pixel("lines_obj_wire_cube");
    const fs::path obj = fs::path(MMM_GOLDEN_DIR) / "assets/generated/wire_cube.obj";
    for (const auto& [kind, keyword, pixel, corners] :
         {std::tuple{"line", "l", counts.line_pixel, 2u}, std::tuple{"point", "p", counts.point_pixel, 1u}}) {
        const nlohmann::json j = trace_json_at("lines_obj_wire_cube", pixel);
        ASSERT_EQ(j["kind"], kind);
        ASSERT_EQ(j["candidates"][j["winner"].get<std::size_t>()]["kind"], kind);
        const nlohmann::json& places = j[std::string(kind).append("_sources")];
        ASSERT_EQ(places.size(), 1u);
        EXPECT_EQ(places[0]["what"], keyword);
        const std::string statement = line_of(obj, places[0]["line"].get<std::uint32_t>());
        ASSERT_EQ(statement.rfind(std::string(keyword).append(" "), 0), 0u) << statement;
        ASSERT_EQ(j["input_corners"].size(), corners);
        for (const nlohmann::json& corner : j["input_corners"]) {
            const std::string v = corner["sources"][0]["what"].get<std::string>();  // "v 25"
            ASSERT_EQ(v.rfind("v ", 0), 0u) << v;
            const std::string number = std::string(" ").append(v.substr(2)).append(" ");  // " 25 "
            EXPECT_NE(std::string(statement).append(" ").find(number), std::string::npos) << v << " in " << statement;
        }
    }
}

// In a glTF file a segment is named by its primitive and its two elements of the loop or strip,
// a point by its element.
TEST(TraceLinesPoints, GltfSegmentsAndPointsNameTheirElements)
{
    const KindCounts counts = trace_every_pixel("lines_gltf_loop_strip_points");
    const nlohmann::json line = trace_json_at("lines_gltf_loop_strip_points", counts.line_pixel);
    ASSERT_EQ(line["kind"], "line");
    const std::string segment = line["line_sources"][0]["what"];
    EXPECT_NE(segment.find(".primitives["), std::string::npos) << segment;
    EXPECT_TRUE(segment.find(" of the loop: ") != std::string::npos || segment.find(" of the strip: ") != std::string::npos)
        << segment;
    const nlohmann::json point = trace_json_at("lines_gltf_loop_strip_points", counts.point_pixel);
    ASSERT_EQ(point["kind"], "point");
    const std::string element = point["point_sources"][0]["what"];
    EXPECT_NE(element.find(", point "), std::string::npos) << element;
    EXPECT_EQ(point["input_corners"].size(), 1u);
    EXPECT_EQ(point["fragment"]["barycentric"], nlohmann::json::array({1.0, 0.0, 0.0}));
}

}  // namespace

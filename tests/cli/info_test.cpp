// `mmm info`: exact counts as text and JSON, diagnostics on stderr, exit codes.
#include <gtest/gtest.h>

#include "demo_assets.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

class Info : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override { ASSERT_EQ(cli::write_demo_assets(dir.path()), ""); }
    RunResult mmm(std::vector<std::string> args) { return run_mmm(args, dir.path()); }
};

TEST_F(Info, JsonOfTheDemoCube) {
    const RunResult r = mmm({"info", "--json", "cube.obj"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out, R"({
  "positions": 8,
  "texcoords": 4,
  "normals": 6,
  "vertices": 24,
  "triangles": 12,
  "lines": 0,
  "points": 0,
  "materials": 1,
  "material_list": [
    {
      "name": "shell",
      "diffuse": [
        1.0,
        1.0,
        1.0
      ],
      "map_Kd": "checker.png",
      "map_Kd_exists": true
    }
  ],
  "groups": 1,
  "has_colors": false,
  "warnings": []
}
)");
}

TEST_F(Info, CountsLinesAndPoints) {
    write_text(dir.path() / "wire.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nl 1 2 3 4 1\np 1 3\nf 1 2 3\n");
    const RunResult r = mmm({"info", "wire.obj"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("  triangles  1\n  lines      4\n  points     2\n"), std::string::npos) << r.out;
    const RunResult j = mmm({"info", "--json", "wire.obj"});
    EXPECT_NE(j.out.find("\"triangles\": 1,\n  \"lines\": 4,\n  \"points\": 2,"), std::string::npos) << j.out;
}

TEST_F(Info, TextOfTheDemoCube) {
    const RunResult r = mmm({"info", "cube.obj"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out,
              "cube.obj\n"
              "  positions  8\n"
              "  texcoords  4\n"
              "  normals    6\n"
              "  vertices   24 (one per distinct v/vt/vn)\n"
              "  triangles  12\n"
              "  materials  1\n"
              "    shell  Kd 1 1 1  map_Kd checker.png\n"
              "  groups     1\n"
              "  colors     no\n"
              "  warnings   0\n");
}

TEST_F(Info, AMissingTextureIsMarkedInTextAndJson) {
    // The render would warn and draw white; info says so before anyone renders.
    write_text(dir / "tri.mtl", "newmtl skin\nKd 0.5 0.25 1\nmap_Kd -s 2 2 1 face.pic\n");
    write_text(dir / "tri.obj", "mtllib tri.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl skin\nf 1 2 3\n");
    const RunResult text = mmm({"info", "tri.obj"});
    EXPECT_EQ(text.exit_code, 0);
    EXPECT_NE(text.out.find("\n  materials  1\n    skin  Kd 0.5 0.25 1  map_Kd face.pic (missing)\n  groups"),
              std::string::npos)
        << text.out;
    const RunResult json = mmm({"info", "--json", "tri.obj"});
    EXPECT_NE(json.out.find("\"map_Kd\": \"face.pic\",\n      \"map_Kd_exists\": false"), std::string::npos) << json.out;
}

TEST_F(Info, WarningsAreListedInJsonAndPrintedOnStderr) {
    // tinyobjloader's cube: quads and no normals, five materials, six groups.
    const std::string cube = (data_dir() / "tinyobjloader/cube.obj").string();
    const std::vector<core::Diagnostic> expected = loader_diagnostics(cube, dir.path());
    ASSERT_EQ(expected.size(), 2u);
    EXPECT_EQ(expected[0].code, core::DiagCode::normals_generated);
    EXPECT_EQ(expected[0].where.line, 0);
    EXPECT_EQ(expected[1].code, core::DiagCode::polygon_triangulated);
    EXPECT_EQ(expected[1].where.line, 15);
    const RunResult r = mmm({"info", "--json", cube});
    EXPECT_EQ(r.exit_code, 0);
    auto warning = [&](const core::Diagnostic& d) {
        return "    {\n      \"file\": \"" + cube + "\",\n      \"line\": " + std::to_string(d.where.line) +
               ",\n      \"message\": \"" + d.message + "\"\n    }";
    };
    auto untextured = [](const std::string& name, const std::string& diffuse) {
        return "    {\n      \"name\": \"" + name + "\",\n      \"diffuse\": [\n        " + diffuse +
               "\n      ],\n      \"map_Kd\": null,\n      \"map_Kd_exists\": false\n    }";
    };
    EXPECT_EQ(r.out, R"({
  "positions": 8,
  "texcoords": 0,
  "normals": 0,
  "vertices": 8,
  "triangles": 12,
  "lines": 0,
  "points": 0,
  "materials": 5,
  "material_list": [
)" + untextured("white", "1.0,\n        1.0,\n        1.0") + ",\n" +
                         untextured("red", "1.0,\n        0.0,\n        0.0") + ",\n" +
                         untextured("green", "0.0,\n        1.0,\n        0.0") + ",\n" +
                         untextured("blue", "0.0,\n        0.0,\n        1.0") + ",\n" +
                         untextured("light", "1.0,\n        1.0,\n        1.0") + R"(
  ],
  "groups": 6,
  "has_colors": false,
  "warnings": [
)" + warning(expected[0]) + ",\n" + warning(expected[1]) + "\n  ]\n}\n");
    EXPECT_EQ(r.err, loader_stderr(cube, dir.path()));
}

TEST_F(Info, ErrorsExitOneAndPrintNothingOnStdout) {
    write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
    const RunResult r = mmm({"info", "--json", "bad.obj"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, loader_stderr("bad.obj", dir.path()));
    const std::vector<core::Diagnostic> d = loader_diagnostics("bad.obj", dir.path());
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].code, core::DiagCode::index_out_of_range);
    EXPECT_EQ(d[0].where.line, 3);
    EXPECT_EQ(d[0].where.column, 7);
}

TEST_F(Info, MissingFile) {
    const RunResult r = mmm({"info", "nope.obj"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, loader_stderr("nope.obj", dir.path()));
    EXPECT_EQ(r.err.rfind("nope.obj: error: ", 0), 0u);
    EXPECT_NE(r.err.find("[file-unreadable]\n"), std::string::npos);
}

TEST_F(Info, NoFileIsAUsageError) {
    const RunResult r = mmm({"info"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "mmm info: error: FILE is required [usage]\nrun 'mmm info --help' for usage\n");
}

}  // namespace
}  // namespace mmm::test

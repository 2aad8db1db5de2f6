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
  "materials": 1,
  "groups": 1,
  "has_colors": false,
  "warnings": []
}
)");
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
              "  groups     1\n"
              "  colors     no\n"
              "  warnings   0\n");
}

TEST_F(Info, WarningsAreListedInJsonAndPrintedOnStderr) {
    // tinyobjloader's cube: quads and no normals, five materials, six groups.
    const std::string cube = (data_dir() / "tinyobjloader/cube.obj").string();
    const RunResult r = mmm({"info", "--json", cube});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out, R"x({
  "positions": 8,
  "texcoords": 0,
  "normals": 0,
  "vertices": 8,
  "triangles": 12,
  "materials": 5,
  "groups": 6,
  "has_colors": false,
  "warnings": [
    {
      "file": ")x" + cube + R"x(",
      "line": 0,
      "message": "the file has no normals for some faces; generated area-weighted per smoothing group"
    },
    {
      "file": ")x" + cube + R"x(",
      "line": 15,
      "message": "6 face(s) with more than 3 vertices were triangulated by ear clipping (first here)"
    }
  ]
}
)x");
    EXPECT_EQ(r.err, cube + ": warning: the file has no normals for some faces; generated area-weighted per smoothing "
                            "group [normals-generated]\n" +
                         cube + ":15:1: warning: 6 face(s) with more than 3 vertices were triangulated by ear "
                                "clipping (first here) [polygon-triangulated]\n");
}

TEST_F(Info, ErrorsExitOneAndPrintNothingOnStdout) {
    write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
    const RunResult r = mmm({"info", "--json", "bad.obj"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "bad.obj:3:7: error: vertex index 3 is out of range: 2 defined so far [index-out-of-range]\n");
}

TEST_F(Info, MissingFile) {
    const RunResult r = mmm({"info", "nope.obj"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "nope.obj: error: cannot read: no such file [file-unreadable]\n");
}

TEST_F(Info, NoFileIsAUsageError) {
    const RunResult r = mmm({"info"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "mmm info: error: FILE is required\nrun 'mmm info --help' for usage\n");
}

}  // namespace
}  // namespace mmm::test

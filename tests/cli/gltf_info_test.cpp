// `mmm info` on glTF files: the Khronos samples' counts as text and JSON, a broken file's error.
#include <gtest/gtest.h>

#include <fstream>

#include "run_mmm.hpp"

namespace mmm::test {
namespace {

const std::filesystem::path k_gltf = std::filesystem::path(MMM_CLI_DATA) / ".." / "gltf";

TEST(GltfInfo, MorphStressTestAsText) {
    const RunResult r = run_mmm({"info", "MorphStressTest.gltf"}, k_gltf / "MorphStressTest" / "glTF");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out, R"(MorphStressTest.gltf
  meshes     1
    Cube  primitives 2  vertices 1528  triangles 2412  targets 8 (Key 1, Key 2, Key 3, Key 4, Key 5, Key 6, Key 7, Key 8)
  animations 3
    Individuals  channels 1  duration 9.36667 s
    TheWave  channels 1  duration 1.96667 s
    Pulse  channels 1  duration 6.36667 s
  nodes      1
  scenes     1 (default 0)
  cameras    0
  materials  2
  images     3
  warnings   0
)");
}

TEST(GltfInfo, AnimatedMorphCubeAsJsonWithItsWarningsOnStderr) {
    const RunResult r = run_mmm({"info", "--json", "AnimatedMorphCube.gltf"}, k_gltf / "AnimatedMorphCube" / "glTF");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err,
              "AnimatedMorphCube.gltf:225:15: warning: meshes[0].primitives[0].targets[0].TANGENT: ignored (only POSITION and "
              "NORMAL deltas are read) [unsupported-statement]\n"
              "AnimatedMorphCube.gltf:230:15: warning: meshes[0].primitives[0].targets[1].TANGENT: ignored (only POSITION and "
              "NORMAL deltas are read) [unsupported-statement]\n");
    EXPECT_EQ(r.out, R"({
  "meshes": [
    {
      "name": "Cube",
      "primitives": 1,
      "vertices": 24,
      "triangles": 12,
      "lines": 0,
      "points": 0,
      "targets": 2,
      "target_names": []
    }
  ],
  "animations": [
    {
      "name": "Square",
      "channels": 1,
      "duration": 4.199997425079346
    }
  ],
  "nodes": 1,
  "scenes": 1,
  "default_scene": 0,
  "cameras": 0,
  "materials": 1,
  "images": 0,
  "warnings": 2
}
)");
}

TEST(GltfInfo, ABrokenFileIsAnErrorWithExitCode1) {
    TempDir dir;
    std::ofstream(dir.path() / "cycle.gltf")
        << R"({"asset":{"version":"2.0"},"nodes":[{"children":[1]},{"children":[0]}],"scenes":[{}]})";
    const RunResult r = run_mmm({"info", "cycle.gltf"}, dir.path());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "cycle.gltf:1:37: error: nodes[0]: the node hierarchy has a cycle through this node [malformed-statement]\n");
}

}  // namespace
}  // namespace mmm::test

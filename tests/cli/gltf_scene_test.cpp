// glTF as a scene source ("gltf" in a scene file, `mmm render A.gltf`, `mmm sequence A.gltf`):
// the exact vertices of a morphing child under a transformed parent, the moment chosen by time
// or display frame, fixed weights, the material mapping, and every refusal's message and exit code.
#include <gtest/gtest.h>

#include "mmm/imageio/imageio.hpp"
#include "mmm/scene/scene.hpp"
#include "run_mmm.hpp"
#include "scene_errors.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

/// A parent node (translation (10, 0, 0), scale 2) with a child (translation (0, 1, 0)) whose
/// triangle (0,0,0) (1,0,0) (0,1,0) has one morph target moving vertex 2 by (0, 0, 1); the
/// animation "rise" takes its weight linearly from 0 at 0 s to 1 at 1 s.
const fs::path k_dir = fs::path(MMM_CLI_DATA) / "gltf";
const fs::path k_two_nodes = k_dir / "two_nodes.gltf";

scene::SceneSpecResult parse(const std::string& gltf_fields) {
    return scene::parse_scene_json(R"({"gltf": {"file": "two_nodes.gltf")" + gltf_fields + "}}", "s.json", k_dir);
}

scene::PreparedScene prepared(const std::string& gltf_fields) {
    const scene::SceneSpecResult r = parse(gltf_fields);
    EXPECT_TRUE(r.ok()) << errors(r);
    return scene::prepare_scene(r.spec);
}

std::string diagnostics(const std::vector<core::Diagnostic>& all) {
    std::string text;
    for (const core::Diagnostic& d : all) text += core::format_diagnostic(d) + "\n";
    return text;
}

TEST(GltfScene, EveryKeyIsRead) {
    const scene::SceneSpecResult r =
        parse(R"(, "scene": 0, "animation": "rise", "time": 0.25, "display_fps": 30, "weights": [0.5], "camera": true)");
    ASSERT_TRUE(r.ok()) << errors(r);
    const auto* g = std::get_if<scene::GltfScene>(&r.spec.source);
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->path, k_two_nodes);
    EXPECT_EQ(g->scene, 0);
    EXPECT_EQ(g->animation, "rise");
    EXPECT_EQ(g->time, 0.25);
    EXPECT_EQ(g->display_fps, 30.0);
    EXPECT_EQ(g->weights, std::vector<float>{0.5f});
    EXPECT_TRUE(g->use_camera);
    EXPECT_EQ(scene::first_mesh(r.spec.source), k_two_nodes);
    const scene::FrameChoice c = scene::choose_frame(r.spec);
    EXPECT_EQ(c.keys, std::vector<fs::path>{k_two_nodes});
    EXPECT_EQ(c.from, 0u);
    EXPECT_EQ(c.to, 0u);
}

TEST(GltfScene, TheChildIsMorphedThenPlacedByParentTimesChild) {
    // Weight 0.5 at 0.5 s: vertex 2 = (0, 1, 0.5) in the child; + (0, 1, 0), × 2, + (10, 0, 0).
    const scene::PreparedScene p = prepared(R"(, "animation": "rise", "time": 0.5)");
    ASSERT_TRUE(p.ok()) << diagnostics(p.diagnostics);
    EXPECT_EQ(p.frame.positions, (std::vector<glm::vec3>{{10, 2, 0}, {12, 2, 0}, {10, 4, 1}}));
    EXPECT_EQ(p.frame.normals, (std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}));
    // glTF's v runs from the top of the image: drawn as (u, 1 - v).
    EXPECT_EQ(p.frame.texcoords, (std::vector<glm::vec2>{{0, 1}, {1, 1}, {0, 0}}));
    EXPECT_EQ(p.frame.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(GltfScene, ADisplayFrameIsItsTimeAtTheDisplayRate) {
    const scene::PreparedScene by_time = prepared(R"(, "animation": "rise", "time": 0.5)");
    const scene::PreparedScene by_frame = prepared(R"(, "animation": "rise", "frame": 30)");  // 30 / 60 s
    const scene::PreparedScene by_index = prepared(R"(, "animation": 0, "frame": 15, "display_fps": 30)");
    ASSERT_TRUE(by_frame.ok() && by_index.ok()) << diagnostics(by_frame.diagnostics) << diagnostics(by_index.diagnostics);
    EXPECT_EQ(by_frame.frame.positions, by_time.frame.positions);
    EXPECT_EQ(by_index.frame.positions, by_time.frame.positions);
}

TEST(GltfScene, WithoutAnAnimationTheRestPoseAndFixedWeightsReplaceTheAnimations) {
    const scene::PreparedScene rest = prepared("");
    ASSERT_TRUE(rest.ok()) << diagnostics(rest.diagnostics);
    EXPECT_EQ(rest.frame.positions[2], glm::vec3(10, 4, 0));
    const scene::PreparedScene fixed = prepared(R"(, "animation": "rise", "time": 1, "weights": [0.25])");
    ASSERT_TRUE(fixed.ok()) << diagnostics(fixed.diagnostics);
    EXPECT_EQ(fixed.frame.positions[2], glm::vec3(10, 4, 0.5f));
}

TEST(GltfScene, BaseColorIsDiffuseAndAmbientAndTheDefaultMaterialComesLast) {
    const scene::PreparedScene p = prepared("");
    ASSERT_TRUE(p.ok()) << diagnostics(p.diagnostics);
    ASSERT_EQ(p.scene.materials.size(), 2u);
    const raster::Material& m = p.scene.materials[0];
    EXPECT_EQ(m.diffuse, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_EQ(m.ambient, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_EQ(m.specular, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(m.shininess, 0.0f);
    EXPECT_EQ(m.texture0, -1);
    EXPECT_EQ(p.scene.materials[1].diffuse, glm::vec4(1.0f));  // glTF's default material is white
    EXPECT_EQ(p.triangle_material, std::vector<std::int32_t>{0});
}

TEST(GltfScene, OverridesNameTheGltfMaterial) {
    const scene::SceneSpecResult r = scene::parse_scene_json(
        R"({"gltf": {"file": "two_nodes.gltf"}, "materials": [{"name": "violet", "specular": [0.5, 0.5, 0.5], "shininess": 8}]})",
        "s.json", k_dir);
    ASSERT_TRUE(r.ok()) << errors(r);
    const scene::PreparedScene p = scene::prepare_scene(r.spec);
    ASSERT_TRUE(p.ok()) << diagnostics(p.diagnostics);
    EXPECT_EQ(p.scene.materials[0].specular, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    EXPECT_EQ(p.scene.materials[0].shininess, 8.0f);
    EXPECT_EQ(p.scene.materials[1].specular, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

TEST(GltfScene, EmbeddedImagesAreDecodedFromTheirBytes) {
    // Material "png" has an embedded 2x1 PNG (red, blue); "jpeg" an embedded 8x8 JPEG, the bytes
    // of embedded_green.jpg, decoded from memory by the OpenImageIO module.
    const scene::SceneSpecResult r =
        scene::parse_scene_json(R"({"gltf": {"file": "embedded_images.gltf"}})", "s.json", k_dir);
    ASSERT_TRUE(r.ok()) << errors(r);
    const scene::PreparedScene p = scene::prepare_scene(r.spec);
    ASSERT_TRUE(p.ok()) << diagnostics(p.diagnostics);
    EXPECT_EQ(diagnostics(p.diagnostics), "");
    ASSERT_EQ(p.scene.materials.size(), 3u);
    const raster::Material& png = p.scene.materials[0];
    ASSERT_GE(png.texture0, 0);
    EXPECT_EQ(png.texture1, png.texture0);
    const raster::Texture& t = *p.scene.textures[static_cast<std::size_t>(png.texture0)];
    EXPECT_EQ(t.width, 2);
    EXPECT_EQ(t.height, 1);
    // An 8-bit PNG: stored as its bytes, read as v / 255.
    EXPECT_EQ(t.rgba8, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
    EXPECT_EQ(t.texel(0), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(t.texel(1), glm::vec4(0, 0, 1, 1));
    const raster::Material& jpeg = p.scene.materials[1];
    ASSERT_GE(jpeg.texture0, 0);
    const raster::Texture& j = *p.scene.textures[static_cast<std::size_t>(jpeg.texture0)];
    const imageio::ImageResult file = imageio::read_image(k_dir / "embedded_green.jpg");
    ASSERT_TRUE(file.ok());
    ASSERT_EQ(j.width, 8);
    ASSERT_EQ(j.height, 8);
    ASSERT_EQ(j.texel_count() * 4, file.image.rgba.size());
    for (std::size_t i = 0; i < j.texel_count(); ++i) {
        const float* f = &file.image.rgba[4 * i];
        EXPECT_EQ(j.texel(i), glm::vec4(f[0], f[1], f[2], f[3])) << i;
    }
    EXPECT_GT(j.texel(0).g, j.texel(0).r + 0.4f);  // the green of #20c040, not white
}

TEST(GltfScene, AskingForTheCameraOfAFileWithoutOneWarnsAndFrames) {
    const scene::PreparedScene with = prepared(R"(, "camera": true)");
    const scene::PreparedScene without = prepared("");
    ASSERT_TRUE(with.ok()) << diagnostics(with.diagnostics);
    EXPECT_EQ(diagnostics(with.diagnostics),
              k_two_nodes.string() + ": warning: the scene has no camera node: framed as without gltf.camera [invalid-scene]\n");
    EXPECT_EQ(with.scene.camera.eye, without.scene.camera.eye);
    EXPECT_EQ(with.scene.camera.target, without.scene.camera.target);
}

TEST(GltfScene, TheFileCameraLooksDownItsNodesMinusZ) {
    // hierarchy.gltf's camera node: at (0, 1.6, 5), turned about x; yfov 0.7 rad, znear 0.5, zfar 20.
    const scene::SceneSpecResult r = scene::parse_scene_json(
        R"({"gltf": {"file": "hierarchy.gltf", "camera": true}})", "s.json", (fs::path(MMM_CLI_DATA) / ".." / ".." / ".." / "golden" / "assets" / "gltf-hierarchy").lexically_normal());
    ASSERT_TRUE(r.ok()) << errors(r);
    const scene::PreparedScene p = scene::prepare_scene(r.spec);
    ASSERT_TRUE(p.ok()) << diagnostics(p.diagnostics);
    EXPECT_EQ(p.scene.camera.eye, glm::vec3(0.0f, 1.6f, 5.0f));
    const glm::vec3 view = p.scene.camera.target - p.scene.camera.eye;
    EXPECT_EQ(view.x, 0.0f);
    EXPECT_LT(view.y, 0.0f);  // looking down at the plate
    EXPECT_LT(view.z, 0.0f);
    EXPECT_NEAR(p.scene.camera.fovy_degrees, 40.107f, 1e-3f);
    EXPECT_EQ(p.scene.camera.z_near, 0.5f);
    EXPECT_EQ(p.scene.camera.z_far, 20.0f);
}

TEST(GltfScene, BadMomentsAndWeightsAreErrorsNamingTheJsonPath) {
    const std::string file = k_two_nodes.string();
    const struct {
        const char* fields;
        std::string expected;
    } cases[] = {
        {R"(, "animation": "fall")",
         file + ": error: animations: no animation 'fall' (the file has: 'rise') [invalid-scene]\n"},
        {R"(, "animation": 3)", file + ": error: animations: no animation #3 (the file has: 'rise') [invalid-scene]\n"},
        {R"(, "animation": "rise", "frame": 61)",
         file + ": error: animations[0] ('rise'): frame 61 is past its end (1 s: frames 0 to 60 at 60 FPS) [invalid-scene]\n"},
        {R"(, "animation": "rise", "time": 1.5)",
         file + ": error: animations[0] ('rise'): time 1.5 s is past its end (1 s) [invalid-scene]\n"},
        {R"(, "frame": 2)", file + ": error: a frame or time needs an animation (the file has: 'rise') [invalid-scene]\n"},
        {R"(, "weights": [1, 2])", file + ": error: meshes[0]: has 1 morph targets, gltf.weights gives 2 [invalid-scene]\n"},
        {R"(, "scene": 4)", file + ": error: scenes: no scene 4 (the file has 1) [invalid-scene]\n"},
    };
    for (const auto& c : cases) {
        const scene::SceneSpecResult r = parse(c.fields);
        ASSERT_TRUE(r.ok()) << errors(r);
        const scene::PreparedScene p = scene::prepare_scene(r.spec);
        EXPECT_FALSE(p.ok()) << c.fields;
        EXPECT_EQ(diagnostics(p.diagnostics), c.expected) << c.fields;
    }
}

TEST(GltfScene, TheSceneKeyIsStrict) {
    const struct {
        const char* text;
        const char* expected;
    } cases[] = {
        {R"({"gltf": {"file": "a.gltf", "anim": "x"}})", "s.json:1:29: error: gltf.anim: unknown key"},
        {R"({"gltf": {"file": "a.gltf", "frame": 1, "time": 1}})", "s.json:1:41: error: gltf.time: give either frame or time, not both"},
        {R"({"gltf": {}})", "s.json:1:2: error: gltf: file is required (a .gltf or .glb path)"},
        {R"({"gltf": {"file": "a.gltf", "weights": []}})", "s.json:1:29: error: gltf.weights: expected a non-empty array of numbers"},
        {R"({"gltf": {"file": "a.gltf", "animation": -1}})", "s.json:1:29: error: gltf.animation: expected an animation name or index"},
        {R"({"mesh_a": "a.obj", "gltf": {"file": "a.gltf"}})",
         "s.json:1:2: error: mesh_a: not allowed with gltf (gltf.file and its animation say what is drawn)"},
        {R"({"md2": {"file": "a.md2"}, "gltf": {"file": "a.gltf"}})", "s.json:1:2: error: md2: give either gltf or md2, not both"},
    };
    for (const auto& c : cases) {
        const scene::SceneSpecResult r = scene::parse_scene_json(c.text, "s.json", "/s");
        EXPECT_FALSE(r.ok()) << c.text;
        const std::string all = errors(r);
        EXPECT_EQ(all.substr(0, all.find(" [")), c.expected) << all;
    }
}

// ---- the command line ----

TEST(GltfCli, RenderDrawsTheMomentTheFlagsName) {
    TempDir dir;
    const RunResult by_frame = run_mmm({"render", k_two_nodes.string(), "--animation", "rise", "--frame", "30", "--size",
                                        "32x32", "-o", (dir / "f.png").string()},
                                       dir.path());
    ASSERT_EQ(by_frame.exit_code, 0) << by_frame.err;
    EXPECT_EQ(by_frame.err, "");
    const RunResult by_time = run_mmm({"render", k_two_nodes.string(), "--animation", "rise", "--time", "0.5", "--size",
                                       "32x32", "-o", (dir / "t.png").string()},
                                      dir.path());
    ASSERT_EQ(by_time.exit_code, 0) << by_time.err;
    EXPECT_EQ(pixel_hash(dir / "f.png"), pixel_hash(dir / "t.png"));
    const RunResult rest = run_mmm({"render", k_two_nodes.string(), "--size", "32x32", "-o", (dir / "r.png").string()}, dir.path());
    ASSERT_EQ(rest.exit_code, 0) << rest.err;
    EXPECT_NE(pixel_hash(dir / "r.png"), pixel_hash(dir / "t.png"));
}

TEST(GltfCli, AnUnknownAnimationOrAFramePastTheEndFailsAndLeavesTheOldImage) {
    TempDir dir;
    write_text(dir / "old.png", "not replaced");
    const RunResult unknown = run_mmm({"render", "two_nodes.gltf", "--animation", "fall", "-o", (dir / "old.png").string()}, k_dir);
    EXPECT_EQ(unknown.exit_code, 1);
    EXPECT_EQ(unknown.out, "");
    EXPECT_EQ(unknown.err, "two_nodes.gltf: error: animations: no animation 'fall' (the file has: 'rise') [invalid-scene]\n");
    const RunResult late = run_mmm({"render", "two_nodes.gltf", "--animation", "rise", "--frame", "90", "--display-fps", "60",
                                    "-o", (dir / "old.png").string()},
                                   k_dir);
    EXPECT_EQ(late.exit_code, 1);
    EXPECT_EQ(late.err,
              "two_nodes.gltf: error: animations[0] ('rise'): frame 90 is past its end (1 s: frames 0 to 60 at 60 FPS) "
              "[invalid-scene]\n");
    EXPECT_EQ(read_text(dir / "old.png"), "not replaced");
    EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{"old.png"});
}

TEST(GltfCli, FlagsThatDoNotApplyAreUsageErrors) {
    TempDir dir;
    const std::string out = (dir / "x.png").string();
    const struct {
        std::vector<std::string> args;
        std::string first_line;
    } cases[] = {
        {{"render", k_two_nodes.string(), "--t", "0.5", "-o", out},
         "mmm render: error: --t: a glTF model plays its animation; pick the moment with --frame or --time"},
        {{"render", k_two_nodes.string(), "--animation", "rise", "--frame", "1", "--time", "1", "-o", out},
         "mmm render: error: --time: give either --frame or --time, not both"},
        {{"render", k_two_nodes.string(), k_two_nodes.string(), "-o", out},
         "mmm render: error: a glTF model has its own morph targets: give no B.obj"},
        {{"render", (k_dir / ".." / ".." / "morph" / "SimpleMorph" / "SimpleMorph_base.obj").string(), "--time", "1", "-o", out},
         "mmm render: error: --time: needs a glTF model (A.gltf, A.glb, or gltf in --scene)"},
        {{"sequence", k_two_nodes.string(), "--animation", "rise", "-o", dir.path().string()},
         "mmm sequence: error: a glTF sequence needs --display-fps (e.g. 60)"},
        {{"sequence", k_two_nodes.string(), "--display-fps", "10", "-o", dir.path().string()},
         "mmm sequence: error: a glTF sequence needs --animation (a name or index)"},
    };
    for (const auto& c : cases) {
        const RunResult r = run_mmm(c.args, dir.path());
        EXPECT_EQ(r.exit_code, 2) << c.first_line;
        EXPECT_EQ(r.err.substr(0, r.err.find('\n')), c.first_line + " [usage]");
    }
    EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{});
}

TEST(GltfCli, SequenceSamplesOnePassAtTheDisplayRate) {
    TempDir dir;
    // 1 s at 4 FPS: frames at 0, 0.25, 0.5, 0.75 and 1 s.
    const RunResult r = run_mmm({"sequence", k_two_nodes.string(), "--animation", "rise", "--display-fps", "4", "--size",
                                 "32x32", "-q", "-o", dir.path().string()},
                                dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png",
                                                               "frame_0003.png", "frame_0004.png"}));
    const RunResult half = run_mmm({"render", k_two_nodes.string(), "--animation", "rise", "--time", "0.5", "--size",
                                    "32x32", "-q", "-o", (dir / "half.png").string()},
                                   dir.path());
    ASSERT_EQ(half.exit_code, 0) << half.err;
    EXPECT_EQ(pixel_hash(dir / "frame_0002.png"), pixel_hash(dir / "half.png"));
    EXPECT_NE(pixel_hash(dir / "frame_0001.png"), pixel_hash(dir / "half.png"));
}

}  // namespace
}  // namespace mmm::test

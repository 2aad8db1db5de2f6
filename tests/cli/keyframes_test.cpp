// Keyframe scenes ("keyframes" in a scene file, `mmm render --frame`): which keys and local t a
// display frame shows at both ends (clamp and loop), that the frame is drawn exactly like the
// explicit A → B scene, one camera for every frame, and every error message.
#include <gtest/gtest.h>

#include "demo_assets.hpp"
#include "run_mmm.hpp"
#include "mmm/scene/scene.hpp"
#include "scene_errors.hpp"

namespace mmm::test {
namespace {

using scene::parse_scene_json;
using scene::SceneSpecResult;


/// Three keys k0, k1, k2 authored at 10 FPS shown at 60: six display frames per key.
std::string three_keys(const std::string& end, long frame) {
    return R"({"keyframes": {"meshes": ["k0.obj", "k1.obj", "k2.obj"], "source_fps": 10, "display_fps": 60, "end": ")" +
           end + R"(", "frame": )" + std::to_string(frame) + "}}";
}

struct Expected {
    const char* end;
    long frame;
    const char* a;
    const char* b;
    float t;
};

TEST(KeyframeScene, EachFrameResolvesToItsKeyPairAndLocalT) {
    const Expected cases[] = {
        {"clamp", 0, "k0.obj", "k1.obj", 0.0f},
        {"clamp", 1, "k0.obj", "k1.obj", 1.0f / 6.0f},  // IEEE division: the float nearest 1/6
        {"clamp", 3, "k0.obj", "k1.obj", 0.5f},
        {"clamp", 5, "k0.obj", "k1.obj", 5.0f / 6.0f},
        {"clamp", 6, "k1.obj", "k2.obj", 0.0f},  // exactly key 1, not key 0 at t = 0.99999994
        {"clamp", 11, "k1.obj", "k2.obj", 5.0f / 6.0f},
        {"clamp", 12, "k2.obj", "k2.obj", 0.0f},  // the last key, held
        {"clamp", 1000, "k2.obj", "k2.obj", 0.0f},
        {"clamp", -4, "k0.obj", "k1.obj", 0.0f},  // before the start: the first key, held
        {"loop", 12, "k2.obj", "k0.obj", 0.0f},   // after the last key: back towards the first
        {"loop", 13, "k2.obj", "k0.obj", 1.0f / 6.0f},
        {"loop", 18, "k0.obj", "k1.obj", 0.0f},   // the second time round
        {"loop", 27, "k1.obj", "k2.obj", 0.5f},
        {"loop", -1, "k2.obj", "k0.obj", 5.0f / 6.0f},  // negative frames wrap too
    };
    for (const Expected& c : cases) {
        const SceneSpecResult r = parse_scene_json(three_keys(c.end, c.frame), "s.json", "/scenes");
        ASSERT_TRUE(r.ok()) << errors(r);
        const std::string what = std::string(c.end) + " frame " + std::to_string(c.frame);
        const scene::FrameChoice choice = scene::choose_frame(r.spec);
        ASSERT_EQ(choice.keys.size(), 2u) << what;
        EXPECT_EQ(choice.keys[0], std::filesystem::path("/scenes") / c.a) << what;
        EXPECT_EQ(choice.keys[1], std::filesystem::path("/scenes") / c.b) << what;
        EXPECT_EQ(choice.from, 0u) << what;
        EXPECT_EQ(choice.to, 1u) << what;
        EXPECT_EQ(choice.t, c.t) << what;
        EXPECT_EQ(choice.blend, c.t) << what;
        EXPECT_TRUE(choice.weights.empty()) << what;
        EXPECT_FALSE(r.spec.blend.has_value()) << what;  // the dissolve follows the local t
    }
}

TEST(KeyframeScene, FrameAndEndDefaultToZeroAndClamp) {
    const SceneSpecResult r =
        parse_scene_json(R"({"keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 10, "display_fps": 25}})",
                         "s.json", "/s");
    ASSERT_TRUE(r.ok()) << errors(r);
    const auto* keyframes = std::get_if<scene::Keyframes>(&r.spec.source);
    ASSERT_NE(keyframes, nullptr);
    EXPECT_EQ(keyframes->frame, 0);
    EXPECT_EQ(keyframes->end, morph::EndMode::clamp);
    EXPECT_EQ(keyframes->source_fps, 10.0);
    EXPECT_EQ(keyframes->display_fps, 25.0);
    EXPECT_EQ(keyframes->meshes, (std::vector<std::filesystem::path>{"/s/a.obj", "/s/b.obj"}));
    const scene::FrameChoice choice = scene::choose_frame(r.spec);
    EXPECT_EQ(choice.keys, (std::vector<std::filesystem::path>{"/s/a.obj", "/s/b.obj"}));
    EXPECT_EQ(choice.t, 0.0f);
}

TEST(KeyframeScene, FractionalRatesKeepTheirDigits) {
    // 29.97 is kept as the double the JSON gives (not rounded to float), and a fractional rate
    // goes through sample_keys' double path.
    const SceneSpecResult r = parse_scene_json(
        R"({"keyframes": {"meshes": ["a.obj", "b.obj", "c.obj"], "source_fps": 10, "display_fps": 29.97, "frame": 3}})", "s.json", "/");
    ASSERT_TRUE(r.ok()) << errors(r);
    const auto& keyframes = std::get<scene::Keyframes>(r.spec.source);
    EXPECT_EQ(keyframes.display_fps, 29.97);
    const morph::KeySample s = scene::keyframe_sample(keyframes);
    EXPECT_EQ(s.key, 1u);  // key time 30 / 29.97 = 1.001
    EXPECT_EQ(scene::choose_frame(r.spec).t, s.t);
    EXPECT_GT(s.t, 0.0f);
    EXPECT_LT(s.t, 0.002f);
}

struct BadScene {
    const char* text;
    const char* expected;
};

TEST(KeyframeScene, ErrorsNameTheJsonPathAndWhereItIs) {
    const BadScene cases[] = {
        {R"({"keyframes": ["a.obj", "b.obj"]})",
         "s.json:1:2: error: keyframes: expected an object with meshes, source_fps and display_fps [invalid-scene]\n"},
        {R"({"keyframes": {"source_fps": 10, "display_fps": 60}})",
         "s.json:1:2: error: keyframes: meshes is required (at least 2 mesh paths) [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": ["a.obj"], "source_fps": 10, "display_fps": 60}})",
         "s.json:1:16: error: keyframes.meshes: expected an array of at least 2 mesh paths [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": "a.obj", "source_fps": 10, "display_fps": 60}})",
         "s.json:1:16: error: keyframes.meshes: expected an array of at least 2 mesh paths [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": ["a.obj", 7, ""], "source_fps": 10, "display_fps": 60}})",
         "s.json:1:36: error: keyframes.meshes[1]: expected a mesh path [invalid-scene]\n"
         "s.json:1:39: error: keyframes.meshes[2]: expected a mesh path [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": ["a.obj", "b.obj"], "display_fps": 60}})",
         "s.json:1:2: error: keyframes: source_fps is required (frames per second) [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 10}})",
         "s.json:1:2: error: keyframes: display_fps is required (frames per second) [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 0, "display_fps": "60"}})",
         "s.json:1:46: error: keyframes.source_fps: must be between 0.001 and 10000 [invalid-scene]\n"
         "s.json:1:63: error: keyframes.display_fps: expected a number [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 10, "display_fps": 60, "frame": 1.5}})",
         "s.json:1:83: error: keyframes.frame: expected an integer [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 10, "display_fps": 60, "frame": 2000000000}})",
         "s.json:1:83: error: keyframes.frame: must be between -1000000000 and 1000000000 [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 10, "display_fps": 60, "end": "wrap"}})",
         "s.json:1:83: error: keyframes.end: unknown value 'wrap' (expected clamp, loop) [invalid-scene]\n"},
        {R"({"keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 10, "display_fps": 60, "fps": 60}})",
         "s.json:1:83: error: keyframes.fps: unknown key [invalid-scene]\n"},
        {R"({"mesh_a": "a.obj", "t": 0.5, "keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 10, "display_fps": 60}})",
         "s.json:1:2: error: mesh_a: not allowed with keyframes (keyframes.meshes and frame choose the keys and t) [invalid-scene]\n"
         "s.json:1:21: error: t: not allowed with keyframes (keyframes.meshes and frame choose the keys and t) [invalid-scene]\n"},
        {R"({"mesh_b": "b.obj", "keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 10, "display_fps": 60}})",
         "s.json:1:2: error: mesh_b: not allowed with keyframes (keyframes.meshes and frame choose the keys and t) [invalid-scene]\n"},
        {R"({"blend_shapes": {"targets": ["k.obj"], "weights": [1]},)"
         R"( "keyframes": {"meshes": ["a.obj", "b.obj"], "source_fps": 10, "display_fps": 60}})",
         "s.json:1:2: error: blend_shapes: give either keyframes or blend_shapes, not both [invalid-scene]\n"},
    };
    for (const BadScene& c : cases) {
        const SceneSpecResult r = parse_scene_json(c.text, "s.json", "/");
        EXPECT_FALSE(r.ok()) << c.text;
        EXPECT_EQ(errors(r), c.expected) << c.text;
        EXPECT_FALSE(std::holds_alternative<scene::Keyframes>(r.spec.source)) << c.text;
    }
}

/// A folder with the demo's cube.obj and twisted.obj (same layout, different shape).
class KeyframeRender : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override {
        ASSERT_EQ(cli::write_demo_assets(dir.path()), "");
        // cube → twisted → cube, 10 → 60 FPS.
        write_text(dir / "keys.json", R"({"keyframes": {"meshes": ["cube.obj", "twisted.obj", "cube.obj"],
            "source_fps": 10, "display_fps": 60, "frame": 2}, "size": [48, 40]})");
    }
    RunResult mmm(const std::vector<std::string>& args) { return run_mmm(args, dir.path()); }
    std::string render_hash(std::vector<std::string> args) {
        for (const char* a : {"-q", "-o", "out.png"}) args.push_back(a);
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(r.err, "");
        return pixel_hash(dir / "out.png");
    }
};

TEST_F(KeyframeRender, AFrameIsDrawnExactlyLikeTheExplicitPairAtItsLocalT) {
    // Frame 2 = key 0 → key 1 at t = float(1/3) = 0.3333333432674408 (exact in decimal).
    write_text(dir / "pair.json", R"({"mesh_a": "cube.obj", "mesh_b": "twisted.obj", "t": 0.3333333432674408,
        "size": [48, 40]})");
    const std::string frame2 = render_hash({"render", "--scene", "keys.json"});
    EXPECT_EQ(frame2, render_hash({"render", "--scene", "pair.json"}));
    EXPECT_NE(frame2, render_hash({"render", "--scene", "keys.json", "--frame", "3"}));
}

TEST_F(KeyframeRender, FrameFlagOverridesTheSceneFrame) {
    // --frame 9 is key 1 → key 2 at t = 0.5: twisted → cube halfway. The keyframe scene frames
    // the first key (the cube), the explicit pair would frame twisted.obj: one fixed camera.
    const std::string frame9 =
        render_hash({"render", "--scene", "keys.json", "--frame", "9", "--eye", "2,1,3", "--target", "0,0,0"});
    EXPECT_EQ(frame9, render_hash({"render", "twisted.obj", "cube.obj", "--t", "0.5", "--eye", "2,1,3", "--target",
                                   "0,0,0", "--size", "48x40"}));
    // Past the end (clamped): the last key alone.
    EXPECT_EQ(render_hash({"render", "--scene", "keys.json", "--frame", "500", "--eye", "2,1,3"}),
              render_hash({"render", "cube.obj", "--eye", "2,1,3", "--size", "48x40"}));
}

TEST_F(KeyframeRender, FramesShareTheLoadedTexturesInsteadOfCopyingThem) {
    // The demo's cube (checker.png) and twisted cube (bricks.png): every frame of an animation
    // draws with the very texels load_assets decoded once.
    scene::SceneSpec spec;
    spec.source = scene::MorphPair{dir / "cube.obj", dir / "twisted.obj", 0.0f};
    const scene::SceneAssets assets = scene::load_assets(spec);
    ASSERT_TRUE(assets.ok());
    ASSERT_EQ(assets.scene.textures.size(), 2u);
    for (const float t : {0.0f, 0.5f, 1.0f}) {
        const scene::PreparedScene frame = scene::prepare_frame(assets, spec, 0, 1, t, t);
        ASSERT_EQ(frame.scene.textures.size(), 2u);
        for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(frame.scene.textures[i].get(), assets.scene.textures[i].get()) << t;
        EXPECT_EQ(frame.scene.blend, t);
    }
}

TEST_F(KeyframeRender, EveryFrameIsFramedOnTheFirstKey) {
    // Frame 6 draws twisted.obj (key 1) alone, but with the camera of frame 0 (the cube's sphere).
    const scene::SceneSpecResult key1 = scene::load_scene_json(dir / "keys.json");
    ASSERT_TRUE(key1.ok()) << errors(key1);
    scene::SceneSpec at6 = key1.spec, at0 = key1.spec;
    std::get<scene::Keyframes>(at6.source).frame = 6;
    std::get<scene::Keyframes>(at0.source).frame = 0;
    const scene::FrameChoice choice6 = scene::choose_frame(at6);
    ASSERT_EQ(choice6.keys[0].filename(), "twisted.obj");
    const scene::SceneAssets a6 = scene::load_assets(at6), a0 = scene::load_assets(at0);
    ASSERT_TRUE(a6.ok() && a0.ok());
    EXPECT_EQ(a6.scene.camera.eye, a0.scene.camera.eye);
    EXPECT_EQ(a6.scene.camera.target, a0.scene.camera.target);
    EXPECT_EQ(a6.scene.camera.z_near, a0.scene.camera.z_near);
    EXPECT_EQ(a6.scene.camera.z_far, a0.scene.camera.z_far);
    // The twisted mesh's own framing would be another camera.
    scene::SceneSpec alone;
    alone.source = scene::SingleMesh{choice6.keys[0], 0.0f};
    EXPECT_NE(scene::load_assets(alone).scene.camera.eye, a0.scene.camera.eye);
}

TEST_F(KeyframeRender, MismatchedKeyIsRefused) {
    write_text(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write_text(dir / "bad.json", R"({"keyframes": {"meshes": ["cube.obj", "tri.obj"], "source_fps": 10,
        "display_fps": 60, "frame": 1}})");
    const RunResult r = mmm({"render", "--scene", "bad.json", "-o", "x.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, loader_stderr("tri.obj", dir.path()) +
                         "tri.obj: error: cannot morph: cube.obj has 24 vertices, tri.obj has 3 [mesh-mismatch]\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST_F(KeyframeRender, FlagsThatWouldSayTheKeysTwiceAreUsageErrors) {
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"render", "--scene", "keys.json", "--t", "0.5", "-o", "x.png"},
         "mmm render: error: --t: the scene has keyframes; pick the frame with --frame"},
        {{"render", "cube.obj", "--frame", "2", "-o", "x.png"}, "mmm render: error: --frame: needs keyframes (a --scene with keyframes), an MD2 or a glTF model"},
        {{"render", "--scene", "keys.json", "--frame", "1.5", "-o", "x.png"},
         "mmm render: error: --frame: expected a whole number from -1000000000 to 1000000000, got '1.5'"},
        {{"render", "--scene", "keys.json", "cube.obj", "-o", "x.png"},
         "mmm render: error: the scene has keyframes: its meshes are keyframes.meshes, give no A.obj or B.obj"},
        {{"sequence", "cube.obj", "twisted.obj", "--scene", "keys.json", "-o", "seq"},
         "mmm sequence: error: the scene has keyframes: mmm sequence takes its keys from the command line"},
    };
    for (const auto& [args, first_line] : cases) {
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 2) << first_line;
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err, first_line + " [usage]\nrun '" + first_line.substr(0, first_line.find(':')) + " --help' for usage\n");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "seq"));
}

TEST_F(KeyframeRender, ABlendShapeSceneTakesItsBaseFromAButRefusesB) {
    write_text(dir / "shapes.json", R"({"blend_shapes": {"targets": ["twisted.obj"], "weights": [0.5]}, "size": [48, 40]})");
    // A.obj on the command line is the base; B.obj would be a second source beside the targets.
    const RunResult b = mmm({"render", "--scene", "shapes.json", "cube.obj", "twisted.obj", "-o", "x.png"});
    const std::string refusal = "mmm render: error: the scene has blend_shapes: its targets are blend_shapes.targets, give no B.obj";
    EXPECT_EQ(b.exit_code, 2);
    EXPECT_EQ(b.err, refusal + " [usage]\nrun 'mmm render --help' for usage\n");
    const RunResult none = mmm({"render", "--scene", "shapes.json", "-o", "x.png"});
    EXPECT_EQ(none.exit_code, 2);
    EXPECT_EQ(none.err, "mmm render: error: no mesh given (A.obj, or mesh_a in --scene) [usage]\nrun 'mmm render --help' for usage\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
    // Half way to the twisted cube: neither the cube nor the twisted cube alone.
    const std::string half = render_hash({"render", "--scene", "shapes.json", "cube.obj"});
    EXPECT_NE(half, render_hash({"render", "cube.obj", "--size", "48x40"}));
    EXPECT_NE(half, render_hash({"render", "twisted.obj", "--size", "48x40"}));
}

TEST(Md2Scene, ReadsEveryKeyAndDefaults) {
    const SceneSpecResult all = parse_scene_json(
        R"({"md2": {"file": "sydney.md2", "animation": "run", "source_fps": 5, "display_fps": 60, "frame": 7,
            "end": "loop", "normals": "area_weighted"}})", "s.json", "/s");
    ASSERT_TRUE(all.ok()) << errors(all);
    const auto* m = std::get_if<scene::Md2Keyframes>(&all.spec.source);
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->path, std::filesystem::path("/s/sydney.md2"));
    EXPECT_EQ(m->animation, "run");
    EXPECT_EQ(m->source_fps, 5.0);
    EXPECT_EQ(m->display_fps, 60.0);
    EXPECT_EQ(m->frame, 7);
    EXPECT_EQ(m->end, morph::EndMode::loop);
    EXPECT_EQ(m->normals, loaders::Md2Normals::area_weighted);
    const SceneSpecResult least = parse_scene_json(R"({"md2": {"file": "sydney.md2"}})", "s.json", "/s");
    ASSERT_TRUE(least.ok()) << errors(least);
    const auto& d = std::get<scene::Md2Keyframes>(least.spec.source);
    EXPECT_EQ(d.animation, "");
    EXPECT_EQ(d.source_fps, 10.0);
    EXPECT_EQ(d.display_fps, 10.0);
    EXPECT_EQ(d.frame, 0);
    EXPECT_EQ(d.end, morph::EndMode::clamp);
    EXPECT_EQ(d.normals, loaders::Md2Normals::table);
}

TEST(Md2Scene, ErrorsNameThePath) {
    const BadScene cases[] = {
        {R"({"md2": "sydney.md2"})", "s.json:1:2: error: md2: expected an object with file [invalid-scene]\n"},
        {R"({"md2": {"animation": "run"}})", "s.json:1:2: error: md2: file is required (an MD2 model path) [invalid-scene]\n"},
        {R"({"md2": {"file": "s.md2", "skin": "s.bmp"}})", "s.json:1:27: error: md2.skin: unknown key [invalid-scene]\n"},
        {R"({"md2": {"file": "s.md2", "normals": "smooth"}})",
         "s.json:1:27: error: md2.normals: unknown value 'smooth' (expected table, area_weighted) [invalid-scene]\n"},
        {R"({"md2": {"file": "s.md2", "animation": 3}})", "s.json:1:27: error: md2.animation: expected a string [invalid-scene]\n"},
        {R"({"mesh_a": "a.obj", "md2": {"file": "s.md2"}})",
         "s.json:1:2: error: mesh_a: not allowed with md2 (md2.file and frame choose the keys and t) [invalid-scene]\n"},
    };
    for (const BadScene& c : cases) {
        const SceneSpecResult r = parse_scene_json(c.text, "s.json", "/");
        EXPECT_FALSE(r.ok()) << c.text;
        EXPECT_EQ(errors(r), c.expected) << c.text;
    }
}

/// A folder with Sydney (198 frames; "run" is frames 40-45), and a fixed camera so that
/// animations framed on different first keys can be compared.
class Md2Render : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override {
        std::filesystem::copy_file(data_dir().parent_path() / "md2" / "sydney.md2", dir / "sydney.md2");
    }
    RunResult mmm(const std::vector<std::string>& args) { return run_mmm(args, dir.path()); }
    std::string render_hash(std::vector<std::string> args) {
        for (const char* a : {"--size", "48x64", "--eye", "60,10,40", "--target", "0,0,0", "-q", "-o", "out.png"})
            args.push_back(a);
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(r.err, "");
        return pixel_hash(dir / "out.png");
    }
};

TEST_F(Md2Render, AnAnimationsFramesAreTheFilesFrames) {
    // Frame N of "run" is frame 40 + N of the whole file, at the default 10 → 10 FPS.
    EXPECT_EQ(render_hash({"render", "sydney.md2", "--animation", "run", "--frame", "2"}),
              render_hash({"render", "sydney.md2", "--frame", "42"}));
    EXPECT_NE(render_hash({"render", "sydney.md2", "--frame", "42"}), render_hash({"render", "sydney.md2", "--frame", "43"}));
    // Clamped past its end: the last run frame (45), not the next animation.
    EXPECT_EQ(render_hash({"render", "sydney.md2", "--animation", "run", "--frame", "9"}),
              render_hash({"render", "sydney.md2", "--frame", "45"}));
}

TEST_F(Md2Render, ASceneFramePlaysBetweenKeys) {
    // 10 → 60 FPS: display frame 6 is exactly key 1; frame 3 is half way from key 0 to key 1.
    write_text(dir / "run.json", R"({"md2": {"file": "sydney.md2", "animation": "run", "display_fps": 60, "frame": 6}})");
    const std::string key1 = render_hash({"render", "--scene", "run.json"});
    EXPECT_EQ(key1, render_hash({"render", "sydney.md2", "--frame", "41"}));
    const std::string half = render_hash({"render", "--scene", "run.json", "--frame", "3"});
    EXPECT_NE(half, key1);
    EXPECT_NE(half, render_hash({"render", "sydney.md2", "--frame", "40"}));
    EXPECT_EQ(half, "2fda3eba9fa168cf");  // this renderer's exact pixels of the in-between
}

TEST_F(Md2Render, ASequencePlaysTheAnimationThroughInBetweens) {
    // run: 6 keys at 10 FPS shown at 60, clamped: 5 * 6 + 1 = 31 frames, frame 6k exactly key k.
    const RunResult r = mmm({"sequence", "sydney.md2", "--animation", "run", "--source-fps", "10", "--display-fps", "60",
                             "--size", "48x64", "--eye", "60,10,40", "--target", "0,0,0", "-q", "-o", "seq"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir / "seq")) ++files;
    EXPECT_EQ(files, 31u);
    EXPECT_TRUE(std::filesystem::exists(dir / "seq" / "frame_0030.png"));
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0006.png"), render_hash({"render", "sydney.md2", "--frame", "41"}));
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0030.png"), render_hash({"render", "sydney.md2", "--frame", "45"}));
    write_text(dir / "run.json", R"({"md2": {"file": "sydney.md2", "animation": "run", "display_fps": 60, "frame": 3}})");
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0003.png"), render_hash({"render", "--scene", "run.json"}));
    const RunResult bad = mmm({"sequence", "sydney.md2", "--animation", "walk", "--source-fps", "10", "--display-fps", "60",
                               "-q", "-o", "seq2"});
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_EQ(bad.err.substr(0, bad.err.find('(')), "sydney.md2: error: no animation 'walk' ");
    EXPECT_FALSE(std::filesystem::exists(dir / "seq2"));
}

TEST_F(Md2Render, ASceneWithAnMd2SourcePlaysTheSameSequenceByteForByte) {
    const std::vector<std::string> view = {"--size", "48x64", "--eye", "60,10,40", "--target", "0,0,0", "-q"};
    std::vector<std::string> flags = {"sequence", "sydney.md2", "--animation", "run", "--source-fps", "10",
                                      "--display-fps", "60", "-o", "by_flags"};
    flags.insert(flags.end(), view.begin(), view.end());
    ASSERT_EQ(mmm(flags).exit_code, 0);
    write_text(dir / "run.json", R"({"md2": {"file": "sydney.md2", "animation": "run", "source_fps": 10,
        "display_fps": 60, "frame": 17}})");
    std::vector<std::string> scene = {"sequence", "--scene", "run.json", "-o", "by_scene"};
    scene.insert(scene.end(), view.begin(), view.end());
    const RunResult r = mmm(scene);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // The scene's frame is not a start: the sequence plays from display frame 0, as the flags do.
    const std::vector<std::string> names = list_dir(dir / "by_flags");
    ASSERT_EQ(names.size(), 31u);
    EXPECT_EQ(list_dir(dir / "by_scene"), names);
    for (const std::string& name : names)
        EXPECT_EQ(read_text(dir / "by_scene" / name), read_text(dir / "by_flags" / name)) << name;
}

TEST_F(Md2Render, ASceneSequenceTakesItsEndAndTheFlagsOverIt) {
    const std::vector<std::string> view = {"--size", "48x64", "--eye", "60,10,40", "--target", "0,0,0", "-q"};
    // Looping, one pass is 6 keys * 6 frames = 36 frames; the last one is on the way from run006
    // back to run001 (5/6 of it), the frame `render` draws for the scene's frame 35.
    write_text(dir / "loop.json", R"({"md2": {"file": "sydney.md2", "animation": "run", "display_fps": 60, "end": "loop"}})");
    std::vector<std::string> scene = {"sequence", "--scene", "loop.json", "-o", "loop"};
    scene.insert(scene.end(), view.begin(), view.end());
    ASSERT_EQ(mmm(scene).exit_code, 0);
    ASSERT_EQ(list_dir(dir / "loop").size(), 36u);
    std::vector<std::string> last = {"render", "--scene", "loop.json", "--frame", "35", "-o", "out.png"};
    last.insert(last.end(), view.begin(), view.end());
    ASSERT_EQ(mmm(last).exit_code, 0);
    EXPECT_EQ(pixel_hash(dir / "loop" / "frame_0035.png"), pixel_hash(dir / "out.png"));
    // --display-fps, --animation and --frames replace the scene's: 2 frames per key of "pain".
    scene = {"sequence", "--scene", "loop.json", "--display-fps", "20", "--animation", "pain", "--frames", "3", "-o", "pain"};
    scene.insert(scene.end(), view.begin(), view.end());
    ASSERT_EQ(mmm(scene).exit_code, 0);
    EXPECT_EQ(list_dir(dir / "pain"), (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png"}));
    std::vector<std::string> pain = {"render", "sydney.md2", "--animation", "pain", "--frame", "1", "-o", "out.png"};
    pain.insert(pain.end(), view.begin(), view.end());
    ASSERT_EQ(mmm(pain).exit_code, 0);
    EXPECT_EQ(pixel_hash(dir / "pain" / "frame_0002.png"), pixel_hash(dir / "out.png"));
}

TEST_F(Md2Render, ASequenceNeedsMeshesOrAnMd2Scene) {
    write_text(dir / "run.json", R"({"md2": {"file": "sydney.md2", "animation": "run"}})");
    write_text(dir / "plain.json", R"({"size": [8, 8]})");
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"sequence", "-o", "seq"},
         "mmm sequence: error: no meshes given (A.obj B.obj, K0.obj K1.obj ..., A.md2, or md2 in --scene)"},
        {{"sequence", "--scene", "plain.json", "-o", "seq"},
         "mmm sequence: error: no meshes given (A.obj B.obj, K0.obj K1.obj ..., A.md2, or md2 in --scene)"},
        {{"sequence", "cube.obj", "twisted.obj", "--scene", "run.json", "-o", "seq"},
         "mmm sequence: error: the scene has an md2 model: give no meshes (mmm sequence plays the scene's model)"},
        {{"sequence", "--scene", "run.json", "--display-fps", "0", "-o", "seq"},
         "mmm sequence: error: --display-fps: must be between 0.001 and 10000, got '0'"},
    };
    for (const auto& [args, first_line] : cases) {
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 2) << first_line;
        EXPECT_EQ(r.err, first_line + " [usage]\nrun 'mmm sequence --help' for usage\n");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "seq"));
}

TEST_F(Md2Render, AnImageNamedAfterTheModelIsItsSkinUnlessTexture0IsGiven) {
    const std::vector<std::string> view = {"--frame", "41", "--size", "48x64", "--eye", "60,10,40", "--target", "0,0,0", "-q"};
    const auto render = [&](std::vector<std::string> args, const std::string& out) {
        args.insert(args.end(), view.begin(), view.end());
        args.insert(args.end(), {"-o", out});
        return mmm(args);
    };
    ASSERT_EQ(render({"render", "sydney.md2"}, "plain.png").err, "");  // no skin named, no image: untextured
    std::filesystem::copy_file(data_dir().parent_path() / "md2" / "sydney.bmp", dir / "sydney.bmp");
    const RunResult found = render({"render", "sydney.md2"}, "found.png");
    EXPECT_EQ(found.exit_code, 0);
    EXPECT_EQ(found.err, "sydney.md2: warning: names no skin; using 'sydney.bmp' next to it, the first image named after "
                         "the model (sydney.pcx, .png, .bmp, .jpg, .tga, in that order) [skin-inferred]\n");
    EXPECT_NE(pixel_hash(dir / "found.png"), pixel_hash(dir / "plain.png"));
    // A given texture0 is the skin: nothing is looked for, nothing said, and the same image
    // draws the same pixels however it was named (the skin's material, ambient 0, diffuse 1).
    const RunResult given = render({"render", "sydney.md2", "--texture0", "sydney.bmp"}, "given.png");
    EXPECT_EQ(given.exit_code, 0);
    EXPECT_EQ(given.err, "");
    EXPECT_EQ(pixel_hash(dir / "given.png"), pixel_hash(dir / "found.png"));
    write_text(dir / "cube.bmp.json", R"({"md2": {"file": "sydney.md2"}, "texture0": "cube.bmp"})");
    write_text(dir / "cube.bmp", "not an image");  // a given texture0 is read, and its problems are its own
    const RunResult scene = render({"render", "--scene", "cube.bmp.json"}, "scene.png");
    EXPECT_EQ(scene.exit_code, 1);
    EXPECT_EQ(scene.err.find("sydney.md2"), std::string::npos) << scene.err;
    EXPECT_NE(scene.err.find("cube.bmp"), std::string::npos) << scene.err;
}

TEST_F(Md2Render, UnknownAnimationListsTheNames) {
    const RunResult r = mmm({"render", "sydney.md2", "--animation", "walk", "-o", "x.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "sydney.md2: error: no animation 'walk' (the file has: stand, run, attack, pain, jump, flip, salute, "
                     "taunt, wave, point, crstnd, crwalk, crattak, crpain, crdeth, death) [invalid-scene]\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST_F(Md2Render, FlagsThatDoNotFitAModelAreUsageErrors) {
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"render", "sydney.md2", "twisted.obj", "-o", "x.png"}, "mmm render: error: an MD2 model has its own frames: give no B.obj"},
        {{"render", "sydney.md2", "--t", "0.5", "-o", "x.png"},
         "mmm render: error: --t: the scene has keyframes; pick the frame with --frame"},
        {{"render", "cube.obj", "--animation", "run", "-o", "x.png"},
         "mmm render: error: --animation: needs an MD2 or glTF model (A.md2, A.gltf, A.glb, or md2 or gltf in --scene)"},
    };
    for (const auto& [args, first_line] : cases) {
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 2) << first_line;
        EXPECT_EQ(r.err, first_line + " [usage]\nrun 'mmm render --help' for usage\n");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

}  // namespace
}  // namespace mmm::test

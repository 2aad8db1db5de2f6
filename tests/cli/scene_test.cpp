// The scene file reader (in-process): every key's type and range, JSON paths with line:column,
// paths relative to the scene file, values from the base spec kept, hostile input refused.
#include <gtest/gtest.h>

#include "mmm/scene/scene.hpp"
#include "mmm/scene/scene_writer.hpp"
#include "scene_errors.hpp"

namespace mmm::test {
namespace {

using scene::parse_scene_json;
using scene::SceneSpecResult;


SceneSpecResult parse(const std::string& text, const scene::SceneSpec& base = {}) {
    return parse_scene_json(text, "s.json", "/scenes", base);
}

TEST(SceneJson, EmptyObjectGivesTheDefaults) {
    const SceneSpecResult r = parse("{}");
    ASSERT_TRUE(r.ok()) << errors(r);
    EXPECT_EQ(r.spec.width, 512);
    EXPECT_EQ(r.spec.height, 512);
    ASSERT_TRUE(std::holds_alternative<scene::SingleMesh>(r.spec.source));
    EXPECT_EQ(std::get<scene::SingleMesh>(r.spec.source).path, std::filesystem::path());
    EXPECT_EQ(scene::source_t(r.spec.source), 0.0f);
    EXPECT_FALSE(r.spec.blend.has_value());
    EXPECT_TRUE(r.spec.lights.empty());
    EXPECT_EQ(r.spec.texture0.sampler.filter, raster::Filter::bilinear);
    EXPECT_EQ(r.spec.texture0.sampler.wrap_s, raster::Wrap::repeat);
}

TEST(SceneJson, EveryKeyIsRead) {
    const SceneSpecResult r = parse(R"({
      "mesh_a": "a.obj", "mesh_b": "/abs/b.obj", "t": 0.25, "size": [320, 200],
      "camera": {"eye": [1, 2, 3], "target": [0, 1, 0], "up": [0, 0, 1], "fovy": 30, "near": 0.5, "far": 50,
                 "frame_from": [1, 1, 1]},
      "lights": [{"direction": [0, 1, 0]},
                 {"position": [1, 2, 3], "eye_space": true, "ambient": [0.1, 0.1, 0.1], "diffuse": [1, 0, 0, 1],
                  "specular": [0, 1, 0], "spot_direction": [0, -1, 0], "spot_exponent": 8, "spot_cutoff": 30,
                  "constant_attenuation": 2, "linear_attenuation": 0.5, "quadratic_attenuation": 0.25}],
      "global_ambient": [0.1, 0.2, 0.3], "lighting": false, "local_viewer": true, "two_sided": true,
      "color_control": "separate_specular", "color_material": true,
      "texture0": "t0.png", "texture1": {"path": "t1.png", "filter": "nearest", "wrap": "clamp_to_edge", "wrap_t": "mirrored_repeat"},
      "blend": 0.75, "background": [0.5, 0.5, 0.5, 0], "threads": 3, "morph_texcoords": false,
      "cull_back_faces": true, "debug_view": "normals",
      "materials": [{"name": "shell", "diffuse": [1, 0, 0], "shininess": 64}, {"emission": [0, 0, 1, 1]}],
      "output": {"path": "out/x.exr", "pixel_type": "half", "depth": false},
      "description": "every key"
    })");
    ASSERT_TRUE(r.ok()) << errors(r);
    const scene::SceneSpec& s = r.spec;
    const auto* pair = std::get_if<scene::MorphPair>(&s.source);
    ASSERT_NE(pair, nullptr);
    EXPECT_EQ(pair->a, std::filesystem::path("/scenes/a.obj"));
    EXPECT_EQ(pair->b, std::filesystem::path("/abs/b.obj"));
    EXPECT_EQ(pair->t, 0.25f);
    EXPECT_EQ(s.width, 320);
    EXPECT_EQ(s.height, 200);
    EXPECT_EQ(*s.camera.eye, glm::vec3(1, 2, 3));
    EXPECT_EQ(*s.camera.target, glm::vec3(0, 1, 0));
    EXPECT_EQ(s.camera.up, glm::vec3(0, 0, 1));
    EXPECT_EQ(s.camera.fovy_degrees, 30.0f);
    EXPECT_EQ(*s.camera.z_near, 0.5f);
    EXPECT_EQ(*s.camera.z_far, 50.0f);
    EXPECT_EQ(s.camera.frame_from, glm::vec3(1, 1, 1));
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].position, glm::vec4(0, 1, 0, 0));
    EXPECT_FALSE(s.lights[0].eye_space);
    EXPECT_EQ(s.lights[0].diffuse, glm::vec4(1.0f));
    EXPECT_EQ(s.lights[0].ambient, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(s.lights[1].position, glm::vec4(1, 2, 3, 1));
    EXPECT_TRUE(s.lights[1].eye_space);
    EXPECT_EQ(s.lights[1].ambient, glm::vec4(0.1f, 0.1f, 0.1f, 1.0f));
    EXPECT_EQ(s.lights[1].diffuse, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(s.lights[1].specular, glm::vec4(0, 1, 0, 1));
    EXPECT_EQ(s.lights[1].spot_direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(s.lights[1].spot_exponent, 8.0f);
    EXPECT_EQ(s.lights[1].spot_cutoff_degrees, 30.0f);
    EXPECT_EQ(s.lights[1].constant_attenuation, 2.0f);
    EXPECT_EQ(s.lights[1].linear_attenuation, 0.5f);
    EXPECT_EQ(s.lights[1].quadratic_attenuation, 0.25f);
    EXPECT_EQ(s.global_ambient, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
    EXPECT_FALSE(s.lighting);
    EXPECT_TRUE(s.local_viewer);
    EXPECT_TRUE(s.two_sided);
    EXPECT_EQ(s.color_control, raster::ColorControl::separate_specular);
    EXPECT_TRUE(s.color_material);
    EXPECT_EQ(*s.texture0.path, std::filesystem::path("/scenes/t0.png"));
    EXPECT_EQ(*s.texture1.path, std::filesystem::path("/scenes/t1.png"));
    EXPECT_EQ(s.texture1.sampler.filter, raster::Filter::nearest);
    EXPECT_EQ(s.texture1.sampler.wrap_s, raster::Wrap::clamp_to_edge);
    EXPECT_EQ(s.texture1.sampler.wrap_t, raster::Wrap::mirrored_repeat);
    EXPECT_EQ(*s.blend, 0.75f);
    EXPECT_EQ(s.background, glm::vec4(0.5f, 0.5f, 0.5f, 0.0f));
    EXPECT_EQ(s.threads, 3);
    EXPECT_FALSE(s.morph_texcoords);
    EXPECT_TRUE(s.cull_back_faces);
    EXPECT_EQ(s.debug_view, raster::DebugView::normals);
    ASSERT_EQ(s.material_overrides.size(), 2u);
    EXPECT_EQ(s.material_overrides[0].name, "shell");
    EXPECT_EQ(*s.material_overrides[0].diffuse, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(*s.material_overrides[0].shininess, 64.0f);
    EXPECT_FALSE(s.material_overrides[0].ambient.has_value());
    EXPECT_EQ(s.material_overrides[1].name, "");
    EXPECT_EQ(*s.material_overrides[1].emission, glm::vec4(0, 0, 1, 1));
    EXPECT_EQ(s.output.path, std::filesystem::path("/scenes/out/x.exr"));
    EXPECT_EQ(*s.output.pixel_type, core::PixelType::half);
    EXPECT_FALSE(*s.output.depth);
}

TEST(SceneJson, KeysNotInTheFileKeepTheBaseValues) {
    scene::SceneSpec base;
    scene::set_t(base.source, 0.5f);
    base.width = 7;
    const SceneSpecResult r = parse(R"({"size": [9, 9]})", base);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(scene::source_t(r.spec.source), 0.5f);
    EXPECT_EQ(r.spec.width, 9);
}

TEST(SceneJson, MeshKeysAreLaidOverTheBaseSource) {
    scene::SceneSpec base;
    base.source = scene::SingleMesh{"/base/a.obj", 0.5f};
    // mesh_b alone turns the base's single mesh into a pair, keeping its t.
    const SceneSpecResult pair = parse(R"({"mesh_b": "b.obj"})", base);
    ASSERT_TRUE(pair.ok()) << errors(pair);
    const auto* p = std::get_if<scene::MorphPair>(&pair.spec.source);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->a, std::filesystem::path("/base/a.obj"));
    EXPECT_EQ(p->b, std::filesystem::path("/scenes/b.obj"));
    EXPECT_EQ(p->t, 0.5f);
    // blend_shapes take the base's mesh as their base.
    const SceneSpecResult shapes = parse(R"({"blend_shapes": {"targets": ["k.obj"], "weights": [1]}})", base);
    ASSERT_TRUE(shapes.ok()) << errors(shapes);
    const scene::FrameChoice c = scene::choose_frame(shapes.spec);
    EXPECT_EQ(c.keys, (std::vector<std::filesystem::path>{"/base/a.obj", "/scenes/k.obj"}));
    EXPECT_EQ(c.weights, (std::vector<float>{1.0f}));
    EXPECT_EQ(c.blend, 0.5f);
    // A single mesh morphs towards itself; the blend follows t unless given.
    const scene::FrameChoice single = scene::choose_frame(base);
    EXPECT_EQ(single.keys, (std::vector<std::filesystem::path>{"/base/a.obj"}));
    EXPECT_EQ(single.from, 0u);
    EXPECT_EQ(single.to, 0u);
    EXPECT_EQ(single.blend, 0.5f);
    base.blend = 0.25f;
    EXPECT_EQ(scene::choose_frame(base).blend, 0.25f);
}

struct BadScene {
    const char* text;
    const char* expected;
};

TEST(SceneJson, ErrorsNameTheJsonPathAndWhereItIs) {
    const BadScene cases[] = {
        {R"({"lights": [{}, {"colour": [1, 1, 1]}]})", "s.json:1:18: error: lights[1].colour: unknown key [invalid-scene]\n"},
        {"{\n  \"t\": \"half\"\n}", "s.json:2:3: error: t: expected a number [invalid-scene]\n"},
        {R"({"size": [0, 10]})", "s.json:1:2: error: size: width and height must be 1 to 16384 [invalid-scene]\n"},
        {R"({"size": [16385, 1]})", "s.json:1:2: error: size: width and height must be 1 to 16384 [invalid-scene]\n"},
        {R"({"size": [10.5, 10]})", "s.json:1:2: error: size: expected [width, height] in pixels [invalid-scene]\n"},
        {R"({"camera": {"eye": [1, 2]}})", "s.json:1:13: error: camera.eye: expected an array of 3 numbers [invalid-scene]\n"},
        {R"({"camera": {"fovy": 180}})", "s.json:1:13: error: camera.fovy: must be between 0.001 and 179 [invalid-scene]\n"},
        {R"({"camera": {"near": 10, "far": 1}})", "s.json:1:25: error: camera.far: must be greater than near [invalid-scene]\n"},
        {R"({"background": [1, 1, "red"]})", "s.json:1:23: error: background[2]: expected a number [invalid-scene]\n"},
        {R"({"blend": 1.5})", "s.json:1:2: error: blend: must be between 0 and 1 [invalid-scene]\n"},
        {R"({"threads": 2.5})", "s.json:1:2: error: threads: expected an integer [invalid-scene]\n"},
        {R"({"debug_view": "x-ray"})",
         "s.json:1:2: error: debug_view: unknown value 'x-ray' (expected none, depth, normals, uv, coverage, overdraw, "
         "wireframe, triangle_id) [invalid-scene]\n"},
        {R"({"lights": [{"direction": [0, 0, 1], "position": [0, 0, 1]}]})",
         "s.json:1:38: error: lights[0].position: give direction or position, not both [invalid-scene]\n"},
        {R"({"lights": [{"spot_cutoff": 120}]})", "s.json:1:14: error: lights[0].spot_cutoff: must be 0 to 90, or 180 (GL) [invalid-scene]\n"},
        {R"({"lights": {"direction": [0, 0, 1]}})", "s.json:1:2: error: lights: expected an array of lights [invalid-scene]\n"},
        {R"({"texture0": {"wrap": "clamp"}})",
         "s.json:1:15: error: texture0.wrap: unknown value 'clamp' (expected repeat, clamp_to_edge, mirrored_repeat) [invalid-scene]\n"},
        {R"({"output": {"pixel_type": "int16"}})",
         "s.json:1:13: error: output.pixel_type: unknown value 'int16' (expected uint8, half, float) [invalid-scene]\n"},
        {R"({"mesh_a": ""})", "s.json:1:2: error: mesh_a: empty path [invalid-scene]\n"},
        // A key spelled with escapes is placed by its decoded text ("t", "camera.fovy").
        {R"({"\u0074": "half"})", "s.json:1:2: error: t: expected a number [invalid-scene]\n"},
        {R"({"camera": {"fov\u0079": 180}})", "s.json:1:13: error: camera.fovy: must be between 0.001 and 179 [invalid-scene]\n"},
        {R"([1, 2])", "s.json: error: expected an object [invalid-scene]\n"},
        {"{\n  \"t\": 0.5,\n  \"size\": [1, 2\n}", "s.json:4:1: error: invalid JSON: syntax error while parsing array - unexpected '}'; expected ']' [invalid-scene]\n"},
        // Regression (a hand-written input to fuzz_scene before its first run): nlohmann throws out_of_range, not
        // parse_error, for a number beyond double; that escaped and terminated mmm.
        {"{\"size\": [4, 4],\n \"t\": -1e999}", "s.json:2:7: error: invalid JSON: number overflow parsing '-1e999' [invalid-scene]\n"},
    };
    for (const BadScene& c : cases) {
        const SceneSpecResult r = parse(c.text);
        EXPECT_FALSE(r.ok()) << c.text;
        EXPECT_EQ(errors(r), c.expected) << c.text;
    }
}

TEST(SceneJson, BlendShapesReadTargetsAndWeightsInOrder) {
    const SceneSpecResult r = parse(R"({"blend_shapes": {"targets": ["k1.obj", "k2.obj"], "weights": [0.5, -0.25]}})");
    ASSERT_TRUE(r.ok()) << errors(r);
    const auto* shapes = std::get_if<scene::BlendShapes>(&r.spec.source);
    ASSERT_NE(shapes, nullptr);
    ASSERT_EQ(shapes->targets.size(), 2u);
    EXPECT_EQ(shapes->targets[1].filename(), "k2.obj");
    EXPECT_EQ(shapes->weights, (std::vector<float>{0.5f, -0.25f}));
}

/// Without targets, blend_shapes draws the base file's own shapes: weights by the file's order,
/// by name (an object, read sorted by name), or none (the file's weights); the writer says the
/// same thing back.
TEST(SceneJson, BlendShapesWithoutTargetsAreTheFilesOwn) {
    const auto read = [](const std::string& text) {
        const SceneSpecResult r = parse(text);
        EXPECT_TRUE(r.ok()) << errors(r);
        const auto* shapes = std::get_if<scene::BlendShapes>(&r.spec.source);
        return shapes != nullptr ? *shapes : scene::BlendShapes{};
    };
    const scene::BlendShapes none = read(R"({"mesh_a": "m.fbx", "blend_shapes": {}})");
    EXPECT_EQ(none.base, "/scenes/m.fbx");
    EXPECT_TRUE(none.targets.empty());
    EXPECT_TRUE(none.weights.empty());
    EXPECT_TRUE(none.named_weights.empty());
    const scene::BlendShapes order = read(R"({"mesh_a": "m.fbx", "blend_shapes": {"weights": [0.5, -0.25]}})");
    EXPECT_EQ(order.weights, (std::vector<float>{0.5f, -0.25f}));
    const scene::BlendShapes named = read(R"({"mesh_a": "m.fbx", "blend_shapes": {"weights": {"smile": 0.5, "blink": 1}}})");
    EXPECT_TRUE(named.weights.empty());
    EXPECT_EQ(named.named_weights, (std::vector<std::pair<std::string, float>>{{"blink", 1.0f}, {"smile", 0.5f}}));
    for (const scene::BlendShapes& shapes : {none, order, named}) {
        scene::SceneSpec spec;
        spec.source = shapes;
        const SceneSpecResult back = parse(scene::scene_json_text(spec, "/scenes"));
        ASSERT_TRUE(back.ok()) << errors(back);
        const auto* again = std::get_if<scene::BlendShapes>(&back.spec.source);
        ASSERT_NE(again, nullptr);
        EXPECT_EQ(again->base, shapes.base);
        EXPECT_TRUE(again->targets.empty());
        EXPECT_EQ(again->weights, shapes.weights);
        EXPECT_EQ(again->named_weights, shapes.named_weights);
    }
    const SceneSpecResult bad = parse(R"({"mesh_a": "m.fbx", "blend_shapes": {"weights": 3}})");
    EXPECT_EQ(errors(bad), "s.json:1:38: error: blend_shapes.weights: expected an array of numbers (the file's shapes in order) "
                           "or an object of shape names and numbers [invalid-scene]\n");
}

TEST(SceneJson, BlendShapeErrorsNameThePath) {
    const BadScene cases[] = {
        {R"({"mesh_b": "b.obj", "blend_shapes": {"targets": ["k.obj"], "weights": [1]}})", 
         "s.json:1:21: error: blend_shapes: give either mesh_b (a morph) or blend_shapes, not both [invalid-scene]\n"},
        {R"({"blend_shapes": {"targets": ["k.obj"], "weights": [1, 2]}})", 
         "s.json:1:41: error: blend_shapes.weights: 2 weights for 1 targets: give one weight per target [invalid-scene]\n"},
        {R"({"blend_shapes": {"targets": [], "weights": []}})", 
         "s.json:1:19: error: blend_shapes.targets: expected a non-empty array of mesh paths [invalid-scene]\n"},
        {R"({"blend_shapes": {"targets": [3], "weights": ["w"]}})", 
         "s.json:1:31: error: blend_shapes.targets[0]: expected a mesh path [invalid-scene]\n"
         "s.json:1:47: error: blend_shapes.weights[0]: expected a finite number [invalid-scene]\n"},
    };
    for (const BadScene& c : cases) {
        const SceneSpecResult r = parse(c.text);
        EXPECT_FALSE(r.ok()) << c.text;
        EXPECT_EQ(errors(r), c.expected) << c.text;
    }
}

TEST(SceneJson, AllErrorsAreReportedNotJustTheFirst) {
    const SceneSpecResult r = parse(R"({"tt": 1, "size": "big", "camera": {"fov": 40}})");
    EXPECT_EQ(errors(r),
              "s.json:1:2: error: tt: unknown key [invalid-scene]\n"
              "s.json:1:11: error: size: expected [width, height] in pixels [invalid-scene]\n"
              "s.json:1:37: error: camera.fov: unknown key [invalid-scene]\n");
}

TEST(SceneJson, IgnoredKeysAreAllowedAtTheTopOnly) {
    const SceneSpecResult r = parse_scene_json(R"({"tolerance": {"fail": 0.1}})", "s.json", "/", {}, {"tolerance"});
    EXPECT_TRUE(r.ok()) << errors(r);
    const SceneSpecResult nested = parse_scene_json(R"({"camera": {"tolerance": 1}})", "s.json", "/", {}, {"tolerance"});
    EXPECT_FALSE(nested.ok());
}

TEST(SceneJson, DeepNestingIsRefusedBeforeParsing) {
    const std::string deep = "{\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
    const SceneSpecResult r = parse(deep);
    EXPECT_EQ(errors(r), "s.json:1:70: error: JSON nesting deeper than 64 [too-large]\n");
}

TEST(SceneJson, APathWithANulByteIsRefusedNotCutShort) {
    // The system would open "cube" (the name up to the NUL); the message shows the whole path's key.
    const SceneSpecResult r = parse(R"({"mesh_a": "cube\u0000.obj", "texture0": "t\u0000.png"})");
    EXPECT_EQ(errors(r),
              "s.json:1:2: error: mesh_a: the path holds a NUL byte (\\u0000), which no file name can [invalid-scene]\n"
              "s.json:1:30: error: texture0: the path holds a NUL byte (\\u0000), which no file name can [invalid-scene]\n");
}

TEST(SceneJson, ManyValuesInLittleTextAreRefusedBeforeParsing) {
    std::string flat = "{\"x\": [";
    for (int i = 0; i < 100000; ++i) flat += i == 0 ? "0" : ",0";
    flat += "]}";
    const SceneSpecResult r = parse(flat);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].code, mmm::core::DiagCode::too_large);
    EXPECT_EQ(r.diagnostics[0].message, "more JSON values than the 54098 allowed for 200008 bytes (4096 + one per 4 bytes)");
}

TEST(SceneJson, MissingFileIsUnreadable) {
    const SceneSpecResult r = scene::load_scene_json("/no/such/scene.json");
    EXPECT_EQ(errors(r), "/no/such/scene.json: error: cannot open scene file [file-unreadable]\n");
}

TEST(FrameCamera, DistanceMakesTheBoundingSphereTouchTheNarrowerFieldOfView) {
    scene::CameraSpec spec;
    spec.fovy_degrees = 90.0f;  // cot(45°) = 1 up to mmm's tan rounding: 1/sin = sqrt(2)
    const raster::Camera square = scene::frame_camera(spec, glm::vec3(1, 2, 3), 2.0f, 1.0f);
    EXPECT_EQ(square.target, glm::vec3(1, 2, 3));
    EXPECT_NEAR(square.eye.z - 3.0f, 2.0f * std::sqrt(2.0f) * 1.05f, 1e-5f);
    EXPECT_EQ(square.eye.x, 1.0f);
    // A tall image (aspect 1/2) has the narrower horizontal view: cot_x = cot_y / aspect = 2.
    const raster::Camera tall = scene::frame_camera(spec, glm::vec3(0), 1.0f, 0.5f);
    EXPECT_NEAR(tall.eye.z, std::sqrt(5.0f) * 1.05f, 1e-5f);
    EXPECT_GT(tall.z_near, 0.0f);
    EXPECT_LT(tall.z_near, tall.eye.z - 1.0f);
    EXPECT_GT(tall.z_far, tall.eye.z + 1.0f);
}

TEST(FrameCamera, GivenEyeIsKept) {
    scene::CameraSpec spec;
    spec.eye = glm::vec3(5, 0, 0);
    const raster::Camera c = scene::frame_camera(spec, glm::vec3(0, 1, 0), 1.0f, 1.0f);
    EXPECT_EQ(c.eye, glm::vec3(5, 0, 0));
    EXPECT_EQ(c.target, glm::vec3(0, 1, 0));
    EXPECT_EQ(c.z_near, 0.1f);
    EXPECT_EQ(c.z_far, 100.0f);
}

TEST(BoundingSphere, CentreOfTheBoxAndFarthestPoint) {
    const scene::BoundingSphere s = scene::bounding_sphere({{0, 0, 0}, {2, 0, 0}, {1, 3, 0}});
    EXPECT_EQ(s.centre, glm::vec3(1, 1.5f, 0));
    EXPECT_EQ(s.radius, std::sqrt(1.0f + 2.25f));
    EXPECT_EQ(scene::bounding_sphere({}).radius, 1.0f);
    EXPECT_EQ(scene::bounding_sphere({{4, 4, 4}}).radius, 1.0f);  // a point still gets a view
}

}  // namespace
}  // namespace mmm::test

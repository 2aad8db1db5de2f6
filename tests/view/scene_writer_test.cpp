// The scene writer (mmm/scene/scene_writer.hpp), which `mmm view` saves with, against the scene
// reader: every key it writes reads back to the same value, bit for bit, and writing what was
// read gives the same text.
#include <cmath>
#include <variant>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mmm/scene/scene_writer.hpp"
#include "mmm/scene/spec.hpp"
#include "view_state.hpp"

namespace {

using mmm::scene::SceneSpec;

SceneSpec read_back(const std::string& text, const std::filesystem::path& folder) {
    const mmm::scene::SceneSpecResult r = mmm::scene::parse_scene_json(text, "saved.json", folder);
    for (const auto& d : r.diagnostics) ADD_FAILURE() << mmm::core::format_diagnostic(d);
    return r.spec;
}

SceneSpec unusual_spec(const std::filesystem::path& folder) {
    SceneSpec s;
    s.source = mmm::scene::MorphPair{folder / "meshes/a.obj", folder / "b.obj", 0.1f + 0.2f};  // t not a short decimal
    s.width = 321;
    s.height = 123;
    s.camera.eye = glm::vec3(1.0f / 3.0f, -2.5f, 7.125f);
    s.camera.target = glm::vec3(0.1f, 0.2f, 0.3f);
    s.camera.up = glm::vec3(0.0f, 0.0f, 1.0f);
    s.camera.fovy_degrees = 33.3f;
    s.camera.z_near = 0.0123f;
    s.camera.z_far = 45.6f;
    mmm::raster::Light spot;
    spot.position = glm::vec4(1.0f, 2.0f, 3.0f, 1.0f);
    spot.eye_space = true;
    spot.ambient = glm::vec4(0.1f, 0.2f, 0.3f, 0.4f);
    spot.diffuse = glm::vec4(-0.5f, 0.6f, 0.7f, 1.0f);
    spot.specular = glm::vec4(0.9f, 0.8f, 0.7f, 1.0f);
    spot.spot_direction = glm::vec3(0.0f, -1.0f, 0.0f);
    spot.spot_exponent = 12.5f;
    spot.spot_cutoff_degrees = 30.0f;
    spot.constant_attenuation = 0.5f;
    spot.linear_attenuation = 0.25f;
    spot.quadratic_attenuation = 0.125f;
    s.lights = {spot, mmm::raster::Light{}};
    s.global_ambient = glm::vec4(0.3f, 0.2f, 0.1f, 1.0f);
    s.lighting = false;
    s.local_viewer = true;
    s.two_sided = true;
    s.color_control = mmm::raster::ColorControl::separate_specular;
    s.color_material = true;
    s.texture0.path = folder / "tex/a.png";
    s.texture0.sampler = {mmm::raster::Filter::trilinear, mmm::raster::Wrap::mirrored_repeat, mmm::raster::Wrap::clamp_to_edge};
    s.texture1.sampler.filter = mmm::raster::Filter::nearest;
    s.blend = 0.7f;
    s.background = glm::vec4(0.07f, 0.08f, 0.11f, 0.5f);
    s.morph_texcoords = false;
    s.cull_back_faces = true;
    s.debug_view = mmm::raster::DebugView::triangle_id;
    mmm::scene::MaterialOverride m;
    m.name = "skin";
    m.diffuse = glm::vec4(0.5f, 0.25f, 0.125f, 1.0f);
    m.shininess = 77.0f;
    s.material_overrides = {m};
    s.output.path = folder / "out.png";
    s.output.png_compression = 9;
    return s;
}

TEST(SceneWriter, EveryKeyReadsBackBitForBit) {
    const std::filesystem::path folder = "/scenes/saved";
    const SceneSpec s = unusual_spec(folder);
    const std::string text = mmm::scene::scene_json_text(s, folder);
    const SceneSpec r = read_back(text, folder);
    const auto* pair = std::get_if<mmm::scene::MorphPair>(&r.source);
    ASSERT_NE(pair, nullptr);
    const auto& want = std::get<mmm::scene::MorphPair>(s.source);
    EXPECT_EQ(pair->a, want.a);
    EXPECT_EQ(pair->b, want.b);
    EXPECT_EQ(pair->t, want.t);
    EXPECT_EQ(r.width, 321);
    EXPECT_EQ(r.height, 123);
    EXPECT_EQ(r.camera.eye, s.camera.eye);
    EXPECT_EQ(r.camera.target, s.camera.target);
    EXPECT_EQ(r.camera.up, s.camera.up);
    EXPECT_EQ(r.camera.fovy_degrees, s.camera.fovy_degrees);
    EXPECT_EQ(r.camera.z_near, s.camera.z_near);
    EXPECT_EQ(r.camera.z_far, s.camera.z_far);
    ASSERT_EQ(r.lights.size(), 2u);
    const mmm::raster::Light& a = r.lights[0];
    const mmm::raster::Light& b = s.lights[0];
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.eye_space, b.eye_space);
    EXPECT_EQ(a.ambient, b.ambient);
    EXPECT_EQ(a.diffuse, b.diffuse);
    EXPECT_EQ(a.specular, b.specular);
    EXPECT_EQ(a.spot_direction, b.spot_direction);
    EXPECT_EQ(a.spot_exponent, b.spot_exponent);
    EXPECT_EQ(a.spot_cutoff_degrees, b.spot_cutoff_degrees);
    EXPECT_EQ(a.constant_attenuation, b.constant_attenuation);
    EXPECT_EQ(a.linear_attenuation, b.linear_attenuation);
    EXPECT_EQ(a.quadratic_attenuation, b.quadratic_attenuation);
    EXPECT_EQ(r.lights[1].position, s.lights[1].position);
    EXPECT_EQ(r.global_ambient, s.global_ambient);
    EXPECT_FALSE(r.lighting);
    EXPECT_TRUE(r.local_viewer);
    EXPECT_TRUE(r.two_sided);
    EXPECT_EQ(r.color_control, mmm::raster::ColorControl::separate_specular);
    EXPECT_TRUE(r.color_material);
    EXPECT_EQ(r.texture0.path, s.texture0.path);
    EXPECT_EQ(r.texture0.sampler.filter, mmm::raster::Filter::trilinear);
    EXPECT_EQ(r.texture0.sampler.wrap_s, mmm::raster::Wrap::mirrored_repeat);
    EXPECT_EQ(r.texture0.sampler.wrap_t, mmm::raster::Wrap::clamp_to_edge);
    EXPECT_FALSE(r.texture1.path.has_value());
    EXPECT_EQ(r.texture1.sampler.filter, mmm::raster::Filter::nearest);
    EXPECT_EQ(r.blend, s.blend);
    EXPECT_EQ(r.background, s.background);
    EXPECT_FALSE(r.morph_texcoords);
    EXPECT_TRUE(r.cull_back_faces);
    EXPECT_EQ(r.debug_view, mmm::raster::DebugView::triangle_id);
    ASSERT_EQ(r.material_overrides.size(), 1u);
    EXPECT_EQ(r.material_overrides[0].name, "skin");
    EXPECT_EQ(r.material_overrides[0].diffuse, s.material_overrides[0].diffuse);
    EXPECT_EQ(r.material_overrides[0].shininess, 77.0f);
    EXPECT_FALSE(r.material_overrides[0].ambient.has_value());
    EXPECT_EQ(r.output.path, s.output.path);
    EXPECT_EQ(r.output.png_compression, 9);
    // Read and written again: the same text.
    EXPECT_EQ(mmm::scene::scene_json_text(r, folder), text);
}

TEST(SceneWriter, PathsAreRelativeToTheSceneFolder) {
    SceneSpec s;
    s.source = mmm::scene::SingleMesh{"/data/meshes/a.obj"};
    const std::string text = mmm::scene::scene_json_text(s, "/data/scenes");
    EXPECT_NE(text.find("\"mesh_a\": \"../meshes/a.obj\""), std::string::npos) << text;
}

TEST(SceneWriter, KeyframesAndBlendShapes) {
    SceneSpec k;
    mmm::scene::Keyframes keys;
    keys.meshes = {"/m/k0.obj", "/m/k1.obj", "/m/k2.obj"};
    keys.source_fps = 10;
    keys.display_fps = 60;
    keys.frame = 13;
    keys.end = mmm::morph::EndMode::loop;
    k.source = keys;
    const SceneSpec rk = read_back(mmm::scene::scene_json_text(k, "/m"), "/m");
    const auto* rkeys = std::get_if<mmm::scene::Keyframes>(&rk.source);
    ASSERT_NE(rkeys, nullptr);
    EXPECT_EQ(rkeys->meshes, keys.meshes);
    EXPECT_EQ(rkeys->frame, 13);
    EXPECT_EQ(rkeys->end, mmm::morph::EndMode::loop);
    const mmm::scene::FrameChoice want = mmm::scene::choose_frame(k), got = mmm::scene::choose_frame(rk);
    EXPECT_EQ(got.keys, want.keys);  // chosen alike: keys 2 and 0 (looping), same local t
    EXPECT_EQ(got.t, want.t);

    SceneSpec b;
    b.source = mmm::scene::BlendShapes{"/m/base.obj", {"/m/smile.obj", "/m/blink.obj"}, {0.3f, -0.7f}, 0.0f, {}};
    const SceneSpec rb = read_back(mmm::scene::scene_json_text(b, "/m"), "/m");
    const auto* shapes = std::get_if<mmm::scene::BlendShapes>(&rb.source);
    ASSERT_NE(shapes, nullptr);
    EXPECT_EQ(shapes->base, "/m/base.obj");
    EXPECT_EQ(shapes->targets, std::get<mmm::scene::BlendShapes>(b.source).targets);
    EXPECT_EQ(shapes->weights, std::get<mmm::scene::BlendShapes>(b.source).weights);
}

TEST(ViewScript, CommandsChangeTheStateAsTheWidgetsDo) {
    mmm::view::ViewState s;
    s.dirty = false;
    mmm::view::ScriptCommand set_t{1, {"set", "t", "0.25"}, {}};
    ASSERT_TRUE(mmm::view::apply_command(s, set_t));
    EXPECT_EQ(mmm::scene::source_t(s.spec.source), 0.25f);
    EXPECT_TRUE(s.dirty);
    s.dirty = false;
    ASSERT_TRUE(mmm::view::apply_command(s, set_t));
    EXPECT_FALSE(s.dirty) << "the same value again is no change";
    ASSERT_TRUE(mmm::view::apply_command(s, {2, {"debug", "uv"}, {}}));
    EXPECT_EQ(s.spec.debug_view, mmm::raster::DebugView::uv);
    ASSERT_TRUE(mmm::view::apply_command(s, {3, {"key", "S"}, {}}));
    EXPECT_TRUE(s.save_requested);
    ASSERT_TRUE(mmm::view::apply_command(s, {4, {"set", "light", "0", "off"}, {}}));
    EXPECT_TRUE(s.light_on.empty()) << "no such light: nothing changes";
    // Every light off draws one black light (an empty list would become GL_LIGHT0's white).
    const std::vector<mmm::raster::Light> lights = mmm::view::drawn_lights(s);
    ASSERT_EQ(lights.size(), 1u);
    EXPECT_EQ(lights[0].diffuse, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(lights[0].specular, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

TEST(ViewScript, OrbitKeepsTheDistanceAndStopsShortOfThePole) {
    mmm::view::ViewState s;
    s.camera.eye = glm::vec3(0.0f, 0.0f, 5.0f);
    mmm::view::orbit(s, 90.0f, 0.0f);
    EXPECT_NEAR(s.camera.eye.x, 5.0f, 1e-5f);
    EXPECT_NEAR(s.camera.eye.z, 0.0f, 1e-5f);
    mmm::view::orbit(s, 0.0f, 200.0f);  // past the pole: 1 degree short of it
    EXPECT_NEAR(glm::length(s.camera.eye), 5.0f, 1e-4f);
    EXPECT_NEAR(s.camera.eye.y, 5.0f * std::cos(glm::radians(1.0f)), 1e-4f);
    EXPECT_TRUE(s.camera_moved);
}

}  // namespace

TEST(ViewScript, DroppedFilesOpenAMeshThenItsMorphTargetAndModelsPlayTheirFrames) {
    mmm::view::ViewState s;
    s.camera_moved = true;
    s.dirty = false;
    ASSERT_TRUE(mmm::view::apply_command(s, {1, {"drop", "/m/a.obj"}, {}}));
    const auto* single = std::get_if<mmm::scene::SingleMesh>(&s.spec.source);
    ASSERT_NE(single, nullptr);
    EXPECT_EQ(single->path, "/m/a.obj");
    EXPECT_TRUE(s.dirty);
    EXPECT_FALSE(s.camera_moved) << "a new mesh is framed anew";
    ASSERT_TRUE(mmm::view::apply_command(s, {2, {"drop", "/m/b.obj"}, {}}));
    const auto* pair = std::get_if<mmm::scene::MorphPair>(&s.spec.source);
    ASSERT_NE(pair, nullptr);
    EXPECT_EQ(pair->a, "/m/a.obj");
    EXPECT_EQ(pair->b, "/m/b.obj");
    ASSERT_TRUE(mmm::view::apply_command(s, {3, {"drop", "/m/c.obj"}, {}}));
    ASSERT_NE(std::get_if<mmm::scene::SingleMesh>(&s.spec.source), nullptr) << "a third file starts again";
    ASSERT_TRUE(mmm::view::apply_command(s, {4, {"drop", "/m/sydney.MD2"}, {}}));
    const auto* md2 = std::get_if<mmm::scene::Md2Keyframes>(&s.spec.source);
    ASSERT_NE(md2, nullptr);
    EXPECT_EQ(md2->path, "/m/sydney.MD2");
}

namespace {

// Regression: an MD2 animation named with a Latin-1 byte (from the frame names of the file) made
// the save throw nlohmann's type_error.316 and abort after the PNG was written. JSON carries only
// UTF-8: the byte becomes U+FFFD, and the scene is written.
TEST(SceneWriter, ANameThatIsNotUtf8IsWrittenWithTheReplacementCharacter) {
    SceneSpec s;
    mmm::scene::Md2Keyframes md2;
    md2.path = "/m/s\xff.md2";
    md2.animation = "st\xe9nd";
    s.source = md2;
    std::string text;
    ASSERT_NO_THROW(text = mmm::scene::scene_json_text(s, "/m"));
    EXPECT_NE(text.find("\"st\xef\xbf\xbdnd\""), std::string::npos) << text;
    EXPECT_NE(text.find("s\xef\xbf\xbd.md2"), std::string::npos) << text;
    EXPECT_TRUE(nlohmann::json::accept(text));
}

}  // namespace

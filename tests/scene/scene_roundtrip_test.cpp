// The scene format in both directions: every golden scene read, written (scene_json_text) and
// read again gives the same SceneSpec, field by field, and what the writer wrote passes the
// reader's strict checks with no message at all. A field the writer forgets, a key it spells
// differently from the reader, or an enum name missing from names.hpp fails here.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "mmm/scene/scene_writer.hpp"
#include "mmm/scene/spec.hpp"

namespace {

namespace fs = std::filesystem;
using mmm::scene::SceneSpec;

/// The scene files of the golden suite: every golden/**/scene.json.
std::vector<fs::path> golden_scenes() {
    std::vector<fs::path> scenes;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(MMM_GOLDEN_DIR)) {
        if (entry.is_regular_file() && entry.path().filename() == "scene.json") scenes.push_back(entry.path());
    }
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

/// The names of the fields in which two specs differ. Paths count as the same when they name
/// the same place (the writer makes them relative and normal: "d/./a.obj" comes back "d/a.obj").
/// Not compared: `limits` and `output.force`, which only flags set (a scene file cannot).
class Differences {
public:
    template <typename T>
    void field(const char* name, const T& a, const T& b) {
        if (!(a == b)) names_.push_back(name);
    }
    void path(const char* name, const fs::path& a, const fs::path& b) {
        if (a.lexically_normal() != b.lexically_normal()) names_.push_back(name);
    }
    void path(const char* name, const std::optional<fs::path>& a, const std::optional<fs::path>& b) {
        if (a.has_value() != b.has_value() || (a && a->lexically_normal() != b->lexically_normal())) names_.push_back(name);
    }
    void paths(const char* name, const std::vector<fs::path>& a, const std::vector<fs::path>& b) {
        bool same = a.size() == b.size();
        for (std::size_t i = 0; same && i < a.size(); ++i) same = a[i].lexically_normal() == b[i].lexically_normal();
        if (!same) names_.push_back(name);
    }
    const std::vector<std::string>& names() const { return names_; }

private:
    std::vector<std::string> names_;
};

void compare_alternative(Differences& d, const mmm::scene::SingleMesh& x, const mmm::scene::SingleMesh& y) {
    d.path("source.path", x.path, y.path);
    d.field("source.t", x.t, y.t);
}

void compare_alternative(Differences& d, const mmm::scene::MorphPair& x, const mmm::scene::MorphPair& y) {
    d.path("source.a", x.a, y.a);
    d.path("source.b", x.b, y.b);
    d.field("source.t", x.t, y.t);
}

void compare_alternative(Differences& d, const mmm::scene::Keyframes& x, const mmm::scene::Keyframes& y) {
    d.paths("source.meshes", x.meshes, y.meshes);
    d.field("source.source_fps", x.source_fps, y.source_fps);
    d.field("source.display_fps", x.display_fps, y.display_fps);
    d.field("source.frame", x.frame, y.frame);
    d.field("source.end", x.end, y.end);
}

void compare_alternative(Differences& d, const mmm::scene::BlendShapes& x, const mmm::scene::BlendShapes& y) {
    d.path("source.base", x.base, y.base);
    d.paths("source.targets", x.targets, y.targets);
    d.field("source.weights", x.weights, y.weights);
    d.field("source.t", x.t, y.t);
}

void compare_alternative(Differences& d, const mmm::scene::Md2Keyframes& x, const mmm::scene::Md2Keyframes& y) {
    d.path("source.path", x.path, y.path);
    d.field("source.animation", x.animation, y.animation);
    d.field("source.source_fps", x.source_fps, y.source_fps);
    d.field("source.display_fps", x.display_fps, y.display_fps);
    d.field("source.frame", x.frame, y.frame);
    d.field("source.end", x.end, y.end);
    d.field("source.normals", x.normals, y.normals);
    d.path("source.palette", x.palette, y.palette);
}

void compare_alternative(Differences& d, const mmm::scene::GltfScene& x, const mmm::scene::GltfScene& y) {
    d.path("source.path", x.path, y.path);
    d.field("source.scene", x.scene, y.scene);
    d.field("source.animation", x.animation, y.animation);
    d.field("source.time", x.time, y.time);
    d.field("source.frame", x.frame, y.frame);
    d.field("source.display_fps", x.display_fps, y.display_fps);
    d.field("source.weights", x.weights, y.weights);
    d.field("source.use_camera", x.use_camera, y.use_camera);
}

void compare_source(Differences& d, const mmm::scene::AnimationSource& a, const mmm::scene::AnimationSource& b) {
    d.field("source (alternative)", a.index(), b.index());
    if (a.index() != b.index()) return;
    std::visit([&](const auto& x) { compare_alternative(d, x, std::get<std::decay_t<decltype(x)>>(b)); }, a);
}

void compare_camera(Differences& d, const mmm::scene::CameraSpec& a, const mmm::scene::CameraSpec& b) {
    d.field("camera.eye", a.eye, b.eye);
    d.field("camera.target", a.target, b.target);
    d.field("camera.up", a.up, b.up);
    d.field("camera.fovy_degrees", a.fovy_degrees, b.fovy_degrees);
    d.field("camera.z_near", a.z_near, b.z_near);
    d.field("camera.z_far", a.z_far, b.z_far);
    d.field("camera.frame_from", a.frame_from, b.frame_from);
}

void compare_lights(Differences& d, const std::vector<mmm::raster::Light>& a, const std::vector<mmm::raster::Light>& b) {
    d.field("lights.size", a.size(), b.size());
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        d.field("lights[].position", a[i].position, b[i].position);
        d.field("lights[].eye_space", a[i].eye_space, b[i].eye_space);
        d.field("lights[].ambient", a[i].ambient, b[i].ambient);
        d.field("lights[].diffuse", a[i].diffuse, b[i].diffuse);
        d.field("lights[].specular", a[i].specular, b[i].specular);
        d.field("lights[].spot_direction", a[i].spot_direction, b[i].spot_direction);
        d.field("lights[].spot_exponent", a[i].spot_exponent, b[i].spot_exponent);
        d.field("lights[].spot_cutoff_degrees", a[i].spot_cutoff_degrees, b[i].spot_cutoff_degrees);
        d.field("lights[].constant_attenuation", a[i].constant_attenuation, b[i].constant_attenuation);
        d.field("lights[].linear_attenuation", a[i].linear_attenuation, b[i].linear_attenuation);
        d.field("lights[].quadratic_attenuation", a[i].quadratic_attenuation, b[i].quadratic_attenuation);
    }
}

void compare_texture(Differences& d, const char* unit, const mmm::scene::TextureUnitSpec& a,
                     const mmm::scene::TextureUnitSpec& b) {
    d.path(unit, a.path, b.path);
    d.field(unit, a.sampler.filter, b.sampler.filter);
    d.field(unit, a.sampler.wrap_s, b.sampler.wrap_s);
    d.field(unit, a.sampler.wrap_t, b.sampler.wrap_t);
}

void compare_materials(Differences& d, const std::vector<mmm::scene::MaterialOverride>& a,
                       const std::vector<mmm::scene::MaterialOverride>& b) {
    d.field("materials.size", a.size(), b.size());
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        d.field("materials[].name", a[i].name, b[i].name);
        d.field("materials[].ambient", a[i].ambient, b[i].ambient);
        d.field("materials[].diffuse", a[i].diffuse, b[i].diffuse);
        d.field("materials[].specular", a[i].specular, b[i].specular);
        d.field("materials[].emission", a[i].emission, b[i].emission);
        d.field("materials[].shininess", a[i].shininess, b[i].shininess);
    }
}

std::vector<std::string> differences(const SceneSpec& a, const SceneSpec& b) {
    Differences d;
    compare_source(d, a.source, b.source);
    d.field("width", a.width, b.width);
    d.field("height", a.height, b.height);
    compare_camera(d, a.camera, b.camera);
    compare_lights(d, a.lights, b.lights);
    d.field("global_ambient", a.global_ambient, b.global_ambient);
    d.field("lighting", a.lighting, b.lighting);
    d.field("local_viewer", a.local_viewer, b.local_viewer);
    d.field("two_sided", a.two_sided, b.two_sided);
    d.field("color_control", a.color_control, b.color_control);
    d.field("color_material", a.color_material, b.color_material);
    compare_texture(d, "texture0", a.texture0, b.texture0);
    compare_texture(d, "texture1", a.texture1, b.texture1);
    d.field("blend", a.blend, b.blend);
    d.field("background", a.background, b.background);
    d.field("threads", a.threads, b.threads);
    d.field("morph_texcoords", a.morph_texcoords, b.morph_texcoords);
    d.field("cull_back_faces", a.cull_back_faces, b.cull_back_faces);
    d.field("debug_view", a.debug_view, b.debug_view);
    compare_materials(d, a.material_overrides, b.material_overrides);
    d.path("output.path", a.output.path, b.output.path);
    d.field("output.pixel_type", a.output.pixel_type, b.output.pixel_type);
    d.field("output.depth", a.output.depth, b.output.depth);
    d.field("output.png_compression", a.output.png_compression, b.output.png_compression);
    d.path("asset_root", a.asset_root, b.asset_root);
    return d.names();
}

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
}

std::string messages(const mmm::scene::SceneSpecResult& result) {
    std::string text;
    for (const mmm::core::Diagnostic& d : result.diagnostics) text += mmm::core::format_diagnostic(d) + "\n";
    return text;
}

TEST(SceneRoundTrip, TheGoldenSuiteHasItsScenes) {
    // Guards the test below against passing on an empty folder.
    EXPECT_GE(golden_scenes().size(), 50u) << MMM_GOLDEN_DIR;
}

TEST(SceneRoundTrip, EveryGoldenSceneReadWrittenAndReadAgainIsTheSameSpec) {
    for (const fs::path& file : golden_scenes()) {
        SCOPED_TRACE(file.string());
        const mmm::scene::SceneSpecResult first = mmm::scene::load_scene_json(file);
        ASSERT_TRUE(first.ok()) << messages(first);
        const std::string text = mmm::scene::scene_json_text(first.spec, file.parent_path());
        // Read as a file in the scene's folder would be, so relative paths resolve alike.
        const mmm::scene::SceneSpecResult second =
            mmm::scene::parse_scene_json(text, "written.json", file.parent_path());
        EXPECT_TRUE(second.diagnostics.empty()) << "the writer's text breaks the reader's checks:\n"
                                                << messages(second) << text;
        EXPECT_EQ(joined(differences(first.spec, second.spec)), "") << text;
        // Written once more: the same text, so a saved scene saved again does not drift.
        EXPECT_EQ(mmm::scene::scene_json_text(second.spec, file.parent_path()), text);
    }
}

/// An MDL's palette (a key no golden scene has) survives writing and reading again.
TEST(SceneRoundTrip, AnMdlPaletteIsWrittenAndReadBack) {
    const fs::path folder = fs::path(MMM_GOLDEN_DIR);
    const mmm::scene::SceneSpecResult first = mmm::scene::parse_scene_json(
        R"({"md2": {"file": "models/flag.mdl", "palette": "gfx/palette.lmp", "frame": 2}})", "mdl.json", folder);
    ASSERT_TRUE(first.ok()) << messages(first);
    const auto& md2 = std::get<mmm::scene::Md2Keyframes>(first.spec.source);
    EXPECT_EQ(md2.palette, folder / "gfx/palette.lmp");
    const std::string text = mmm::scene::scene_json_text(first.spec, folder);
    EXPECT_NE(text.find(R"("palette": "gfx/palette.lmp")"), std::string::npos) << text;
    const mmm::scene::SceneSpecResult second = mmm::scene::parse_scene_json(text, "written.json", folder);
    ASSERT_TRUE(second.ok()) << messages(second);
    EXPECT_EQ(joined(differences(first.spec, second.spec)), "") << text;
}

/// The comparison itself must see a change in any field it checks.
TEST(SceneRoundTrip, TheComparisonSeesAChangedField) {
    SceneSpec a;
    a.source = mmm::scene::MorphPair{"d/a.obj", "d/./b.obj", 0.5f};
    SceneSpec b = a;
    b.source = mmm::scene::MorphPair{"d/a.obj", "d/b.obj", 0.5f};
    EXPECT_EQ(joined(differences(a, b)), "") << "the same file, spelled two ways";
    b.texture1.sampler.wrap_t = mmm::raster::Wrap::clamp_to_edge;
    b.camera.frame_from = {1.0f, 0.0f, 0.0f};
    b.lights.emplace_back();
    EXPECT_EQ(joined(differences(a, b)), "camera.frame_from, lights.size, texture1");
}

}  // namespace

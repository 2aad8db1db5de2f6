// Scenes → dumps with reference hashes, using the normal release code to load and draw.
#include "host_scenes.hpp"

#include <algorithm>
#include <variant>

#include "demo_assets.hpp"
#include "fnv1a.hpp"
#include "scene_hashes.hpp"

namespace mmm::determinism {
namespace {

namespace fs = std::filesystem;

/// The buffers of the scene core's own render, hashed as compute_hashes hashes the driver's.
Hashes hashes_of(const raster::Framebuffer& fb, const morph::Frame& drawn) {
    Hashes h;
    Fnv1a64 rgba8;
    rgba8.bytes(fb.to_rgba8());
    h.rgba8 = rgba8.value();
    Fnv1a64 color;
    color.vec4s(fb.color);
    h.color = color.value();
    Fnv1a64 depth;
    depth.floats(fb.depth);
    h.depth = depth.value();
    h.morph = hash_frame(drawn);
    return h;
}

raster::Light directional(glm::vec3 towards_light, glm::vec4 diffuse, glm::vec4 specular) {
    raster::Light light;
    light.position = glm::vec4(towards_light, 0.0f);
    light.diffuse = diffuse;
    light.specular = specular;
    return light;
}

/// Spot on a non-square image under a directional, an attenuated point and a spot light, with
/// two textures (trilinear and nearest with mirrored repeat) blended 30/70, a local viewer and
/// separate specular: most of the fixed-function state in one picture.
scene::SceneSpec spot_spec(const fs::path& data) {
    scene::SceneSpec spec;
    spec.source = scene::SingleMesh{data / "spot" / "spot_control_mesh.obj", 0.0f};
    spec.width = 320;
    spec.height = 240;
    spec.camera.frame_from = glm::vec3(0.8f, 0.35f, 1.0f);
    spec.lights.push_back(directional({-0.4f, 0.8f, 0.6f}, glm::vec4(0.8f, 0.8f, 0.75f, 1.0f), glm::vec4(1.0f)));
    raster::Light point;
    point.position = glm::vec4(0.6f, 0.3f, 1.2f, 1.0f);
    point.diffuse = glm::vec4(0.3f, 0.4f, 0.9f, 1.0f);
    point.specular = glm::vec4(0.5f, 0.5f, 1.0f, 1.0f);
    point.linear_attenuation = 0.2f;
    point.quadratic_attenuation = 0.15f;
    spec.lights.push_back(point);
    raster::Light spot;
    spot.position = glm::vec4(0.0f, 1.5f, 0.5f, 1.0f);
    spot.spot_direction = glm::vec3(0.0f, -1.0f, 0.0f);
    spot.spot_cutoff_degrees = 35.0f;
    spot.spot_exponent = 12.0f;
    spot.diffuse = glm::vec4(0.9f, 0.5f, 0.2f, 1.0f);
    spec.lights.push_back(spot);
    spec.local_viewer = true;
    spec.color_control = raster::ColorControl::separate_specular;
    spec.texture0.path = data / "spot" / "spot_texture.png";
    spec.texture0.sampler.filter = raster::Filter::trilinear;
    spec.texture1.path = data / "tiny-grid" / "TinyGrid.png";
    spec.texture1.sampler.filter = raster::Filter::nearest;
    spec.texture1.sampler.wrap_s = raster::Wrap::mirrored_repeat;
    spec.texture1.sampler.wrap_t = raster::Wrap::clamp_to_edge;
    spec.blend = 0.3f;
    scene::MaterialOverride shiny;
    shiny.specular = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
    shiny.shininess = 40.0f;
    spec.material_overrides.push_back(shiny);
    return spec;
}

/// The Khronos AnimatedMorphCube with spherical UVs, seen from a corner, the grid texture on it.
scene::SceneSpec khronos_cube_spec(const fs::path& data) {
    scene::SceneSpec spec;
    spec.source = scene::SingleMesh{data / "khronos-morph-cube" / "AnimatedMorphCube_suv_base.obj", 0.0f};
    spec.width = 256;
    spec.height = 256;
    spec.camera.frame_from = glm::vec3(1.0f, 0.8f, 1.4f);
    spec.lights.push_back(directional({0.3f, 0.5f, 1.0f}, glm::vec4(1.0f), glm::vec4(1.0f)));
    spec.texture0.path = data / "tiny-grid" / "TinyGrid.png";
    spec.two_sided = true;
    return spec;
}

}  // namespace

/// The scene's lines and points as the dump carries them.
void set_lines_and_points(const scene::LinesAndPoints& lp, SceneDump& dump) {
    dump.line_indices = lp.line_indices;
    dump.line_material = lp.line_material;
    dump.point_indices = lp.point_indices;
    dump.point_material = lp.point_material;
    dump.order = lp.order;
}

void limit_size(scene::SceneSpec& spec, int max_side) {
    const int longest = std::max(spec.width, spec.height);
    if (max_side <= 0 || longest <= max_side) return;
    const auto scaled = [&](int side) {
        return std::max(1, static_cast<int>(static_cast<long long>(side) * max_side / longest));
    };
    spec.width = scaled(spec.width);
    spec.height = scaled(spec.height);
}

HostResult dump_from_spec(const scene::SceneSpec& spec, const std::string& name) {
    HostResult result;
    scene::FrameChoice choice = scene::choose_frame(spec);
    const scene::SceneAssets assets = scene::load_assets(spec, choice.keys);
    result.diagnostics = assets.diagnostics;
    if (!assets.ok()) return result;
    // An MD2 model's frame is picked among its frames once they are loaded, as prepare_scene does.
    if (const auto* md2 = std::get_if<scene::Md2Keyframes>(&spec.source)) {
        choice = scene::choose_md2_frame(spec, *md2, assets.keys.size());
    }
    const std::size_t to = choice.to;
    const scene::PreparedScene prepared = scene::prepare_frame(assets, spec, choice.from, to, choice.t, choice.blend);
    SceneDump& dump = result.dump;
    dump.name = name;
    dump.scene = prepared.scene;
    dump.kind = MorphKind::lerp;
    dump.t = choice.t;
    dump.morph_texcoords = spec.morph_texcoords;
    dump.a = assets.keys[choice.from];  // an MD2 frame can start at any key (a loop: the last)
    dump.b = assets.keys[to];
    dump.triangle_material = prepared.triangle_material;
    dump.texcoords1 = prepared.texcoords1;
    set_lines_and_points(prepared.lines_points, dump);
    // The reference is the scene core's own render, not a render of the dump, so the driver's
    // "same" also proves that the dump carries everything the scene core draws with.
    Hashes reference = hashes_of(scene::render_scene(prepared, 0), prepared.frame);
    reference.morph_sweep = hash_morph_sweep(dump, 1);
    dump.reference = reference;
    return result;
}

HostResult dump_blend_shapes(const scene::SceneSpec& spec, const std::vector<fs::path>& targets,
                             const std::vector<float>& weights, const std::string& name) {
    HostResult result;
    scene::SceneSpec shapes = spec;
    shapes.source = scene::BlendShapes{scene::first_mesh(spec.source), targets, weights, scene::source_t(spec.source), {}};
    const scene::SceneAssets assets = scene::load_assets(shapes);
    result.diagnostics = assets.diagnostics;
    if (!assets.ok()) return result;
    SceneDump& dump = result.dump;
    dump.name = name;
    dump.scene = assets.scene;
    dump.scene.blend = scene::choose_frame(shapes).blend;
    dump.kind = MorphKind::blend_shapes;
    dump.morph_texcoords = spec.morph_texcoords;
    dump.a = assets.keys[0];
    dump.targets.assign(assets.keys.begin() + 1, assets.keys.end());
    dump.weights = weights;
    dump.triangle_material = assets.triangle_material;
    dump.texcoords1 = assets.texcoords1;
    set_lines_and_points(assets.lines_points, dump);
    dump.reference = compute_hashes(dump, 0);
    return result;
}

HostResult dump_scene_file(const fs::path& file, int max_side) {
    scene::SceneSpecResult loaded = scene::load_scene_json(file);
    if (!loaded.ok()) {
        HostResult failed;
        failed.diagnostics = loaded.diagnostics;
        return failed;
    }
    limit_size(loaded.spec, max_side);
    const bool golden_layout = file.filename() == "scene.json";
    const std::string name = golden_layout ? fs::absolute(file).parent_path().filename().string() : file.stem().string();
    const scene::BlendShapes* shapes = std::get_if<scene::BlendShapes>(&loaded.spec.source);
    HostResult result = shapes ? dump_blend_shapes(loaded.spec, shapes->targets, shapes->weights, name)
                               : dump_from_spec(loaded.spec, name);
    result.diagnostics.insert(result.diagnostics.begin(), loaded.diagnostics.begin(), loaded.diagnostics.end());
    return result;
}

HostResult dump_demo(const fs::path& scratch, float t, int max_side, const std::string& name) {
    std::error_code ec;
    fs::create_directories(scratch, ec);
    if (const std::string error = cli::write_demo_assets(scratch); !error.empty()) {
        HostResult failed;
        core::Diagnostic d;
        d.code = core::DiagCode::file_unreadable;
        d.where.file = scratch.string();
        d.message = "cannot write the demo assets: " + error;
        failed.diagnostics.push_back(d);
        return failed;
    }
    scene::SceneSpecResult loaded = scene::load_scene_json(scratch / "scene.json");
    if (!loaded.ok()) {
        HostResult failed;
        failed.diagnostics = loaded.diagnostics;
        return failed;
    }
    scene::set_t(loaded.spec.source, t);
    limit_size(loaded.spec, max_side);
    return dump_from_spec(loaded.spec, name);
}

std::vector<HostResult> dump_builtin_scenes(const fs::path& data, const fs::path& scratch, int max_side) {
    std::vector<HostResult> results;
    results.push_back(dump_demo(scratch / "demo-assets", 0.5f, max_side, "demo_t0.5"));

    scene::SceneSpec blend = khronos_cube_spec(data);
    limit_size(blend, max_side);
    const fs::path cube = data / "khronos-morph-cube";
    results.push_back(dump_blend_shapes(
        blend, {cube / "AnimatedMorphCube_suv_target0.obj", cube / "AnimatedMorphCube_suv_target1.obj"},
        {0.6f, 0.85f}, "khronos_cube_blend_shapes"));

    scene::SceneSpec lerp = khronos_cube_spec(data);
    scene::set_mesh_b(lerp.source, cube / "AnimatedMorphCube_suv_target1.obj");
    scene::set_t(lerp.source, 0.5f);
    limit_size(lerp, max_side);
    results.push_back(dump_from_spec(lerp, "khronos_cube_morph_t0.5"));

    scene::SceneSpec spot = spot_spec(data);
    limit_size(spot, max_side);
    results.push_back(dump_from_spec(spot, "spot_textured_lit"));
    const char* names[] = {"demo_t0.5", "khronos_cube_blend_shapes", "khronos_cube_morph_t0.5", "spot_textured_lit"};
    for (std::size_t i = 0; i < results.size(); ++i) results[i].scene = names[i];
    return results;
}

}  // namespace mmm::determinism

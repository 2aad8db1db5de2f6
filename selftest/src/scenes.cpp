// The built-in scenes. Each is small (at most 80 × 60 pixels, so the whole set draws in a few
// milliseconds) and aims at a few features; together they reach every stage of the pipeline and
// every option of raster::Scene, Sampler, Light and Material, and the three morph operations.
// Some are wider than one 64-pixel tile, so that a thread count above 1 splits them.
#include "scenes.hpp"

#include <array>
#include <utility>

#include "builders.hpp"

namespace mmm::selftest::detail {
namespace {

using raster::DebugView, raster::Filter, raster::Wrap;

raster::Scene view(int width, int height, glm::vec3 eye, glm::vec3 target, float fovy = 40.0f) {
    raster::Scene scene;
    scene.width = width;
    scene.height = height;
    scene.camera.eye = eye;
    scene.camera.target = target;
    scene.camera.fovy_degrees = fovy;
    scene.camera.z_near = 0.5f;
    scene.camera.z_far = 20.0f;
    scene.background = {0.07f, 0.08f, 0.11f, 1.0f};
    return scene;
}

raster::Light directional(glm::vec3 towards, glm::vec3 diffuse, glm::vec3 specular) {
    raster::Light light;
    light.position = {towards, 0.0f};
    light.diffuse = {diffuse, 1.0f};
    light.specular = {specular, 1.0f};
    return light;
}

/// The demo's lights (tools/mmm/demo_assets.cpp, scene.json): a warm key from above left and a
/// cool fill from the right, under its global ambient.
void demo_lighting(raster::Scene& scene) {
    scene.lights = {directional({-0.3f, 1.0f, 0.55f}, {1.0f, 0.96f, 0.9f}, {1.0f, 1.0f, 1.0f}),
                    directional({1.0f, 0.15f, -0.2f}, {0.3f, 0.38f, 0.55f}, {0.0f, 0.0f, 0.0f})};
    scene.global_ambient = {0.25f, 0.25f, 0.28f, 1.0f};
}

/// The demo's material (cube.mtl: Ka 0.4, Kd 1, Ks 0.5, Ns 250 → GL's maximum shininess 128).
raster::Material demo_material() {
    raster::Material m;
    m.ambient = {0.4f, 0.4f, 0.4f, 1.0f};
    m.diffuse = {1.0f, 1.0f, 1.0f, 1.0f};
    m.specular = {0.5f, 0.5f, 0.5f, 1.0f};
    m.shininess = raster::shininess_from_ns(250.0f);
    return m;
}

/// A material with every term non-zero and a shininess that is not an integer, so that the
/// specular pow runs its general path.
raster::Material plastic() {
    raster::Material m;
    m.ambient = {0.2f, 0.15f, 0.1f, 1.0f};
    m.diffuse = {0.7f, 0.6f, 0.5f, 1.0f};
    m.specular = {0.9f, 0.9f, 0.8f, 1.0f};
    m.emission = {0.02f, 0.0f, 0.03f, 1.0f};
    m.shininess = 37.5f;
    return m;
}

std::shared_ptr<const raster::Texture> gold_blue_checker() {
    return checker(32, 8, {1.0f, 0.84f, 0.42f, 1.0f}, {0.18f, 0.52f, 0.62f, 1.0f});
}

BuiltScene with_one_material(morph::Frame frame, raster::Scene scene, raster::Material material) {
    BuiltScene built;
    built.triangle_material.assign(frame.indices.size() / 3, 0);
    built.frame = std::move(frame);
    scene.materials = {material};
    built.scene = std::move(scene);
    return built;
}

// ---- the demo: the cube morphing into the twisted cube, checker dissolving into stripes -----

/// The demo at morph factor t: two textures under GL_INTERPOLATE with the blend following t,
/// back faces culled, the demo's lights and material.
BuiltScene demo_at(float t, int threads, int width = 64, int height = 64) {
    morph::MorphOptions options;
    options.threads = threads;
    raster::Scene scene = view(width, height, {2.6f, 2.0f, 3.6f}, {0.0f, 0.1f, 0.0f});
    demo_lighting(scene);
    scene.textures = {gold_blue_checker(), fine_detail(24, 24)};
    scene.blend = t;
    scene.cull_back_faces = true;
    raster::Material material = demo_material();
    material.texture0 = 0;
    material.texture1 = 1;
    return with_one_material(morph::morph(demo_cube(), demo_twisted(), t, options), std::move(scene), material);
}

BuiltScene demo_t000(int threads) { return demo_at(0.0f, threads); }
BuiltScene demo_t025(int threads) { return demo_at(0.25f, threads); }
BuiltScene demo_t040(int threads) { return demo_at(0.4f, threads, 80, 60); }
BuiltScene demo_t075(int threads) { return demo_at(0.75f, threads); }
BuiltScene demo_t100(int threads) { return demo_at(1.0f, threads); }
BuiltScene demo_t125(int threads) { return demo_at(1.25f, threads); }

BuiltScene debug_view(DebugView debug, int threads) {
    BuiltScene built = demo_at(0.5f, threads, 48, 48);
    built.scene.debug_view = debug;
    built.scene.background = {0.0f, 0.0f, 0.0f, 1.0f};  // the overdraw count is exact on black
    built.scene.cull_back_faces = debug != DebugView::overdraw;  // overdraw counts the back faces too
    return built;
}

BuiltScene debug_depth(int threads) { return debug_view(DebugView::depth, threads); }
BuiltScene debug_normals(int threads) { return debug_view(DebugView::normals, threads); }
BuiltScene debug_uv(int threads) { return debug_view(DebugView::uv, threads); }
BuiltScene debug_coverage(int threads) { return debug_view(DebugView::coverage, threads); }
BuiltScene debug_overdraw(int threads) { return debug_view(DebugView::overdraw, threads); }
BuiltScene debug_wireframe(int threads) { return debug_view(DebugView::wireframe, threads); }
BuiltScene debug_triangle_id(int threads) { return debug_view(DebugView::triangle_id, threads); }

// ---- keyframes and blend shapes -----------------------------------------------------------

/// Three keys (the cube, the twisted cube, the cube squashed and moved) authored at 10 FPS and
/// shown at 60, looping: display frame `frame` morphs between the two keys sample_keys picks.
BuiltScene keyframes_at(std::int64_t frame, int threads) {
    const morph::Frame keys[3] = {demo_cube(), demo_twisted(),
                                  transformed(demo_cube(), {1.3f, 0.55f, 1.1f}, {0.2f, -0.3f, 0.1f})};
    const morph::KeySample sample = morph::sample_keys(frame, 3, 10.0, 60.0, morph::EndMode::loop);
    morph::MorphOptions options;
    options.threads = threads;
    raster::Scene scene = view(48, 48, {2.6f, 2.0f, 3.6f}, {0.0f, 0.0f, 0.0f});
    demo_lighting(scene);
    scene.textures = {gold_blue_checker()};
    raster::Material material = demo_material();
    material.texture0 = 0;
    return with_one_material(morph::morph(keys[sample.key], keys[sample.next], sample.t, options), std::move(scene),
                             material);
}

BuiltScene keyframes_f04(int threads) { return keyframes_at(4, threads); }    // key 0 → 1, t = 2/3
BuiltScene keyframes_f09(int threads) { return keyframes_at(9, threads); }    // key 1 → 2, t = 1/2
BuiltScene keyframes_f17(int threads) { return keyframes_at(17, threads); }   // key 2 → 0 (the loop), t = 5/6
BuiltScene keyframes_fm5(int threads) { return keyframes_at(-5, threads); }   // before frame 0: wraps too

/// A sphere with two targets (squashed, and pushed along x), weighted 0.6 and 0.35, as glTF
/// morph targets.
BuiltScene blend_shapes(int threads) {
    const morph::Frame base = cube_sphere(5);
    const morph::Frame targets[2] = {transformed(base, {1.0f, 0.55f, 1.0f}, {0.0f, -0.2f, 0.0f}),
                                     transformed(base, {1.45f, 1.0f, 0.8f}, {0.3f, 0.0f, 0.0f})};
    const float weights[2] = {0.6f, 0.35f};
    morph::MorphOptions options;
    options.threads = threads;
    raster::Scene scene = view(48, 48, {0.6f, 1.2f, 4.0f}, {0.1f, 0.0f, 0.0f});
    demo_lighting(scene);
    return with_one_material(morph::blend_shapes(base, targets, weights, options), std::move(scene), plastic());
}

// ---- textures: filters, mipmaps, wrap modes, two units ------------------------------------

/// A floor receding to the horizon with a fine texture repeated 6 times: the footprint of a
/// pixel grows from under one texel to many, so every mip level is used.
BuiltScene receding_floor(Filter filter) {
    raster::Scene scene = view(64, 48, {0.0f, 1.0f, 3.0f}, {0.0f, 0.0f, -2.0f}, 50.0f);
    scene.lighting = false;
    scene.textures = {fine_detail(40, 24)};
    scene.sampler0.filter = filter;
    raster::Material material;
    material.texture0 = 0;
    return with_one_material(grid(6, 6, {-3.0f, 0.0f, 2.5f}, {6.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -14.0f}, {0.0f, 0.0f}, {6.0f, 6.0f}),
                             std::move(scene), material);
}

BuiltScene filter_nearest(int) { return receding_floor(Filter::nearest); }
BuiltScene filter_bilinear(int) { return receding_floor(Filter::bilinear); }
BuiltScene filter_trilinear(int) { return receding_floor(Filter::trilinear); }

/// A square facing the camera with texcoords −1.25..2.25 over a 5 × 3 texture, magnified, so
/// the wrap mode decides most pixels.
BuiltScene wrapped_square(Wrap s, Wrap t, Filter filter) {
    raster::Scene scene = view(48, 48, {0.0f, 0.0f, 2.6f}, {0.0f, 0.0f, 0.0f});
    scene.lighting = false;
    scene.textures = {gradient(5, 3)};
    scene.sampler0 = {filter, s, t};
    raster::Material material;
    material.texture0 = 0;
    return with_one_material(grid(2, 2, {-1.0f, -1.0f, 0.0f}, {2.0f, 0.0f, 0.0f}, {0.0f, 2.0f, 0.0f}, {-1.25f, -1.25f}, {2.25f, 2.25f}),
                             std::move(scene), material);
}

BuiltScene wrap_repeat(int) { return wrapped_square(Wrap::repeat, Wrap::repeat, Filter::bilinear); }
BuiltScene wrap_clamp_to_edge(int) { return wrapped_square(Wrap::clamp_to_edge, Wrap::clamp_to_edge, Filter::bilinear); }
BuiltScene wrap_mirrored_repeat(int) { return wrapped_square(Wrap::mirrored_repeat, Wrap::mirrored_repeat, Filter::bilinear); }
BuiltScene wrap_mixed_nearest(int) { return wrapped_square(Wrap::clamp_to_edge, Wrap::mirrored_repeat, Filter::nearest); }

/// Two textures with different samplers under GL_INTERPOLATE at blend 0.3, modulated by the lit
/// colour of a tilted square.
BuiltScene two_textures(int) {
    raster::Scene scene = view(48, 48, {0.5f, 0.8f, 2.6f}, {0.0f, 0.0f, 0.0f});
    demo_lighting(scene);
    scene.textures = {gold_blue_checker(), gradient(7, 4)};
    scene.sampler0 = {Filter::bilinear, Wrap::repeat, Wrap::repeat};
    scene.sampler1 = {Filter::nearest, Wrap::mirrored_repeat, Wrap::clamp_to_edge};
    scene.blend = 0.3f;
    raster::Material material = plastic();
    material.texture0 = 0;
    material.texture1 = 1;
    return with_one_material(grid(4, 4, {-1.0f, -1.0f, 0.0f}, {2.0f, 0.0f, 0.0f}, {0.0f, 2.0f, 0.0f}, {-0.5f, -0.5f}, {1.5f, 1.5f}),
                             std::move(scene), material);
}

// ---- lighting -----------------------------------------------------------------------------

raster::Scene lit_sphere_view() {
    raster::Scene scene = view(48, 48, {0.4f, 0.6f, 3.4f}, {0.0f, 0.0f, 0.0f});
    scene.global_ambient = {0.1f, 0.1f, 0.12f, 1.0f};
    return scene;
}

/// Two coloured directional lights with ambient terms, and a highlight.
BuiltScene light_directional(int) {
    raster::Scene scene = lit_sphere_view();
    scene.lights = {directional({-0.5f, 0.8f, 0.6f}, {0.9f, 0.8f, 0.7f}, {1.0f, 1.0f, 1.0f}),
                    directional({0.9f, -0.2f, 0.3f}, {0.2f, 0.3f, 0.6f}, {0.4f, 0.4f, 0.9f})};
    scene.lights[1].ambient = {0.05f, 0.02f, 0.0f, 1.0f};
    return with_one_material(cube_sphere(8), std::move(scene), plastic());
}

/// A point light near the sphere with constant, linear and quadratic attenuation, and a local
/// viewer (the half vector from the vertex's own direction to the eye).
BuiltScene light_point_attenuation(int) {
    raster::Scene scene = lit_sphere_view();
    raster::Light light;
    light.position = {-1.1f, 0.9f, 1.5f, 1.0f};
    light.diffuse = {1.0f, 0.95f, 0.8f, 1.0f};
    light.constant_attenuation = 0.4f;
    light.linear_attenuation = 0.35f;
    light.quadratic_attenuation = 0.25f;
    scene.lights = {light};
    scene.local_viewer = true;
    return with_one_material(cube_sphere(8), std::move(scene), plastic());
}

/// A spot light whose cone (28°, exponent 12.5, attenuated) covers part of a tessellated floor
/// and a sphere on it.
BuiltScene light_spot(int) {
    raster::Scene scene = view(64, 48, {0.0f, 1.8f, 3.6f}, {0.0f, -0.3f, 0.0f});
    raster::Light light;
    light.position = {0.4f, 2.2f, 1.2f, 1.0f};
    light.spot_direction = {-0.45f, -2.3f, -1.1f};
    light.spot_exponent = 12.5f;
    light.spot_cutoff_degrees = 28.0f;
    light.constant_attenuation = 0.8f;
    light.linear_attenuation = 0.15f;
    light.quadratic_attenuation = 0.05f;
    scene.lights = {light};
    morph::Frame frame = grid(12, 12, {-2.0f, -1.0f, 2.0f}, {4.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -4.0f}, {0.0f, 0.0f}, {1.0f, 1.0f});
    const morph::Frame sphere = transformed(cube_sphere(6), {0.6f, 0.6f, 0.6f}, {0.0f, -0.4f, 0.0f});
    const auto offset = static_cast<std::uint32_t>(frame.positions.size());
    frame.positions.insert(frame.positions.end(), sphere.positions.begin(), sphere.positions.end());
    frame.normals.insert(frame.normals.end(), sphere.normals.begin(), sphere.normals.end());
    frame.texcoords.insert(frame.texcoords.end(), sphere.texcoords.begin(), sphere.texcoords.end());
    for (std::uint32_t i : sphere.indices) frame.indices.push_back(i + offset);
    return with_one_material(std::move(frame), std::move(scene), plastic());
}

/// No light list: GL_LIGHT0's default, a white light at the viewer given in eye space.
BuiltScene light_at_viewer(int) {
    raster::Scene scene = lit_sphere_view();
    raster::Light light;  // position (0, 0, 1, 0) in eye space
    light.eye_space = true;
    scene.lights = {light};
    return with_one_material(cube_sphere(6), std::move(scene), plastic());
}

/// The specular sum added after texturing (GL_SEPARATE_SPECULAR_COLOR) on a textured sphere.
BuiltScene separate_specular(int) {
    raster::Scene scene = lit_sphere_view();
    demo_lighting(scene);
    scene.color_control = raster::ColorControl::separate_specular;
    scene.textures = {gold_blue_checker()};
    raster::Material material = plastic();
    material.texture0 = 0;
    return with_one_material(cube_sphere(8), std::move(scene), material);
}

/// A sphere whose vertices carry colours, (x, y, z)/2 + 1/2.
morph::Frame coloured_sphere() {
    morph::Frame frame = cube_sphere(6);
    for (const glm::vec3& p : frame.positions) frame.colors.emplace_back(p.x * 0.5f + 0.5f, p.y * 0.5f + 0.5f, p.z * 0.5f + 0.5f, 1.0f);
    return frame;
}

/// GL_COLOR_MATERIAL: the vertex colours replace the material's ambient and diffuse.
BuiltScene color_material(int) {
    raster::Scene scene = lit_sphere_view();
    demo_lighting(scene);
    scene.color_material = true;
    return with_one_material(coloured_sphere(), std::move(scene), plastic());
}

/// Lighting off: the vertex colours, interpolated, modulate the texture.
BuiltScene unlit_vertex_colors(int) {
    raster::Scene scene = lit_sphere_view();
    scene.lighting = false;
    scene.textures = {gold_blue_checker()};
    raster::Material material;
    material.texture0 = 0;
    return with_one_material(coloured_sphere(), std::move(scene), material);
}

// ---- faces: culling, two-sided lighting ---------------------------------------------------

raster::Scene trough_view() {
    raster::Scene scene = view(48, 48, {2.6f, 1.2f, 1.6f}, {0.0f, 0.0f, 0.5f});
    demo_lighting(scene);
    return scene;
}

/// An open trough seen from beside it, both sides lit (GL_LIGHT_MODEL_TWO_SIDE): back faces use
/// the colour lit with −n.
BuiltScene two_sided(int) {
    raster::Scene scene = trough_view();
    scene.two_sided = true;
    return with_one_material(trough(10, 4), std::move(scene), plastic());
}

/// The same trough with one-sided lighting (its outside is lit as if it faced the light) ...
BuiltScene one_sided(int) { return with_one_material(trough(10, 4), trough_view(), plastic()); }

/// ... and with back faces culled: only its inside is drawn.
BuiltScene cull_back_faces(int) {
    raster::Scene scene = trough_view();
    scene.cull_back_faces = true;
    return with_one_material(trough(10, 4), std::move(scene), plastic());
}

// ---- clipping and the fill rule -----------------------------------------------------------

/// A textured floor running under and behind the camera and a wall through it: the near plane
/// cuts both, and the cut edges must meet without cracks.
BuiltScene clip_near_plane(int) {
    raster::Scene scene = view(64, 48, {0.0f, 0.3f, 1.0f}, {0.0f, -0.2f, -1.0f}, 70.0f);
    scene.camera.z_near = 0.6f;
    demo_lighting(scene);
    scene.textures = {gold_blue_checker()};
    scene.sampler0.filter = Filter::trilinear;
    raster::Material material = demo_material();
    material.texture0 = 0;
    morph::Frame frame = grid(5, 7, {-2.5f, -0.5f, 3.0f}, {5.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -9.0f}, {0.0f, 0.0f}, {5.0f, 9.0f});
    const morph::Frame wall = grid(3, 2, {0.3f, -0.5f, 2.0f}, {0.0f, 0.0f, -4.0f}, {0.0f, 1.5f, 0.0f}, {0.0f, 0.0f}, {4.0f, 1.5f});
    const auto offset = static_cast<std::uint32_t>(frame.positions.size());
    frame.positions.insert(frame.positions.end(), wall.positions.begin(), wall.positions.end());
    frame.normals.insert(frame.normals.end(), wall.normals.begin(), wall.normals.end());
    frame.texcoords.insert(frame.texcoords.end(), wall.texcoords.begin(), wall.texcoords.end());
    for (std::uint32_t i : wall.indices) frame.indices.push_back(i + offset);
    return with_one_material(std::move(frame), std::move(scene), material);
}

/// A fan of 12 triangles around an off-centre point and a grid whose vertices sit on pixel
/// centres, drawn with the overdraw view: a pixel on a shared edge is counted once, by the
/// top-left rule, so the picture is 1 everywhere inside (a broken rule shows 0 or 2).
BuiltScene fill_rule(int) {
    raster::Scene scene = view(40, 32, {0.0f, 0.0f, 2.0f}, {0.0f, 0.0f, 0.0f}, 60.0f);
    scene.background = {0.0f, 0.0f, 0.0f, 1.0f};
    scene.debug_view = DebugView::overdraw;
    morph::Frame frame = grid(8, 6, {-1.3f, -0.9f, 0.0f}, {1.2f, 0.0f, 0.0f}, {0.0f, 1.8f, 0.0f}, {0.0f, 0.0f}, {1.0f, 1.0f});
    // The fan: a centre and 12 rim points on a square's outline, every triangle sharing its
    // two edges with its neighbours.
    const glm::vec3 centre{0.55f, 0.1f, 0.0f};
    const auto first = static_cast<std::uint32_t>(frame.positions.size());
    frame.positions.push_back(centre);
    constexpr std::array<glm::vec2, 12> k_rim = {{{0.1f, -0.7f}, {0.6f, -0.75f}, {1.1f, -0.7f}, {1.15f, -0.2f},
                                                   {1.2f, 0.3f}, {1.15f, 0.8f}, {0.6f, 0.85f}, {0.1f, 0.8f},
                                                   {-0.05f, 0.3f}, {0.0f, 0.05f}, {-0.02f, -0.2f}, {0.05f, -0.45f}}};
    for (const glm::vec2& p : k_rim) frame.positions.emplace_back(p.x, p.y, 0.0f);
    for (std::uint32_t k = 0; k < 12; ++k) {
        frame.indices.insert(frame.indices.end(), {first, first + 1 + k, first + 1 + (k + 1) % 12});
    }
    frame.normals.resize(frame.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    frame.texcoords.resize(frame.positions.size(), glm::vec2(0.0f));
    return with_one_material(std::move(frame), std::move(scene), raster::Material{});
}

constexpr SceneEntry k_scenes[] = {
    {"demo_t000", "the demo's cube at t = 0 (a copy of A): two textures, GL_INTERPOLATE blend 0, culling, two directional lights", demo_t000},
    {"demo_t025", "the demo morph at t = 0.25", demo_t025},
    {"demo_t040", "the demo morph at t = 0.4 (mmm demo's t), 80 x 60: two tiles", demo_t040},
    {"demo_t075", "the demo morph at t = 0.75", demo_t075},
    {"demo_t100", "the demo morph at t = 1 (a copy of B), blend 1: texture1 only", demo_t100},
    {"demo_t125", "the demo morph extrapolated to t = 1.25", demo_t125},
    {"debug_depth", "debug view: depth", debug_depth},
    {"debug_normals", "debug view: eye-space normals", debug_normals},
    {"debug_uv", "debug view: texcoords", debug_uv},
    {"debug_coverage", "debug view: coverage", debug_coverage},
    {"debug_overdraw", "debug view: overdraw, back faces included", debug_overdraw},
    {"debug_wireframe", "debug view: wireframe over the shaded image", debug_wireframe},
    {"debug_triangle_id", "debug view: triangle id", debug_triangle_id},
    {"keyframes_f04", "keyframes 10 -> 60 FPS, display frame 4: an in-between of keys 0 and 1", keyframes_f04},
    {"keyframes_f09", "keyframes, display frame 9: keys 1 and 2", keyframes_f09},
    {"keyframes_f17", "keyframes, display frame 17: the loop from the last key back to the first", keyframes_f17},
    {"keyframes_fm5", "keyframes, display frame -5: a negative frame wraps", keyframes_fm5},
    {"blend_shapes", "blend shapes: a sphere with two weighted targets", blend_shapes},
    {"filter_nearest", "texture filter nearest on a receding floor", filter_nearest},
    {"filter_bilinear", "texture filter bilinear on a receding floor", filter_bilinear},
    {"filter_trilinear", "mipmaps: trilinear filtering on a receding floor, non-power-of-two levels", filter_trilinear},
    {"wrap_repeat", "wrap repeat, magnified, bilinear", wrap_repeat},
    {"wrap_clamp_to_edge", "wrap clamp to edge", wrap_clamp_to_edge},
    {"wrap_mirrored_repeat", "wrap mirrored repeat", wrap_mirrored_repeat},
    {"wrap_mixed_nearest", "wrap s clamp, t mirrored repeat, nearest", wrap_mixed_nearest},
    {"two_textures", "two textures with different samplers, GL_INTERPOLATE blend 0.3, lit", two_textures},
    {"light_directional", "two coloured directional lights with ambient and a highlight (shininess 37.5)", light_directional},
    {"light_point_attenuation", "a point light with constant, linear and quadratic attenuation, local viewer", light_point_attenuation},
    {"light_spot", "a spot light (cutoff 28, exponent 12.5, attenuated) on a floor and a sphere", light_spot},
    {"light_at_viewer", "GL_LIGHT0's default: a light at the viewer, in eye space", light_at_viewer},
    {"separate_specular", "GL_SEPARATE_SPECULAR_COLOR on a textured sphere", separate_specular},
    {"color_material", "GL_COLOR_MATERIAL: vertex colours as ambient and diffuse", color_material},
    {"unlit_vertex_colors", "lighting off: interpolated vertex colours modulating a texture", unlit_vertex_colors},
    {"two_sided", "two-sided lighting on an open trough seen from beside it", two_sided},
    {"one_sided", "the same trough, one-sided lighting", one_sided},
    {"cull_back_faces", "the same trough with back faces culled", cull_back_faces},
    {"clip_near_plane", "a floor and a wall cut by the near plane, trilinear texture", clip_near_plane},
    {"fill_rule", "top-left fill rule: a fan and a grid of shared edges in the overdraw view", fill_rule},
};

}  // namespace

std::span<const SceneEntry> scene_entries() { return k_scenes; }

}  // namespace mmm::selftest::detail

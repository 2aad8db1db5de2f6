// SceneSpec → pixels: loading the meshes and textures, morphing, framing the camera, drawing
// and writing. The JSON side is in scene_json.cpp.
#include "mmm/scene/scene.hpp"

#include "mmm/scene/player.hpp"
#include "mmm/loaders/assimp.hpp"
#include "mmm/loaders/md3.hpp"
#include "mmm/loaders/mdl.hpp"
#include "mmm/core/huge_pages.hpp"
#include "scene_internal.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <new>
#include <system_error>
#include <thread>
#include <tuple>
#include <variant>

#include <glm/geometric.hpp>

namespace mmm::scene {

namespace detail {

core::Diagnostic make_error(core::DiagCode code, const std::string& file, std::string message) {
    core::Diagnostic d;
    d.severity = core::Severity::error;
    d.code = code;
    d.where.file = file;
    d.message = std::move(message);
    return d;
}

core::Diagnostic make_warning(core::DiagCode code, const std::string& file, std::string message) {
    core::Diagnostic d = make_error(code, file, std::move(message));
    d.severity = core::Severity::warning;
    return d;
}

void append(std::vector<core::Diagnostic>& to, const std::vector<core::Diagnostic>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

/// A control byte other than the blanks and line ends (tab, vertical tab, form feed, line feed,
/// carriage return) or escape in the first 4 KiB: OBJ is text, so such a file is some binary
/// format (glTF .glb, a zip, an image...). NUL is left to the OBJ reader, which reports it with
/// its line and column.
bool starts_binary(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char head[4096];
    in.read(head, sizeof head);
    const auto n = static_cast<std::size_t>(in.gcount());
    return std::any_of(head, head + n, [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return (u > 0 && u < 0x20 && u != '\t' && u != '\v' && u != '\n' && u != '\f' && u != '\r' && u != 0x1b) || u == 0x7f;
    });
}

/// The first non-finite position of a morphed frame, as an error (an extrapolating t can
/// overflow float). "" when every position is finite.
std::string first_non_finite(const morph::Frame& frame) {
    for (std::size_t i = 0; i < frame.positions.size(); ++i) {
        const glm::vec3& p = frame.positions[i];
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(p[c])) {
                return "vertex " + std::to_string(i) + " position is " + (std::isnan(p[c]) ? "nan" : "inf");
            }
        }
    }
    return {};
}

std::string format_vec3(glm::vec3 v) {
    char text[96];
    std::snprintf(text, sizeof text, "%g,%g,%g", static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z));
    return text;
}

/// A camera gluLookAt/gluPerspective cannot build (they would give NaN matrices, so a blank
/// image): "" when it is fine. Called with the camera after auto-framing.
std::string camera_problem(const raster::Camera& camera) {
    const glm::vec3 view = camera.target - camera.eye;
    if (view == glm::vec3(0.0f)) return "the camera's eye " + format_vec3(camera.eye) + " is its target";
    if (vectors_parallel(camera.up, view)) {
        return "the up vector " + format_vec3(camera.up) + " is parallel to the view direction (eye " +
               format_vec3(camera.eye) + " → target " + format_vec3(camera.target) + ")";
    }
    if (!(camera.z_near > 0.0f && camera.z_near < camera.z_far)) {
        char planes[128];
        std::snprintf(planes, sizeof planes, "the near plane (%g) must be nearer than the far plane (%g) and beyond 0",
                      static_cast<double>(camera.z_near), static_cast<double>(camera.z_far));
        return planes;
    }
    return {};
}

bool file_exists(const std::filesystem::path& path) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

raster::Texture texture_from_image(const core::Image& image) {
    // An 8-bit file's values are v / 255: they are kept as the 8-bit values (4 bytes a texel,
    // not 16), which read back as the same floats.
    const std::size_t values = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4;
    return raster::texture_from_rgba(image.width, image.height, std::span<const float>(image.rgba.data(), values));
}

raster::Texture texture_from_read(imageio::ImageResult& image) {
    if (image.rgba8.empty()) return texture_from_image(image.image);
    raster::Texture texture;
    texture.width = image.image.width;
    texture.height = image.image.height;
    texture.rgba8 = std::move(image.rgba8);
    return texture;
}

bool override_applies(const MaterialOverride& o, const std::string& material_name) {
    return o.name.empty() || o.name == material_name;
}

void apply_overrides(const std::vector<MaterialOverride>& overrides, const std::string& name, raster::Material& m) {
    for (const MaterialOverride& o : overrides) {
        if (!override_applies(o, name)) continue;
        if (o.ambient) m.ambient = *o.ambient;
        if (o.diffuse) m.diffuse = *o.diffuse;
        if (o.specular) m.specular = *o.specular;
        if (o.emission) m.emission = *o.emission;
        if (o.shininess) m.shininess = *o.shininess;
    }
}

bool needs_sampler_mipmaps(const SceneSpec& spec) {
    return spec.texture0.sampler.filter == raster::Filter::trilinear ||
           spec.texture1.sampler.filter == raster::Filter::trilinear;
}

/// Materials of A with their textures: texture0 = A's map_Kd, texture1 = map_Kd of B's material
/// with the same index (falling back to texture0, so a pair where only A is textured does not
/// dissolve into nothing); --texture0/--texture1 replace them for every material.
void convert_materials(const SceneSpec& spec, const loaders::Mesh& a, const loaders::Mesh* b,
                       const std::vector<PaintedImage>& painted, SceneAssets& out) {
    TextureTable textures(out.scene, out.diagnostics, needs_sampler_mipmaps(spec), spec.limits);
    for (const PaintedImage& image : painted) textures.preload(image.key, image.image);
    const std::string a_name = out.key_names[0];
    auto unit_textures = [&](const loaders::Material* ma, const loaders::Material* mb, raster::Material& m) {
        std::optional<std::filesystem::path> t0 = spec.texture0.path;
        if (!t0 && ma && !ma->map_Kd.empty()) t0 = ma->map_Kd.path;
        std::optional<std::filesystem::path> t1 = spec.texture1.path;
        if (!t1 && mb && !mb->map_Kd.empty()) t1 = mb->map_Kd.path;
        if (!t1) t1 = t0;
        if (t0) m.texture0 = textures.index_of(*t0, spec.texture0.path.has_value(), a_name);
        if (t1) m.texture1 = textures.index_of(*t1, spec.texture1.path.has_value(),
                                               b && !spec.texture1.path ? out.key_names[1] : a_name);
    };
    for (std::size_t i = 0; i < a.materials.size(); ++i) {
        const loaders::Material* mb = (b && i < b->materials.size()) ? &b->materials[i] : nullptr;
        raster::Material m = material_from_mtl(a.materials[i]);
        unit_textures(&a.materials[i], mb, m);
        apply_overrides(spec.material_overrides, a.materials[i].name, m);
        out.scene.materials.push_back(m);
    }
    // Faces without usemtl draw with GL's default material. They get an explicit copy only when
    // something changes it (a texture override, or an override for every material).
    const auto has_default = [](const std::vector<std::int32_t>& list) {
        return std::find(list.begin(), list.end(), -1) != list.end();
    };
    const bool has_default_faces = has_default(out.triangle_material) ||
                                   has_default(out.lines_points.line_material) ||
                                   has_default(out.lines_points.point_material);
    const bool default_changed =
        spec.texture0.path || spec.texture1.path ||
        std::any_of(spec.material_overrides.begin(), spec.material_overrides.end(),
                    [](const MaterialOverride& o) { return o.name.empty(); });
    if (has_default_faces && default_changed) {
        raster::Material m;
        unit_textures(nullptr, nullptr, m);
        apply_overrides(spec.material_overrides, std::string(), m);
        out.scene.materials.push_back(m);
        const auto index = static_cast<std::int32_t>(out.scene.materials.size() - 1);
        std::replace(out.triangle_material.begin(), out.triangle_material.end(), std::int32_t{-1}, index);
        std::replace(out.lines_points.line_material.begin(), out.lines_points.line_material.end(), std::int32_t{-1}, index);
        std::replace(out.lines_points.point_material.begin(), out.lines_points.point_material.end(), std::int32_t{-1}, index);
    }
}

void fill_lights(const SceneSpec& spec, raster::Scene& scene) {
    scene.lights = spec.lights;
    if (scene.lights.empty()) {
        // GL_LIGHT0's defaults (GL 1.5 table 2.10): white diffuse and specular, position
        // (0, 0, 1, 0) in eye coordinates, i.e. a directional light shining from the viewer.
        raster::Light light0;
        light0.position = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
        light0.eye_space = true;
        scene.lights.push_back(light0);
    }
}

}  // namespace detail

using namespace detail;

void fill_scene_options(const SceneSpec& spec, raster::Scene& scene) {
    scene.width = spec.width;
    scene.height = spec.height;
    scene.background = spec.background;
    scene.global_ambient = spec.global_ambient;
    scene.lighting = spec.lighting;
    scene.local_viewer = spec.local_viewer;
    scene.two_sided = spec.two_sided;
    scene.color_control = spec.color_control;
    scene.color_material = spec.color_material;
    scene.sampler0 = spec.texture0.sampler;
    scene.sampler1 = spec.texture1.sampler;
    scene.sampler0_wins = {spec.texture0.filter_given, spec.texture0.wrap_given};
    scene.sampler1_wins = {spec.texture1.filter_given, spec.texture1.wrap_given};
    scene.blend = choose_frame(spec).blend;
    scene.cull_back_faces = spec.cull_back_faces;
    scene.material_sides = spec.material_sides;
    scene.debug_view = spec.debug_view;
}

namespace {

/// One mesh file as load_assets takes it: the reader's mesh and, in order, what was said about it.
struct LoadedMesh {
    loaders::Mesh mesh;
    std::vector<core::Diagnostic> diagnostics;
    std::vector<loaders::AssimpShape> shapes;  ///< a file of the assimp module: its own blend shapes
};

/// A key of the morph: the file checks (mesh_file_problem), the OBJ reader (or the assimp module's,
/// by extension: read_mesh_file), and "no triangles".
/// `as_key` false is the framing-only read, the reader alone.
LoadedMesh load_mesh(const std::filesystem::path& path, bool as_key, const core::Limits& limits,
                     const std::filesystem::path& asset_root, int parse_threads) {
    LoadedMesh out;
    if (as_key) {
        if (std::optional<core::Diagnostic> problem = mesh_file_problem(path)) {
            out.diagnostics.push_back(std::move(*problem));
            return out;
        }
    }
    loaders::ObjOptions options;
    options.limits = limits;
    options.asset_root = asset_root;
    options.threads = parse_threads;
    // read_mesh_file's choice of reader, keeping what only the assimp module's result has.
    loaders::ObjResult result;
    if (loaders::is_assimp_extension(path)) {
        loaders::AssimpResult read = loaders::read_assimp(path, options);
        result.mesh = std::move(read.mesh);
        result.diagnostics = std::move(read.diagnostics);
        out.shapes = std::move(read.shapes);
    } else {
        result = loaders::read_obj(path, options);
    }
    out.diagnostics = std::move(result.diagnostics);
    const loaders::Mesh& m = result.mesh;
    if (as_key && !core::has_errors(out.diagnostics) && m.indices.empty() && m.line_indices.empty() &&
        m.point_indices.empty()) {
        out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, path.string(),
                                             "no triangles, lines or points to draw"));
    }
    out.mesh = std::move(result.mesh);
    return out;
}

/// Reads `paths` (keys, and the last one framing-only when `last_framing`) on up to `threads`
/// threads (0 = all cores): the files side by side (a pair: A and B at once), each file's own
/// parse on its share of the threads (ObjOptions::threads; a single file gets them all). Each
/// result lands in its file's slot, so what the caller sees does not depend on the thread count.
/// An exception from a reader (out of memory) is rethrown here, the first file's first, once
/// every thread has stopped; when no thread can be started the calling thread reads everything.
std::vector<LoadedMesh> load_meshes(const std::vector<std::filesystem::path>& paths, bool last_framing, int threads,
                                    const core::Limits& limits, const std::filesystem::path& asset_root) {
    std::vector<LoadedMesh> out(paths.size());
    std::vector<std::exception_ptr> failures(paths.size());
    std::atomic<std::size_t> next{0};
    int parse_threads = 1;  // each file's share, set below before any thread starts
    auto work = [&] {
        for (std::size_t i = next++; i < paths.size(); i = next++) {
            try {
                out[i] = load_mesh(paths[i], !(last_framing && i + 1 == paths.size()), limits, asset_root, parse_threads);
            } catch (...) {
                failures[i] = std::current_exception();
            }
        }
    };
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t budget = threads > 0 ? static_cast<std::size_t>(threads) : cores;
    const std::size_t wanted = std::min<std::size_t>(budget, paths.size());
    parse_threads = static_cast<int>(std::max<std::size_t>(1, budget / std::max<std::size_t>(wanted, 1)));
    {
        // std::thread, joined below: libc++ has std::jthread only from version 18. Nothing
        // can throw between the first start and the joins (work() keeps its exceptions).
        std::vector<std::thread> helpers;
        for (std::size_t t = 1; t < wanted; ++t) {
            try {
                helpers.emplace_back(work);
            } catch (const std::system_error&) {
                break;  // no more threads (an address-space limit): the started ones take the rest
            } catch (const std::bad_alloc&) {
                break;
            }
        }
        work();
        for (std::thread& helper : helpers) helper.join();
    }
    for (const std::exception_ptr& failure : failures) {
        if (failure) std::rethrow_exception(failure);
    }
    return out;
}

/// frame_from_mesh without the copy: the vertex arrays move into the frame, the materials and
/// triangle_material stay in `mesh` (for convert_materials).
morph::Frame take_frame(loaders::Mesh& mesh) {
    morph::Frame frame;
    frame.positions = std::move(mesh.positions);
    frame.normals = std::move(mesh.normals);
    frame.texcoords = std::move(mesh.texcoords);
    frame.colors = std::move(mesh.colors);
    frame.indices = std::move(mesh.indices);
    return frame;
}

/// The sphere auto-framing fits: A's, or for a keyframe scene the first key's, so that display
/// frames between different keys share one camera (as `mmm sequence` does) and never jump.
/// `first_key` is that first key's file when it is not A (read by load_meshes).
BoundingSphere framing_sphere(const morph::Frame& a, const std::optional<LoadedMesh>& first_key,
                              std::vector<core::Diagnostic>& diagnostics) {
    if (!first_key) return bounding_sphere(a.positions);
    append(diagnostics, first_key->diagnostics);
    return bounding_sphere(first_key->mesh.positions);
}

}  // namespace

std::optional<core::Diagnostic> mesh_file_problem(const std::filesystem::path& path) {
    const std::string name = path.string();
    // A missing file is left to the reader, which says so in its own words.
    if (const std::string problem = input_file_problem(path); !problem.empty() && problem != "not found") {
        return make_error(core::DiagCode::file_unreadable, name, problem);
    }
    // The formats of the assimp module are binary or their own text: assimp checks them.
    if (loaders::is_assimp_extension(path)) return std::nullopt;
    const std::string ext = lower_extension(path);
    if (ext != ".obj") {
        return make_error(core::DiagCode::wrong_format, name,
                          "mmm reads Wavefront OBJ meshes (.obj); " +
                              (ext.empty() ? std::string("this file has no extension") : "this file's extension is '" + ext + "'"));
    }
    if (starts_binary(path)) {
        return make_error(core::DiagCode::wrong_format, name, "not a Wavefront OBJ file: the content is binary");
    }
    return std::nullopt;
}

morph::Frame frame_from_mesh(const loaders::Mesh& mesh) {
    morph::Frame frame;
    frame.positions = mesh.positions;
    frame.normals = mesh.normals;
    frame.texcoords = mesh.texcoords;
    frame.colors = mesh.colors;
    frame.indices = mesh.indices;
    return frame;
}

/// Every field of a texture map; std::tie compares them with ==.
static auto map_fields(const loaders::TextureMap& m) {
    return std::tie(m.path, m.offset, m.scale, m.turbulence, m.clamp, m.blend_u, m.blend_v, m.bump_multiplier,
                    m.mm_base, m.mm_gain, m.imfchan, m.type, m.texres);
}

/// Every field of a material but defined_at, maps included.
static bool same_material(const loaders::Material& a, const loaders::Material& b) {
    const auto values = [](const loaders::Material& m) {
        return std::tie(m.name, m.ambient, m.diffuse, m.specular, m.emission, m.shininess, m.optical_density,
                        m.dissolve, m.illum);
    };
    const auto maps = [](const loaders::Material& m) {
        return std::array{&m.map_Ka, &m.map_Kd, &m.map_Ks, &m.map_Ns, &m.map_d, &m.map_bump};
    };
    const auto ma = maps(a), mb = maps(b);
    return values(a) == values(b) && std::equal(ma.begin(), ma.end(), mb.begin(), [](const auto* x, const auto* y) {
               return map_fields(*x) == map_fields(*y);
           });
}

bool same_materials(const KeyMaterials& a, const KeyMaterials& b) {
    return a.triangle_material == b.triangle_material &&
           std::equal(a.materials.begin(), a.materials.end(), b.materials.begin(), b.materials.end(), same_material);
}

raster::Material material_from_mtl(const loaders::Material& m) {
    raster::Material out;
    out.ambient = glm::vec4(m.ambient, 1.0f);
    // GL takes the fragment's alpha from the diffuse alpha (§2.14.1); MTL's d is that alpha.
    out.diffuse = glm::vec4(m.diffuse, m.dissolve);
    out.specular = glm::vec4(m.specular, 1.0f);
    out.emission = glm::vec4(m.emission, 1.0f);
    out.shininess = raster::shininess_from_ns(m.shininess);
    return out;
}

BoundingSphere bounding_sphere(const std::vector<glm::vec3>& positions) {
    BoundingSphere sphere;
    if (positions.empty()) return sphere;
    glm::vec3 lo = positions[0], hi = positions[0];
    for (const glm::vec3& p : positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    sphere.centre = (lo + hi) * 0.5f;
    float max_d2 = 0.0f;
    for (const glm::vec3& p : positions) {
        const glm::vec3 d = p - sphere.centre;
        max_d2 = std::max(max_d2, glm::dot(d, d));
    }
    const float radius = std::sqrt(max_d2);
    sphere.radius = (radius > 0.0f && std::isfinite(radius)) ? radius : 1.0f;
    return sphere;
}

raster::Camera frame_camera(const CameraSpec& spec, glm::vec3 centre, float radius, float aspect) {
    raster::Camera camera;
    camera.up = spec.up;
    camera.fovy_degrees = spec.fovy_degrees;
    camera.target = spec.target.value_or(centre);
    if (spec.eye) {
        camera.eye = *spec.eye;
        camera.z_near = spec.z_near.value_or(0.1f);
        camera.z_far = spec.z_far.value_or(100.0f);
        return camera;
    }
    // A sphere of radius r seen under a half-angle a touches the view cone at distance
    // d = r / sin(a). projection_matrix gives cot(a) exactly as the renderer uses it (column 1
    // row 1 is f = cot(fovy/2), column 0 row 0 is f / aspect); 1/sin = sqrt(1 + cot²).
    const glm::mat4 projection = raster::projection_matrix(camera, aspect);
    const float cot = std::max(projection[0][0], projection[1][1]);
    const float distance = radius * std::sqrt(1.0f + cot * cot) * 1.05f;
    glm::vec3 direction = spec.frame_from;
    if (glm::dot(direction, direction) == 0.0f) direction = glm::vec3(0.0f, 0.0f, 1.0f);
    camera.eye = camera.target + glm::normalize(direction) * distance;
    // The sphere lies between d - r and d + r; keep some room so clipping never cuts the mesh.
    camera.z_near = spec.z_near.value_or((distance - radius) * 0.5f);
    camera.z_far = spec.z_far.value_or((distance + radius) * 2.0f);
    return camera;
}

SceneAssets load_assets(const SceneSpec& spec) { return load_assets(spec, choose_frame(spec).keys); }

/// The frames of a model source's animation (all frames when it names none), one key each, all
/// named by the file. An unknown animation is an error listing the ones the file has.
static std::vector<loaders::Mesh> animation_keys(const Md2Keyframes& model, std::vector<loaders::Md2Frame>& frames,
                                                 const std::vector<loaders::Md2Animation>& animations, SceneAssets& out) {
    std::vector<loaders::Mesh> meshes;
    std::size_t first = 0, count = frames.size();
    if (!model.animation.empty()) {
        const auto animation = std::find_if(animations.begin(), animations.end(),
                                            [&](const loaders::Md2Animation& a) { return a.name == model.animation; });
        if (animation == animations.end()) {
            std::string names;
            for (const loaders::Md2Animation& a : animations) names += (names.empty() ? "" : ", ") + a.name;
            out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, model.path.string(),
                                                 "no animation '" + model.animation + "' (the file has: " + names + ")"));
            return meshes;
        }
        first = animation->first_frame;
        count = animation->frame_count;
    }
    if (count == 0) {
        out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, model.path.string(), "no frames to draw"));
        return meshes;
    }
    for (std::size_t f = first; f < first + count; ++f) {
        meshes.push_back(std::move(frames[f].mesh));
        out.key_names.push_back(model.path.string());
    }
    return meshes;
}

/// The keys of an MD2 source.
static std::vector<loaders::Mesh> read_md2_keys(const SceneSpec& spec, const Md2Keyframes& md2, SceneAssets& out) {
    loaders::Md2Options options;
    options.normals = md2.normals;
    options.limits = spec.limits;
    options.asset_root = spec.asset_root;
    // A given texture0 is the model's skin: nothing is looked for or reported, and the frames
    // get the same skin material a skin found next to the file brings, so the pixels do not
    // depend on how the skin was named.
    if (spec.texture0.path) options.skin = spec.texture0.path->string();
    loaders::Md2Result result = loaders::read_md2(md2.path, options);
    append(out.diagnostics, result.diagnostics);
    if (!result.ok()) return {};
    return animation_keys(md2, result.model.frames, result.model.animations, out);
}

/// The keys of an MD3 source (the Md2Keyframes source plays both): a given texture0 is its skin,
/// as for an MD2.
static std::vector<loaders::Mesh> read_md3_keys(const SceneSpec& spec, const Md2Keyframes& md3, SceneAssets& out) {
    loaders::Md3Options options;
    options.limits = spec.limits;
    options.asset_root = spec.asset_root;
    if (spec.texture0.path) options.skin = spec.texture0.path->string();
    loaders::Md3Result result = loaders::read_md3(md3.path, options);
    append(out.diagnostics, result.diagnostics);
    if (!result.ok()) return {};
    return animation_keys(md3, result.model.frames, result.model.animations, out);
}

/// An MDL's first skin painted with the source's palette, as the frames' material (its key in
/// `painted`). A skin over the texture limit is an error.
static void paint_mdl_skin(const SceneSpec& spec, const Md2Keyframes& mdl, loaders::MdlModel& model,
                           std::vector<PaintedImage>& painted, SceneAssets& out) {
    const loaders::MdlPaletteResult palette = loaders::read_mdl_palette(mdl.palette, spec.limits);
    append(out.diagnostics, palette.diagnostics);
    if (!palette.ok()) return;
    const std::uint64_t pixels = std::uint64_t(model.skin_width) * std::uint64_t(model.skin_height);
    if (pixels > spec.limits.max_texture_pixels) {
        out.diagnostics.push_back(make_error(core::DiagCode::too_large, mdl.path.string(),
                                             "skin 0 is " + std::to_string(model.skin_width) + " x " +
                                                 std::to_string(model.skin_height) + " texels, over the texture limit of " +
                                                 std::to_string(spec.limits.max_texture_pixels) + " (--max-texture-pixels)"));
        return;
    }
    const std::string key = mdl.path.generic_string() + "#skin0";
    painted.push_back(PaintedImage{key, loaders::mdl_skin_image(model, 0, 0, palette.palette)});
    const std::vector<loaders::Material> materials = [&] {
        loaders::Material m;  // the skin's colours as painted, as an MD2 skin's material
        m.name = "skin";
        m.ambient = glm::vec3(0.0f);
        m.diffuse = glm::vec3(1.0f);
        m.illum = 1;
        m.map_Kd.path = key;
        return std::vector<loaders::Material>{m};
    }();
    for (loaders::Md2Frame& frame : model.frames) {
        frame.mesh.materials = materials;
        frame.mesh.triangle_material.assign(frame.mesh.triangle_count(), 0);
    }
}

/// The keys of an MDL source (the Md2Keyframes source plays it too): a given texture0 is its
/// skin; else its first skin painted with the palette; else an image named after the model next
/// to it; else untextured, with a warning saying how to texture it.
static std::vector<loaders::Mesh> read_mdl_keys(const SceneSpec& spec, const Md2Keyframes& mdl,
                                                std::vector<PaintedImage>& painted, SceneAssets& out) {
    loaders::MdlOptions options;
    options.limits = spec.limits;
    if (spec.texture0.path) options.skin = spec.texture0.path->string();
    options.find_skin = mdl.palette.empty();
    loaders::MdlResult result = loaders::read_mdl(mdl.path, options);
    append(out.diagnostics, result.diagnostics);
    if (!result.ok()) return {};
    if (!spec.texture0.path && !mdl.palette.empty()) {
        paint_mdl_skin(spec, mdl, result.model, painted, out);
        if (!out.ok()) return {};
    } else if (result.model.skin.empty()) {
        out.diagnostics.push_back(make_warning(
            core::DiagCode::texture_missing, mdl.path.string(),
            "drawn untextured: its skins are indices into Quake's palette, which the file does not hold; give the "
            "palette (--palette palette.lmp) or a skin image (--texture0, or an image named after the model next to it)"));
    }
    return animation_keys(mdl, result.model.frames, result.model.animations, out);
}

bool is_mdl_model(const std::filesystem::path& path) { return lower_extension(path) == ".mdl"; }

bool is_keyframe_model(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".md2" || ext == ".md3" || ext == ".mdl";
}

/// A shape of the base file as a key: the shape's positions and normals (the base's when it has
/// none) with the rest of the base's layout. No materials: texture unit 1 then falls back to
/// unit 0's texture, as the base's own materials would give it.
static loaders::Mesh shape_key(const loaders::Mesh& base, loaders::AssimpShape& shape) {
    loaders::Mesh key;
    key.positions = std::move(shape.positions);
    key.normals = shape.normals.empty() ? base.normals : std::move(shape.normals);
    key.texcoords = base.texcoords;
    key.colors = base.colors;
    key.indices = base.indices;
    key.line_indices = base.line_indices;
    key.line_material = base.line_material;
    key.point_indices = base.point_indices;
    key.point_material = base.point_material;
    key.primitive_order = base.primitive_order;
    return key;
}

/// The quoted names of a file's shapes, for messages.
static std::string shape_list(const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& name : names) list += (list.empty() ? "'" : ", '") + name + "'";
    return list;
}

std::string file_shape_weights(const BlendShapes& source, const SceneAssets& assets, std::vector<float>& weights) {
    weights = assets.shape_weights;
    const std::string file = assets.key_names.empty() ? std::string() : assets.key_names[0];
    if (!source.weights.empty()) {
        if (source.weights.size() != weights.size()) {
            return "blend_shapes.weights: " + std::to_string(source.weights.size()) + " weights for the " +
                   std::to_string(weights.size()) + " blend shapes of " + file + " (" + shape_list(assets.shape_names) +
                   "): give one per shape, in this order, or name them";
        }
        weights = source.weights;
        return {};
    }
    for (const auto& [name, weight] : source.named_weights) {
        bool found = false;
        for (std::size_t i = 0; i < weights.size(); ++i) {
            if (assets.shape_names[i] != name) continue;
            weights[i] = weight;
            found = true;
        }
        if (!found) return "blend_shapes.weights: " + file + " has no blend shape '" + name + "' (it has " + shape_list(assets.shape_names) + ")";
    }
    return {};
}

/// A blend_shapes source without targets: the base file's own shapes become keys[1...].
static void add_file_shapes(const BlendShapes& source, LoadedMesh& base, std::vector<loaders::Mesh>& meshes, SceneAssets& out) {
    const std::string file = out.key_names[0];
    if (base.shapes.empty()) {
        out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, file,
                                             "blend_shapes gives no targets, and the file has no blend shapes of its own "
                                             "(give blend_shapes.targets)"));
        return;
    }
    out.file_shapes = true;
    for (loaders::AssimpShape& shape : base.shapes) {
        out.shape_names.push_back(shape.name);
        out.shape_weights.push_back(shape.weight);
        out.key_names.push_back(file + " (blend shape '" + shape.name + "')");
        meshes.push_back(shape_key(meshes[0], shape));
    }
    base.shapes.clear();
    std::vector<float> weights;
    if (const std::string problem = file_shape_weights(source, out, weights); !problem.empty()) {
        out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, file, problem));
    }
}

/// `to` = `from`, a big list's storage in whole huge pages (core/huge_pages.hpp): a copy into a
/// plain vector faults its ends in 4 KiB at a time.
template <class T>
static void copy_in_huge_pages(std::vector<T>& to, const std::vector<T>& from) {
    to.clear();
    core::reserve_in_huge_pages(to, from.size());
    to.assign(from.begin(), from.end());
}

/// Room in huge pages for the arrays morph_into writes for keys shaped like `like`.
static void reserve_frame(const morph::Frame& like, morph::Frame& out) {
    core::reserve_in_huge_pages(out.positions, like.positions.size());
    core::reserve_in_huge_pages(out.normals, like.normals.size());
    core::reserve_in_huge_pages(out.texcoords, like.texcoords.size());
    core::reserve_in_huge_pages(out.colors, like.colors.size());
    core::reserve_in_huge_pages(out.indices, like.indices.size());
}

/// load_assets once the meshes are read: keys, the layout check, materials, lights, camera.
static void finish_assets(const SceneSpec& spec, std::vector<loaders::Mesh>& meshes,
                          const std::optional<LoadedMesh>& framing, SceneAssets& out,
                          const std::vector<PaintedImage>& painted = {});

SceneAssets load_assets(const SceneSpec& spec, const std::vector<std::filesystem::path>& paths) {
    if (const GltfScene* gltf = std::get_if<GltfScene>(&spec.source)) return load_gltf_assets(spec, *gltf);
    SceneAssets out;
    if (const Md2Keyframes* md2 = std::get_if<Md2Keyframes>(&spec.source)) {
        const std::string extension = lower_extension(md2->path);
        if (!md2->palette.empty() && extension != ".mdl") {
            out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, md2->path.string(),
                                                 "a palette is for a Quake I MDL model's skins, not this model's"));
            return out;
        }
        std::vector<PaintedImage> painted;
        std::vector<loaders::Mesh> meshes = extension == ".md3"   ? read_md3_keys(spec, *md2, out)
                                            : extension == ".mdl" ? read_mdl_keys(spec, *md2, painted, out)
                                                                  : read_md2_keys(spec, *md2, out);
        if (out.ok()) finish_assets(spec, meshes, std::nullopt, out, painted);
        return out;
    }
    // The first key of a keyframe scene, when it is not the first loaded, is read with the
    // others (for framing).
    const Keyframes* keyframes = std::get_if<Keyframes>(&spec.source);
    const bool framing_file = keyframes && !keyframes->meshes.empty() && keyframes->meshes.front() != paths.front();
    std::vector<std::filesystem::path> files = paths;
    if (framing_file) files.push_back(keyframes->meshes.front());
    std::vector<LoadedMesh> loaded = load_meshes(files, framing_file, spec.threads, spec.limits, spec.asset_root);
    std::optional<LoadedMesh> framing;
    if (framing_file) {
        framing = std::move(loaded.back());
        loaded.pop_back();
    }

    std::vector<loaders::Mesh> meshes;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        out.key_names.push_back(paths[i].string());
        append(out.diagnostics, loaded[i].diagnostics);
        meshes.push_back(std::move(loaded[i].mesh));
    }
    const BlendShapes* shapes = std::get_if<BlendShapes>(&spec.source);
    if (shapes != nullptr && shapes->targets.empty() && out.ok()) add_file_shapes(*shapes, loaded[0], meshes, out);
    loaded.clear();
    if (out.ok()) finish_assets(spec, meshes, framing, out);
    return out;
}

static void finish_assets(const SceneSpec& spec, std::vector<loaders::Mesh>& meshes,
                          const std::optional<LoadedMesh>& framing, SceneAssets& out,
                          const std::vector<PaintedImage>& painted) {
    for (loaders::Mesh& mesh : meshes) out.keys.push_back(take_frame(mesh));
    for (std::size_t i = 1; i < out.keys.size(); ++i) {
        std::string problem = morph::check_compatible(out.keys[0], out.keys[i], out.key_names[0], out.key_names[i]);
        if (!problem.empty()) {
            out.diagnostics.push_back(make_error(core::DiagCode::mesh_mismatch, out.key_names[i],
                                                 "cannot morph: " + problem));
        }
    }
    if (!out.ok()) return;

    copy_in_huge_pages(out.triangle_material, meshes[0].triangle_material);
    out.lines_points = lines_and_points_of(meshes[0]);
    for (std::size_t i = 1; i < meshes.size(); ++i) {
        if (!(lines_and_points_of(meshes[i]) == out.lines_points)) {
            out.diagnostics.push_back(make_error(core::DiagCode::mesh_mismatch, out.key_names[i],
                                                 "cannot morph: its lines or points differ from " + out.key_names[0] + "'s"));
        }
    }
    if (!out.ok()) return;
    convert_materials(spec, meshes[0], meshes.size() > 1 ? &meshes[1] : nullptr, painted, out);
    for (loaders::Mesh& mesh : meshes) {
        out.key_materials.push_back(KeyMaterials{std::move(mesh.materials), std::move(mesh.triangle_material)});
    }
    fill_scene_options(spec, out.scene);
    fill_lights(spec, out.scene);
    const BoundingSphere sphere = framing_sphere(out.keys[0], framing, out.diagnostics);
    if (!out.ok()) return;
    const float aspect = static_cast<float>(spec.width) / static_cast<float>(spec.height);
    out.scene.camera = frame_camera(spec.camera, sphere.centre, sphere.radius, aspect);
    if (const std::string problem = camera_problem(out.scene.camera); !problem.empty()) {
        out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, out.key_names[0], problem));
    }
}

raster::DrawMesh PreparedScene::mesh() const {
    raster::DrawMesh m;
    m.positions = frame.positions;
    m.normals = frame.normals;
    m.texcoords = frame.texcoords;
    m.colors = frame.colors;
    m.indices = frame.indices;
    m.triangle_material = triangle_material;
    m.texcoords1 = texcoords1;
    m.line_indices = lines_points.line_indices;
    m.line_material = lines_points.line_material;
    m.point_indices = lines_points.point_indices;
    m.point_material = lines_points.point_material;
    m.order = lines_points.order;
    return m;
}

bool LinesAndPoints::operator==(const LinesAndPoints& o) const {
    const auto same_runs = [](const raster::PrimitiveRun& a, const raster::PrimitiveRun& b) {
        return a.kind == b.kind && a.count == b.count;
    };
    return line_indices == o.line_indices && line_material == o.line_material && point_indices == o.point_indices &&
           point_material == o.point_material &&
           std::equal(order.begin(), order.end(), o.order.begin(), o.order.end(), same_runs);
}

LinesAndPoints lines_and_points_of(const loaders::Mesh& mesh) {
    LinesAndPoints out;
    out.line_indices = mesh.line_indices;
    out.line_material = mesh.line_material;
    out.point_indices = mesh.point_indices;
    out.point_material = mesh.point_material;
    for (const loaders::PrimitiveRun& run : mesh.primitive_order) {
        out.order.push_back({static_cast<raster::PrimitiveKind>(run.kind), run.count});
    }
    return out;
}

/// Positions beyond float (an extrapolating t) would be skipped by the rasterizer, drawing a
/// picture with holes: refused instead.
static void check_finite(PreparedScene& prepared, float t, const std::string& file) {
    if (const std::string problem = first_non_finite(prepared.frame); !problem.empty()) {
        prepared.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, file, morph_overflow_message(t, problem)));
    }
}

std::string morph_overflow_message(float t, const std::string& problem) {
    char text[64];
    std::snprintf(text, sizeof text, "the morph at t = %g overflows: ", static_cast<double>(t));
    return text + problem;
}

std::string morph_overflow(const morph::Frame& frame, float t) {
    const std::string problem = first_non_finite(frame);
    return problem.empty() ? problem : morph_overflow_message(t, problem);
}

/// prepare_frame but for the raster scene and triangle_material, which the caller copies or moves in.
static PreparedScene morph_frame(const SceneAssets& assets, const SceneSpec& spec, std::size_t from, std::size_t to,
                                 float t) {
    PreparedScene prepared;
    prepared.diagnostics = assets.diagnostics;
    // Always through morph(), even for a single mesh (a→a), so `render A.obj` and
    // `render A.obj B.obj --t 0` draw the very same arrays (normals renormalised the same way).
    morph::MorphOptions options;
    options.morph_texcoords = spec.morph_texcoords;
    reserve_frame(assets.keys[from], prepared.frame);
    morph::morph_into(assets.keys[from], assets.keys[to], t, options, prepared.frame);
    check_finite(prepared, t, assets.key_names[to]);
    return prepared;
}

PreparedScene prepare_frame(const SceneAssets& assets, const SceneSpec& spec, std::size_t from, std::size_t to,
                            float t, float blend) {
    PreparedScene prepared = morph_frame(assets, spec, from, to, t);
    prepared.scene = assets.scene;
    prepared.scene.blend = blend;
    copy_in_huge_pages(prepared.triangle_material, assets.triangle_material);
    prepared.texcoords1 = assets.texcoords1;
    prepared.lines_points = assets.lines_points;
    return prepared;
}

/// The glTF morph-target path: the base plus weighted full-mesh targets (morph::blend_shapes).
static PreparedScene blend_shapes_frame(const SceneAssets& assets, const SceneSpec& spec, const FrameChoice& choice) {
    PreparedScene prepared;
    prepared.diagnostics = assets.diagnostics;
    morph::MorphOptions options;
    options.morph_texcoords = spec.morph_texcoords;
    const std::span<const morph::Frame> targets(assets.keys.data() + 1, assets.keys.size() - 1);
    prepared.frame = morph::blend_shapes(assets.keys[0], targets, choice.weights, options);
    if (const std::string problem = first_non_finite(prepared.frame); !problem.empty()) {
        prepared.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, assets.key_names[0],
                                                  "the blend shapes overflow: " + problem));
    }
    return prepared;
}

/// The file's own shapes weighted as the spec's blend_shapes source says.
static PreparedScene file_shapes_frame(const SceneAssets& assets, const SceneSpec& spec, const FrameChoice& choice) {
    FrameChoice weighted = choice;
    const BlendShapes* source = std::get_if<BlendShapes>(&spec.source);
    const std::string problem = source != nullptr ? file_shape_weights(*source, assets, weighted.weights)
                                                  : "the scene's source is not blend_shapes";
    if (problem.empty()) return blend_shapes_frame(assets, spec, weighted);
    PreparedScene prepared;
    prepared.diagnostics = assets.diagnostics;
    prepared.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, assets.key_names[0], problem));
    return prepared;
}

PreparedScene prepare_frame(const SceneAssets& assets, const SceneSpec& spec, const FrameChoice& choice) {
    PreparedScene prepared = assets.file_shapes    ? file_shapes_frame(assets, spec, choice)
                             : choice.weights.empty() ? morph_frame(assets, spec, choice.from, choice.to, choice.t)
                                                      : blend_shapes_frame(assets, spec, choice);
    prepared.scene = assets.scene;
    prepared.scene.blend = choice.blend;
    copy_in_huge_pages(prepared.triangle_material, assets.triangle_material);
    prepared.texcoords1 = assets.texcoords1;
    prepared.lines_points = assets.lines_points;
    return prepared;
}

PreparedScene prepare_scene(const SceneSpec& spec) { return Player(spec, KeyLoading::pairwise).prepare(spec); }

raster::Framebuffer render_scene(const PreparedScene& prepared, int threads, raster::DrawStats* stats) {
    raster::DrawOptions options;
    options.threads = threads;
    return render_scene(prepared, options, stats);
}

raster::Framebuffer render_scene(const PreparedScene& prepared, const raster::DrawOptions& options, raster::DrawStats* stats) {
    raster::Framebuffer fb;
    const raster::DrawStats s = raster::render(prepared.mesh(), prepared.scene, options, fb);
    if (stats) *stats = s;
    return fb;
}

namespace {

core::Image image_of(const raster::Framebuffer& fb) {
    core::Image image;
    image.width = fb.width;
    image.height = fb.height;
    // glm::vec4 is four packed floats, in the order r, g, b, a: one block copy.
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
    if (!fb.keep.color && fb.keep.rgba8) {
        // v / 255, which the 8-bit writers round back to v: the same file as from the colour.
        image.rgba.resize(fb.rgba8.size());
        for (std::size_t i = 0; i < fb.rgba8.size(); ++i) image.rgba[i] = static_cast<float>(fb.rgba8[i]) / 255.0f;
        return image;
    }
    image.rgba.resize(fb.color.size() * 4);
    if (!fb.color.empty()) std::memcpy(image.rgba.data(), fb.color.data(), fb.color.size() * sizeof(glm::vec4));
    return image;
}

imageio::WriteImageOptions write_options(const std::filesystem::path& path, const OutputSpec& output, bool& depth) {
    const bool exr = lower_extension(path) == ".exr";
    imageio::WriteImageOptions options;
    options.pixel_type = output.pixel_type.value_or(exr ? core::PixelType::float32 : core::PixelType::uint8);
    depth = output.depth.value_or(exr);
    options.output.force = output.force;
    options.png_compression = output.png_compression.value_or(-1);
    return options;
}

template <typename T>
void release(std::vector<T>& v) {
    std::vector<T>().swap(v);
}

}  // namespace

std::string write_framebuffer(const std::filesystem::path& path, const raster::Framebuffer& fb,
                              const OutputSpec& output) {
    bool depth = false;
    imageio::WriteImageOptions options = write_options(path, output, depth);
    if (depth) options.extra_channel = fb.depth;
    return imageio::write_image(path, image_of(fb), options);
}

std::string write_framebuffer(const std::filesystem::path& path, raster::Framebuffer&& fb, const OutputSpec& output) {
    bool depth = false;
    imageio::WriteImageOptions options = write_options(path, output, depth);
    // The framebuffer goes as soon as its copy is made, so the writer's own buffers do not come
    // on top of it: the peak is the float image plus what write_image needs.
    if (depth) options.extra_channel = std::move(fb.depth);
    release(fb.depth);
    const core::Image image = image_of(fb);
    release(fb.color);
    release(fb.rgba8);
    return imageio::write_image(path, image, options);
}

namespace {

// The PNG path of render_to_file: bands of 8-bit rows straight into the encoder.
std::string stream_png(const PreparedScene& prepared, const raster::DrawOptions& options, const std::filesystem::path& path,
                       const OutputSpec& output, raster::DrawStats* stats) {
    const int level = output.png_compression.value_or(-1);
    if (level < -1 || level > 9) return "PNG compression level must be 0..9 (or -1)";
    const int width = std::clamp(prepared.scene.width, 0, raster::k_max_frame_side);
    const int height = std::clamp(prepared.scene.height, 0, raster::k_max_frame_side);
    if (width == 0 || height == 0) return "image size does not match its pixel array";
    core::OutputOptions file;
    file.force = output.force;
    // The rows go into the target's temporary as they are encoded; a target that cannot be
    // written is refused before anything is drawn.
    imageio::PngRowWriter writer(path, width, height, level, file, options.threads);
    if (!writer.error().empty()) return writer.error();
    bool out_of_memory = false;
    raster::BandOutput bands;
    bands.planes = raster::Planes{true, false, false};
    bands.write = [&](const raster::FrameBand& band) {
        try {
            return writer.add_rows(band.rgba8, band.rows);
        } catch (const std::bad_alloc&) {  // the encoder's buffer could not grow
            out_of_memory = true;
            return false;
        }
    };
    const raster::DrawStats s = raster::render_bands(prepared.mesh(), prepared.scene, options, bands);
    if (stats) *stats = s;
    if (out_of_memory) throw std::bad_alloc();
    if (!writer.error().empty()) return writer.error();
    if (s.cancelled) return "the draw was cancelled";
    return writer.finish();
}

}  // namespace

std::string render_to_file(const PreparedScene& prepared, const raster::DrawOptions& options, const std::filesystem::path& path,
                           const OutputSpec& output, raster::DrawStats* stats) {
    if (lower_extension(path) == ".png") return stream_png(prepared, options, path, output, stats);
    bool depth = false;
    (void)write_options(path, output, depth);
    raster::Framebuffer fb;
    fb.keep = raster::Planes{false, true, depth};
    const raster::DrawStats s = raster::render(prepared.mesh(), prepared.scene, options, fb);
    if (stats) *stats = s;
    if (s.cancelled) return "the draw was cancelled";
    return write_framebuffer(path, std::move(fb), output);
}

}  // namespace mmm::scene

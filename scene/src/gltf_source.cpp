// The glTF source (GltfScene): a file's node hierarchy at one moment, drawn as one mesh.
//
// For each node of the scene with a mesh (loaders::draw_list, depth first), each primitive is
// morphed by the node's weights (morph_primitive) and placed by the node's world matrix
// (transform_mesh); the primitives are concatenated, each triangle keeping its material. The
// mapping of glTF's materials, texcoords and cameras onto GL 1.x is in scene/SCENE.md
// ("gltf") and loaders/README.md ("glTF").
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "mmm/loaders/float_chars.hpp"
#include "mmm/loaders/gltf.hpp"
#include "mmm/scene/scene.hpp"
#include "mmm/scene/timeline.hpp"
#include "scene_internal.hpp"

namespace mmm::scene {

using namespace detail;

namespace {

std::string animation_label(const loaders::GltfModel& model, std::size_t i) {
    const std::string& name = model.animations[i].name;
    std::string label = name.empty() ? std::string("#") : std::string("'");
    label += name.empty() ? std::to_string(i) : name + "'";
    return label;
}

std::string animation_list(const loaders::GltfModel& model) {
    if (model.animations.empty()) return "the file has none";
    std::string list;
    for (std::size_t i = 0; i < model.animations.size(); ++i) list += (i ? ", " : "") + animation_label(model, i);
    return "the file has: " + list;
}

bool all_digits(const std::string& s) {
    return !s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos;
}

/// The animation `gltf.animation` names: -1 for none ("" = the rest pose), else its index. A
/// name the file lacks is an error listing the ones it has; "#N" (and, for the command line, a
/// bare number no animation is called) is index N.
int find_animation(const loaders::GltfModel& model, const GltfScene& gltf, std::vector<core::Diagnostic>& diagnostics) {
    const std::string& wanted = gltf.animation;
    if (wanted.empty()) return -1;
    for (std::size_t i = 0; i < model.animations.size(); ++i) {
        if (!model.animations[i].name.empty() && model.animations[i].name == wanted) return static_cast<int>(i);
    }
    std::string digits = wanted[0] == '#' ? wanted.substr(1) : wanted;
    if (all_digits(digits) && std::stoul(digits) < model.animations.size()) return std::stoi(digits);
    const std::string shown = wanted[0] == '#' ? wanted : "'" + wanted + "'";
    diagnostics.push_back(make_error(core::DiagCode::invalid_scene, gltf.path.string(),
                                     "animations: no animation " + shown + " (" + animation_list(model) + ")"));
    return -2;
}

/// Seconds as the float the model is posed at, in the fewest digits that read back to it, so
/// two different moments never print alike.
std::string seconds_text(double s) {
    char text[32];
    const auto end = loaders::float_to_chars(text, text + sizeof text, static_cast<float>(s)).ptr;
    return std::string(text, end);
}

/// The moment drawn, checked against the animation: a frame or time past its end (or given
/// without an animation) is an error, so a typo in the frame number is not a still last frame.
std::optional<float> checked_seconds(const loaders::GltfModel& model, const GltfScene& gltf, int animation,
                                     std::vector<core::Diagnostic>& diagnostics) {
    const std::string file = gltf.path.string();
    if (animation < 0) {
        if (gltf.time || gltf.frame != 0) {
            diagnostics.push_back(make_error(core::DiagCode::invalid_scene, file,
                                             "a frame or time needs an animation (" + animation_list(model) + ")"));
            return std::nullopt;
        }
        return 0.0f;
    }
    const double end = model.animations[static_cast<std::size_t>(animation)].end;
    const std::string where = "animations[" + std::to_string(animation) + "] (" + animation_label(model, static_cast<std::size_t>(animation)) + ")";
    if (!gltf.time) {
        const std::int64_t last = Timeline::gltf(end, gltf.display_fps).last_frame();
        if (gltf.frame < 0 || gltf.frame > last) {
            diagnostics.push_back(make_error(
                core::DiagCode::invalid_scene, file,
                where + ": frame " + std::to_string(gltf.frame) + " is past its end (" + seconds_text(end) +
                    " s: frames 0 to " + std::to_string(last) + " at " + seconds_text(gltf.display_fps) + " FPS)"));
            return std::nullopt;
        }
    } else if (static_cast<float>(*gltf.time) > static_cast<float>(end)) {
        // Compared as the float the model is posed at: 4.2 in a scene file (a double) is past
        // the float end 4.2f by a hair that no print shows and that no frame differs by.
        diagnostics.push_back(make_error(core::DiagCode::invalid_scene, file,
                                         where + ": time " + seconds_text(*gltf.time) + " s is past its end (" +
                                             seconds_text(end) + " s)"));
        return std::nullopt;
    }
    return static_cast<float>(gltf_seconds(gltf));
}

int checked_scene(const loaders::GltfModel& model, const GltfScene& gltf, std::vector<core::Diagnostic>& diagnostics) {
    const int scene = gltf.scene >= 0 ? gltf.scene : model.default_scene;
    if (scene >= 0 && static_cast<std::size_t>(scene) < model.scenes.size()) return scene;
    const std::string message = model.scenes.empty()
                                    ? "scenes: the file has no scene to draw"
                                    : "scenes: no scene " + std::to_string(scene) + " (the file has " +
                                          std::to_string(model.scenes.size()) + ")";
    diagnostics.push_back(make_error(core::DiagCode::invalid_scene, gltf.path.string(), message));
    return -1;
}

/// The scene's weights replace every drawn node's (after the animation); a mesh with another
/// target count is an error naming it.
bool apply_fixed_weights(const loaders::GltfModel& model, const GltfScene& gltf, loaders::GltfPose& pose,
                         std::vector<core::Diagnostic>& diagnostics) {
    if (gltf.weights.empty()) return true;
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
        const int mesh = model.nodes[n].mesh;
        if (mesh < 0) continue;
        const std::size_t targets = model.meshes[static_cast<std::size_t>(mesh)].target_count();
        if (targets != gltf.weights.size()) {
            diagnostics.push_back(make_error(core::DiagCode::invalid_scene, gltf.path.string(),
                                             "meshes[" + std::to_string(mesh) + "]: has " + std::to_string(targets) +
                                                 " morph targets, gltf.weights gives " +
                                                 std::to_string(gltf.weights.size())));
            return false;
        }
        pose.weights[n] = gltf.weights;
    }
    return true;
}

bool is_identity(const glm::mat4& m) { return m == glm::mat4(1.0f); }

/// Area-weighted vertex normals (sums in double, in triangle order), for a primitive without
/// NORMAL: the OBJ reader's rule for a file without vn and smoothing groups.
std::vector<glm::vec3> generated_normals(const loaders::Mesh& mesh) {
    std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
        const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
        const glm::dvec3 n = glm::cross(pb - pa, pc - pa);
        sums[a] += n;
        sums[b] += n;
        sums[c] += n;
    }
    std::vector<glm::vec3> normals(sums.size());
    for (std::size_t i = 0; i < sums.size(); ++i) {
        const double length = glm::length(sums[i]);
        normals[i] = length > 0.0 ? glm::vec3(sums[i] / length) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return normals;
}

/// Appends one placed primitive to the drawn mesh. Texcoords become (u, 1 − v): glTF's v = 0 is
/// the image's top row, the rasterizer samples like GL (and OBJ), v = 0 at the bottom. A
/// primitive lacking an attribute others have gets (0, 0) texcoords or white colours.
void append_primitive(const loaders::Mesh& part, std::int32_t material, bool texcoords, bool colors,
                      loaders::Mesh& out) {
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), part.positions.begin(), part.positions.end());
    if (part.normals.empty()) {
        const std::vector<glm::vec3> normals = generated_normals(part);
        out.normals.insert(out.normals.end(), normals.begin(), normals.end());
    } else {
        out.normals.insert(out.normals.end(), part.normals.begin(), part.normals.end());
    }
    if (texcoords) {
        for (std::size_t i = 0; i < part.positions.size(); ++i) {
            const glm::vec2 uv = i < part.texcoords.size() ? part.texcoords[i] : glm::vec2(0.0f, 1.0f);
            out.texcoords.emplace_back(uv.x, 1.0f - uv.y);
        }
    }
    if (colors) {
        for (std::size_t i = 0; i < part.positions.size(); ++i) {
            out.colors.push_back(i < part.colors.size() ? part.colors[i] : glm::vec4(1.0f));
        }
    }
    for (const std::uint32_t index : part.indices) out.indices.push_back(base + index);
    out.triangle_material.insert(out.triangle_material.end(), part.indices.size() / 3, material);
    // Lines and points (modes 0 to 3) likewise; a primitive has one mode, so its run follows
    // the mesh's runs so far.
    for (const std::uint32_t index : part.line_indices) out.line_indices.push_back(base + index);
    out.line_material.insert(out.line_material.end(), part.line_count(), material);
    for (const std::uint32_t index : part.point_indices) out.point_indices.push_back(base + index);
    out.point_material.insert(out.point_material.end(), part.point_count(), material);
    loaders::add_primitive_run(out, loaders::PrimitiveKind::triangles, static_cast<std::uint32_t>(part.triangle_count()));
    loaders::add_primitive_run(out, loaders::PrimitiveKind::lines, static_cast<std::uint32_t>(part.line_count()));
    loaders::add_primitive_run(out, loaders::PrimitiveKind::points, static_cast<std::uint32_t>(part.point_count()));
}

/// True when `world` mirrors (the determinant of its linear part is negative, computed in
/// double): the glTF specification then makes the node's front faces clockwise.
bool mirrors(const glm::mat4& world) {
    const auto at = [&](int c, int r) { return static_cast<double>(world[c][r]); };
    const double det = at(0, 0) * (at(1, 1) * at(2, 2) - at(2, 1) * at(1, 2)) -
                       at(1, 0) * (at(0, 1) * at(2, 2) - at(2, 1) * at(0, 2)) +
                       at(2, 0) * (at(0, 1) * at(1, 2) - at(1, 1) * at(0, 2));
    return det < 0.0;
}

/// Swaps each triangle's last two corners: clockwise front faces become the counter-clockwise
/// ones the rasterizer (and normal generation) takes as front, as glFrontFace(GL_CW) would.
void reverse_winding(std::vector<std::uint32_t>& indices) {
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
}

/// The joint matrices of every skin a drawn node uses (empty for the others), at the pose.
std::vector<std::vector<glm::mat4>> skin_joint_matrices(const loaders::GltfModel& model, const loaders::GltfPose& pose,
                                                        const std::vector<loaders::GltfDrawItem>& items) {
    std::vector<std::vector<glm::mat4>> out(model.skins.size());
    const bool any = std::any_of(items.begin(), items.end(), [](const loaders::GltfDrawItem& i) { return i.skin >= 0; });
    if (!any) return out;
    const std::vector<glm::mat4> world = loaders::world_matrices(model, pose);
    for (const loaders::GltfDrawItem& item : items)
        if (item.skin >= 0 && out[static_cast<std::size_t>(item.skin)].empty())
            out[static_cast<std::size_t>(item.skin)] = loaders::joint_matrices(model.skins[static_cast<std::size_t>(item.skin)], world);
    return out;
}

/// Every drawn node's primitives, morphed and placed, as one mesh. triangle_material holds the
/// glTF material index, or `default_material` for primitives without one.
loaders::Mesh drawn_mesh(const loaders::GltfModel& model, const loaders::GltfPose& pose, int scene,
                         std::int32_t default_material) {
    const std::vector<loaders::GltfDrawItem> items = loaders::draw_list(model, pose, scene);
    bool texcoords = false, colors = false;
    for (const loaders::GltfDrawItem& item : items) {
        for (const loaders::GltfPrimitive& p : model.meshes[static_cast<std::size_t>(item.mesh)].primitives) {
            texcoords = texcoords || !p.mesh.texcoords.empty();
            colors = colors || !p.mesh.colors.empty();
        }
    }
    const std::vector<std::vector<glm::mat4>> joints = skin_joint_matrices(model, pose, items);
    loaders::Mesh out;
    for (const loaders::GltfDrawItem& item : items) {
        for (const loaders::GltfPrimitive& p : model.meshes[static_cast<std::size_t>(item.mesh)].primitives) {
            loaders::Mesh part = loaders::morph_primitive(p, item.weights);
            if (item.skin >= 0 && p.influences > 0) {
                // Skinned: the joints place it, the node's own matrix is not applied (glTF 2.0, "Skins").
                part = loaders::skin_mesh(part, p, joints[static_cast<std::size_t>(item.skin)]);
            } else {
                // An identity world matrix would still renormalise the normals: skipped, so a file
                // without node transforms draws its own bits.
                if (!is_identity(item.world)) part = loaders::transform_mesh(part, item.world);
                if (mirrors(item.world)) reverse_winding(part.indices);
            }
            append_primitive(part, p.material >= 0 ? p.material : default_material, texcoords, colors, out);
        }
    }
    return out;
}

/// The rest pose with every weight 0: what auto-framing fits, the same for every frame.
BoundingSphere rest_sphere(const loaders::GltfModel& model, int scene) {
    loaders::GltfPose pose = loaders::rest_pose(model);
    for (std::vector<float>& w : pose.weights) std::fill(w.begin(), w.end(), 0.0f);
    return bounding_sphere(drawn_mesh(model, pose, scene, 0).positions);
}

/// baseColorFactor is the diffuse and ambient colour (glTF has no ambient; a surface turned from
/// the light shows its base colour times the ambient light, as in GL with ambient = diffuse);
/// specular, emission and shininess stay GL's black and 0 (metallic-roughness has no GL 1.x
/// counterpart). baseColorTexture modulates on unit 0 and, so a dissolve keeps it, unit 1; an
/// embedded image is decoded from its bytes (PNG, OpenEXR), a file through read_image.
raster::Material material_from_gltf(const loaders::GltfModel& model, const loaders::GltfMaterial& g,
                                    const SceneSpec& spec, const std::string& file, TextureTable& textures) {
    raster::Material m;
    m.ambient = glm::vec4(glm::vec3(g.base_color_factor), 1.0f);
    m.diffuse = g.base_color_factor;
    m.specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    std::optional<std::filesystem::path> t0 = spec.texture0.path;
    int embedded = -1;
    if (!t0 && g.base_color_image >= 0) {
        const loaders::GltfImage& image = model.images[static_cast<std::size_t>(g.base_color_image)];
        if (image.path.empty()) {
            const std::string_view bytes(reinterpret_cast<const char*>(image.bytes.data()), image.bytes.size());
            embedded = textures.index_of_bytes("images[" + std::to_string(g.base_color_image) + "]", bytes, file);
        } else {
            t0 = image.path;
        }
    }
    const std::optional<std::filesystem::path> t1 = spec.texture1.path ? spec.texture1.path : t0;
    if (t0) m.texture0 = textures.index_of(*t0, spec.texture0.path.has_value(), file);
    if (t1) m.texture1 = textures.index_of(*t1, spec.texture1.path.has_value(), file);
    if (embedded >= 0) {
        m.texture0 = embedded;
        if (!spec.texture1.path) m.texture1 = embedded;
    }
    apply_overrides(spec.material_overrides, g.name, m);
    return m;
}

/// One raster material per glTF material, then glTF's default material (white, named "" for
/// the overrides) for primitives without one.
void convert_gltf_materials(const loaders::GltfModel& model, const SceneSpec& spec, const std::string& file,
                            raster::Scene& scene, std::vector<core::Diagnostic>& diagnostics) {
    TextureTable textures(scene, diagnostics, needs_sampler_mipmaps(spec), spec.limits);
    for (const loaders::GltfMaterial& g : model.materials) {
        scene.materials.push_back(material_from_gltf(model, g, spec, file, textures));
    }
    scene.materials.push_back(material_from_gltf(model, loaders::GltfMaterial{}, spec, file, textures));
}

/// The first node of the scene (depth first) with a camera.
int camera_node(const loaders::GltfModel& model, int scene) {
    std::vector<std::int32_t> stack(model.scenes[static_cast<std::size_t>(scene)].nodes.rbegin(),
                                    model.scenes[static_cast<std::size_t>(scene)].nodes.rend());
    while (!stack.empty()) {
        const std::int32_t n = stack.back();
        stack.pop_back();
        const loaders::GltfNode& node = model.nodes[static_cast<std::size_t>(n)];
        if (node.camera >= 0) return n;
        stack.insert(stack.end(), node.children.rbegin(), node.children.rend());
    }
    return -1;
}

/// The file's camera as gluLookAt/gluPerspective: the eye at the node's origin looking down its
/// −Z with its +Y up (the inverse of its world matrix, for a rigid one), yfov as fovy; the
/// image's own aspect is used; an infinite far plane (zfar absent) becomes znear × 10^6.
std::optional<raster::Camera> file_camera(const loaders::GltfModel& model, const loaders::GltfPose& pose, int scene,
                                          const std::string& file, std::vector<core::Diagnostic>& diagnostics) {
    const int node = camera_node(model, scene);
    if (node < 0) return std::nullopt;
    const loaders::GltfCamera& c = model.cameras[static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(node)].camera)];
    if (!c.perspective) {
        diagnostics.push_back(make_error(core::DiagCode::invalid_scene, file,
                                         "cameras[" + std::to_string(model.nodes[static_cast<std::size_t>(node)].camera) +
                                             "]: orthographic cameras are not drawn (give gltf.camera false)"));
        return std::nullopt;
    }
    const glm::mat4 world = loaders::world_matrices(model, pose)[static_cast<std::size_t>(node)];
    raster::Camera camera;
    camera.eye = glm::vec3(world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    camera.target = camera.eye + glm::vec3(world * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
    camera.up = glm::vec3(world * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
    camera.fovy_degrees = c.yfov * (180.0f / 3.14159265358979f);
    camera.z_near = c.znear;
    camera.z_far = c.zfar > 0.0f ? c.zfar : c.znear * 1e6f;
    return camera;
}

/// The pose of the moment `gltf` names in `animation` (find_animation's index, -1 for none): the
/// rest pose, the animation sampled, the fixed weights. nullopt (the reason in `diagnostics`) for
/// a moment past the animation's end or weights that do not fit.
std::optional<loaders::GltfPose> checked_pose(const loaders::GltfModel& model, const GltfScene& gltf, int animation,
                                              std::vector<core::Diagnostic>& diagnostics) {
    const std::optional<float> seconds = checked_seconds(model, gltf, animation, diagnostics);
    if (!seconds) return std::nullopt;
    loaders::GltfPose pose = loaders::rest_pose(model);
    if (animation >= 0) loaders::sample_animation(model, model.animations[static_cast<std::size_t>(animation)], *seconds, pose);
    if (!apply_fixed_weights(model, gltf, pose, diagnostics)) return std::nullopt;
    return pose;
}

/// The file's camera with use_camera (a warning when the scene has none), else the scene at rest
/// framed; a camera gluLookAt cannot build is an error. Nothing is placed once `out` has an error.
void place_camera(const loaders::GltfModel& model, const loaders::GltfPose& pose, int scene, const SceneSpec& spec,
                  const GltfScene& gltf, SceneAssets& out) {
    const std::string file = gltf.path.string();
    std::optional<raster::Camera> camera;
    if (gltf.use_camera) {
        camera = file_camera(model, pose, scene, file, out.diagnostics);
        if (!camera && out.ok()) {
            out.diagnostics.push_back(make_warning(core::DiagCode::invalid_scene, file,
                                                   "the scene has no camera node: framed as without gltf.camera"));
        }
    }
    if (!out.ok()) return;
    if (camera) {
        out.scene.camera = *camera;
    } else {
        const BoundingSphere sphere = rest_sphere(model, scene);
        const float aspect = static_cast<float>(spec.width) / static_cast<float>(spec.height);
        out.scene.camera = frame_camera(spec.camera, sphere.centre, sphere.radius, aspect);
    }
    if (const std::string problem = camera_problem(out.scene.camera); !problem.empty()) {
        out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, file, problem));
    }
}

/// The animation a timeline is asked for: none named is an error, since a sequence plays one.
GltfTimeline timeline_of(const loaders::GltfModel& model, const GltfScene& gltf, GltfTimeline out) {
    const int animation = find_animation(model, gltf, out.diagnostics);
    if (animation == -1) {
        out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, gltf.path.string(),
                                             "a sequence needs an animation (" + animation_list(model) + ")"));
    }
    if (animation >= 0) out.end = model.animations[static_cast<std::size_t>(animation)].end;
    return out;
}

loaders::GltfResult read_model(const SceneSpec& spec, const std::filesystem::path& path) {
    loaders::GltfOptions options;
    options.limits = spec.limits;
    options.asset_root = spec.asset_root;
    return loaders::read_gltf(path, options);
}

}  // namespace

/// What a load keeps: the model as read, and its materials and textures as converted. Each step's
/// diagnostics are kept apart, since a pose reports the conversion's only after its own checks.
struct LoadedGltf::Data {
    std::filesystem::path path;
    loaders::GltfModel model;
    std::vector<core::Diagnostic> read_diagnostics;
    raster::Scene materials;  ///< only its materials and textures are filled
    std::vector<core::Diagnostic> material_diagnostics;

    GltfScene named(const GltfScene& moment) const;
};

LoadedGltf LoadedGltf::load(const SceneSpec& spec, const std::filesystem::path& path) {
    auto data = std::make_shared<Data>();
    data->path = path;
    loaders::GltfResult result = read_model(spec, path);
    data->model = std::move(result.model);
    data->read_diagnostics = std::move(result.diagnostics);
    if (!core::has_errors(data->read_diagnostics)) {
        // Converted with the reader's diagnostics in view (the texture table does not repeat a
        // missing-texture warning already given); only the conversion's own are kept, for pose().
        std::vector<core::Diagnostic> diagnostics = data->read_diagnostics;
        convert_gltf_materials(data->model, spec, path.string(), data->materials, diagnostics);
        data->material_diagnostics.assign(diagnostics.begin() + static_cast<std::ptrdiff_t>(data->read_diagnostics.size()),
                                          diagnostics.end());
    }
    LoadedGltf loaded;
    loaded.data_ = std::move(data);
    return loaded;
}

const std::filesystem::path& LoadedGltf::path() const { return data_->path; }

/// `moment` naming the loaded file, so that its messages do.
GltfScene LoadedGltf::Data::named(const GltfScene& moment) const {
    GltfScene gltf = moment;
    gltf.path = path;
    return gltf;
}

GltfTimeline LoadedGltf::timeline(const GltfScene& moment) const {
    const GltfScene gltf = data_->named(moment);
    GltfTimeline out;
    out.diagnostics = data_->read_diagnostics;
    if (!out.ok()) return out;
    return timeline_of(data_->model, gltf, std::move(out));
}

SceneAssets LoadedGltf::pose(const SceneSpec& spec, const GltfScene& moment) const {
    const GltfScene gltf = data_->named(moment);
    const std::string file = gltf.path.string();
    const loaders::GltfModel& model = data_->model;
    SceneAssets out;
    out.diagnostics = data_->read_diagnostics;
    if (!out.ok()) return out;
    const int scene = checked_scene(model, gltf, out.diagnostics);
    const int animation = find_animation(model, gltf, out.diagnostics);
    if (scene < 0 || animation < -1) return out;
    const std::optional<loaders::GltfPose> pose = checked_pose(model, gltf, animation, out.diagnostics);
    if (!pose) return out;
    const auto default_material = static_cast<std::int32_t>(model.materials.size());
    loaders::Mesh mesh = drawn_mesh(model, *pose, scene, default_material);
    if (mesh.indices.empty() && mesh.line_indices.empty() && mesh.point_indices.empty()) {
        out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, file, "no triangles, lines or points to draw"));
        return out;
    }
    out.key_names.push_back(file);
    out.triangle_material = mesh.triangle_material;
    out.lines_points = lines_and_points_of(mesh);
    out.keys.push_back(frame_from_mesh(mesh));
    out.scene.materials = data_->materials.materials;
    out.scene.textures = data_->materials.textures;  // shared, not copied
    append(out.diagnostics, data_->material_diagnostics);
    fill_scene_options(spec, out.scene);
    fill_lights(spec, out.scene);
    place_camera(model, *pose, scene, spec, gltf, out);
    return out;
}

GltfTimeline gltf_timeline(const SceneSpec& spec, const GltfScene& gltf) {
    loaders::GltfResult result = read_model(spec, gltf.path);
    GltfTimeline out;
    out.diagnostics = std::move(result.diagnostics);
    if (!out.ok()) return out;
    return timeline_of(result.model, gltf, std::move(out));
}

SceneAssets load_gltf_assets(const SceneSpec& spec, const GltfScene& gltf) {
    return LoadedGltf::load(spec, gltf.path).pose(spec, gltf);
}

}  // namespace mmm::scene

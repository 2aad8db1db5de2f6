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
#include <span>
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

/// Which attributes the drawn mesh carries: those some drawn primitive has.
struct DrawnAttributes {
    bool texcoords = false, texcoords1 = false, colors = false;
};

/// The drawn mesh and its second texcoord set (DrawMesh::texcoords1).
struct DrawnMesh {
    loaders::Mesh mesh;
    std::vector<glm::vec2> texcoords1;
};

/// glTF's (u, v) as the rasterizer's (u, 1 − v): glTF's v = 0 is the image's top row, the
/// rasterizer samples like GL (and OBJ), v = 0 at the bottom. Missing ones are (0, 0).
void append_texcoords(std::span<const glm::vec2> in, std::size_t count, std::vector<glm::vec2>& out) {
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec2 uv = i < in.size() ? in[i] : glm::vec2(0.0f, 1.0f);
        out.emplace_back(uv.x, 1.0f - uv.y);
    }
}

/// Which materials (glTF's, then its default material last) some primitive draws with COLOR_0:
/// those get GL's colour material (material_from_gltf), and their vertices baseColorFactor ×
/// COLOR_0 (append_primitive), which GL then lights as glTF's base colour.
std::vector<bool> vertex_colored_materials(const loaders::GltfModel& model) {
    std::vector<bool> colored(model.materials.size() + 1, false);
    for (const loaders::GltfMesh& mesh : model.meshes)
        for (const loaders::GltfPrimitive& p : mesh.primitives)
            if (!p.mesh.colors.empty())
                colored[p.material >= 0 && static_cast<std::size_t>(p.material) < model.materials.size()
                            ? static_cast<std::size_t>(p.material)
                            : model.materials.size()] = true;
    return colored;
}

/// Appends one placed primitive to the drawn mesh (texcoords as append_texcoords). Vertex colours:
/// (COLOR_0 or white) × `factor` for a vertex-coloured material, else COLOR_0 or white.
void append_primitive(const loaders::Mesh& part, const loaders::GltfPrimitive& p, std::int32_t material,
                      std::optional<glm::vec4> factor, const DrawnAttributes& attributes, DrawnMesh& drawn) {
    loaders::Mesh& out = drawn.mesh;
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), part.positions.begin(), part.positions.end());
    if (part.normals.empty()) {
        const std::vector<glm::vec3> normals = generated_normals(part);
        out.normals.insert(out.normals.end(), normals.begin(), normals.end());
    } else {
        out.normals.insert(out.normals.end(), part.normals.begin(), part.normals.end());
    }
    if (attributes.texcoords) append_texcoords(part.texcoords, part.positions.size(), out.texcoords);
    if (attributes.texcoords1) append_texcoords(p.texcoords1, part.positions.size(), drawn.texcoords1);
    if (attributes.colors) {
        for (std::size_t i = 0; i < part.positions.size(); ++i) {
            const glm::vec4 color = i < part.colors.size() ? part.colors[i] : glm::vec4(1.0f);
            out.colors.push_back(factor ? color * *factor : color);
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

/// The factor append_primitive multiplies the vertex colours of material `m` by: its base colour
/// factor when it is vertex-coloured (glTF's default material's is white), else none.
std::optional<glm::vec4> vertex_color_factor(const loaders::GltfModel& model, const std::vector<bool>& colored,
                                             std::int32_t m) {
    const bool listed = m >= 0 && static_cast<std::size_t>(m) < model.materials.size();
    if (!colored[listed ? static_cast<std::size_t>(m) : model.materials.size()]) return std::nullopt;
    return listed ? model.materials[static_cast<std::size_t>(m)].base_color_factor : glm::vec4(1.0f);
}

/// Every drawn node's primitives, morphed and placed, as one mesh. triangle_material holds the
/// glTF material index, or `default_material` for primitives without one.
DrawnMesh drawn_mesh(const loaders::GltfModel& model, const loaders::GltfPose& pose, int scene,
                     std::int32_t default_material) {
    const std::vector<loaders::GltfDrawItem> items = loaders::draw_list(model, pose, scene);
    DrawnAttributes attributes;
    for (const loaders::GltfDrawItem& item : items) {
        for (const loaders::GltfPrimitive& p : model.meshes[static_cast<std::size_t>(item.mesh)].primitives) {
            attributes.texcoords = attributes.texcoords || !p.mesh.texcoords.empty();
            attributes.texcoords1 = attributes.texcoords1 || !p.texcoords1.empty();
            attributes.colors = attributes.colors || !p.mesh.colors.empty();
        }
    }
    const std::vector<std::vector<glm::mat4>> joints = skin_joint_matrices(model, pose, items);
    const std::vector<bool> colored = vertex_colored_materials(model);
    DrawnMesh out;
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
            append_primitive(part, p, p.material >= 0 ? p.material : default_material, vertex_color_factor(model, colored, p.material),
                             attributes, out);
        }
    }
    return out;
}

/// The rest pose with every weight 0: what auto-framing fits, the same for every frame.
BoundingSphere rest_sphere(const loaders::GltfModel& model, int scene) {
    loaders::GltfPose pose = loaders::rest_pose(model);
    for (std::vector<float>& w : pose.weights) std::fill(w.begin(), w.end(), 0.0f);
    return bounding_sphere(drawn_mesh(model, pose, scene, 0).mesh.positions);
}

/// glTF's wrap enum as mmm's (the schema admits only the three).
raster::Wrap wrap_from_gltf(std::int32_t wrap) {
    if (wrap == 33071) return raster::Wrap::clamp_to_edge;
    if (wrap == 33648) return raster::Wrap::mirrored_repeat;
    return raster::Wrap::repeat;
}

const char* gl_filter_name(std::int32_t filter) {
    switch (filter) {
    case 9728: return "NEAREST";
    case 9729: return "LINEAR";
    case 9984: return "NEAREST_MIPMAP_NEAREST";
    case 9985: return "LINEAR_MIPMAP_NEAREST";
    case 9986: return "NEAREST_MIPMAP_LINEAR";
    case 9987: return "LINEAR_MIPMAP_LINEAR";
    default: return "not given";
    }
}

/// glTF's two filters as mmm's one: GL's (mag, min) pairs mmm has are (NEAREST, NEAREST) =
/// nearest, (LINEAR, LINEAR) = bilinear and (LINEAR, LINEAR_MIPMAP_LINEAR) = trilinear. The
/// minification filter chooses (a missing one follows magFilter, else bilinear):
/// NEAREST_MIPMAP_NEAREST draws as nearest without mip levels, LINEAR_MIPMAP_NEAREST and
/// NEAREST_MIPMAP_LINEAR as trilinear; `exact` is false for those and for a magFilter the chosen
/// filter does not magnify with.
raster::Filter filter_from_gltf(const loaders::GltfSamplerState& s, bool& exact) {
    raster::Filter filter = raster::Filter::bilinear;
    exact = true;
    switch (s.min_filter) {
    case 9728: filter = raster::Filter::nearest; break;
    case 9729: filter = raster::Filter::bilinear; break;
    case 9987: filter = raster::Filter::trilinear; break;
    case 9984: filter = raster::Filter::nearest; exact = false; break;
    case 9985: case 9986: filter = raster::Filter::trilinear; exact = false; break;
    default: filter = s.mag_filter == 9728 ? raster::Filter::nearest : raster::Filter::bilinear; break;
    }
    const std::int32_t magnifies = filter == raster::Filter::nearest ? 9728 : 9729;
    if (s.mag_filter != 0 && s.mag_filter != magnifies) exact = false;
    return filter;
}

const char* filter_name(raster::Filter f) {
    return f == raster::Filter::nearest ? "nearest" : f == raster::Filter::bilinear ? "bilinear" : "trilinear";
}

/// What a glTF material's conversion says once per file (each unmappable filter pair once).
struct ConversionNotes {
    std::vector<std::string> filter_pairs;
    bool emissive_warned = false;
};

/// The texture's sampler as the texture object's own state (raster::Material::sampler0/1); none
/// given: glTF's defaults, repeat with the implementation's filter (mmm's bilinear).
raster::Sampler sampler_from_gltf(const std::optional<loaders::GltfSamplerState>& state, const SceneSpec& spec,
                                  const std::string& where, const std::string& file, ConversionNotes& notes,
                                  std::vector<core::Diagnostic>& diagnostics) {
    raster::Sampler sampler;
    if (!state) return sampler;
    bool exact = true;
    sampler.filter = filter_from_gltf(*state, exact);
    sampler.wrap_s = wrap_from_gltf(state->wrap_s);
    sampler.wrap_t = wrap_from_gltf(state->wrap_t);
    const std::string pair = std::string("magFilter ") + gl_filter_name(state->mag_filter) + ", minFilter " +
                             gl_filter_name(state->min_filter);
    const bool overridden = spec.texture0.filter_given && spec.texture1.filter_given;
    if (!exact && !overridden && std::find(notes.filter_pairs.begin(), notes.filter_pairs.end(), pair) == notes.filter_pairs.end()) {
        notes.filter_pairs.push_back(pair);
        diagnostics.push_back(make_warning(core::DiagCode::ignored_value, file,
                                           where + ": " + pair + " has no exact counterpart in mmm's one filter; drawn " +
                                               filter_name(sampler.filter) + " (give --filter to choose)"));
    }
    return sampler;
}

/// KHR_texture_transform as the unit's texture matrix in the rasterizer's (s, t) = (u, 1 − v):
/// F · M · F with F the flip (x, y) → (x, 1 − y) and M = T · R · S in glTF's uv space. The
/// rotation: the extension's implementations and sample model turn (u, v) to
/// (cos r u + sin r v, −sin r u + cos r v) in glTF's y-down uv space (the extension text's GLSL
/// listing has the transpose), i.e. glRotate by −r in (u, v) as texture_matrix_trs builds it.
glm::mat3 texture_matrix_from_gltf(const std::optional<loaders::GltfTextureTransform>& t) {
    if (!t) return glm::mat3(1.0f);
    const glm::mat3 m = raster::texture_matrix_trs(t->offset, -t->rotation, t->scale);
    // m's rows (a, b, e) and (c, d, f) on (u, v, 1); with v = 1 − t and t' = 1 − v':
    // s' = a s − b t + (b + e), t' = −c s + d t + (1 − d − f).
    const float a = m[0][0], b = m[1][0], e = m[2][0];
    const float c = m[0][1], d = m[1][1], f = m[2][1];
    glm::mat3 out(1.0f);
    out[0][0] = a;
    out[1][0] = -b;
    out[2][0] = b + e;
    out[0][1] = -c;
    out[1][1] = d;
    out[2][1] = (1.0f - d) - f;
    return out;
}

/// One texture unit's glTF state: its texcoord set, sampler and texture matrix.
void unit_state_from_gltf(const loaders::GltfTextureRef& ref, int unit, const SceneSpec& spec, const std::string& where,
                          const std::string& file, ConversionNotes& notes, std::vector<core::Diagnostic>& diagnostics,
                          raster::Material& m) {
    const int set = ref.texcoord == 1 ? 1 : 0;
    std::optional<raster::Sampler> sampler;
    if (ref.sampler) sampler = sampler_from_gltf(ref.sampler, spec, where, file, notes, diagnostics);
    const glm::mat3 matrix = texture_matrix_from_gltf(ref.transform);
    (unit == 0 ? m.texcoord0 : m.texcoord1) = set;
    (unit == 0 ? m.sampler0 : m.sampler1) = sampler;
    (unit == 0 ? m.texture_matrix0 : m.texture_matrix1) = matrix;
}

/// The texture index of a glTF image: an embedded one decoded from its bytes (PNG, OpenEXR), a
/// file through read_image.
int gltf_image_texture(const loaders::GltfModel& model, std::int32_t image_index, const std::string& file,
                       TextureTable& textures) {
    const loaders::GltfImage& image = model.images[static_cast<std::size_t>(image_index)];
    if (!image.path.empty()) return textures.index_of(image.path, false, file);
    const std::string_view bytes(reinterpret_cast<const char*>(image.bytes.data()), image.bytes.size());
    return textures.index_of_bytes("images[" + std::to_string(image_index) + "]", bytes, file);
}

/// baseColorFactor is the diffuse and ambient colour (glTF has no ambient; a surface turned from
/// the light shows its base colour times the ambient light, as in GL with ambient = diffuse);
/// specular, emission and shininess stay GL's black and 0 (metallic-roughness has no GL 1.x
/// counterpart). A vertex-coloured material (COLOR_0) turns GL's colour material on: its vertices
/// carry baseColorFactor × COLOR_0. baseColorTexture modulates on unit 0 and, so a dissolve keeps
/// it, unit 1 — unless the material has an emissiveTexture, which takes unit 1 (shown by the
/// blend: GL 1.x's combine cannot add it to the lit colour as glTF does). Each unit gets its
/// texture's sampler, texCoord set and KHR_texture_transform; doubleSided is kept for
/// Scene::material_sides. A --texture0/--texture1 file replaces the unit's texture, and then
/// the unit keeps the scene's sampler, set 0 and no texture matrix.
raster::Material material_from_gltf(const loaders::GltfModel& model, const loaders::GltfMaterial& g, std::size_t index,
                                    bool vertex_colored, const SceneSpec& spec, const std::string& file,
                                    TextureTable& textures, ConversionNotes& notes,
                                    std::vector<core::Diagnostic>& diagnostics) {
    raster::Material m;
    m.ambient = glm::vec4(glm::vec3(g.base_color_factor), 1.0f);
    m.diffuse = g.base_color_factor;
    m.specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.color_material = vertex_colored;
    m.double_sided = g.double_sided;
    const std::string where = "materials[" + std::to_string(index) + "]";
    const loaders::GltfTextureRef& base = g.base_color_texture;
    const loaders::GltfTextureRef& emissive = g.emissive_texture;
    const loaders::GltfTextureRef& second = emissive.image >= 0 ? emissive : base;
    if (emissive.image >= 0 && !spec.texture1.path && !notes.emissive_warned) {
        notes.emissive_warned = true;
        diagnostics.push_back(make_warning(core::DiagCode::ignored_value, file,
                                           where + ".emissiveTexture: drawn on texture unit 1, shown by the blend "
                                                   "(GL 1.x's two-unit combine cannot add it to the lit colour)"));
    }
    if (spec.texture0.path) {
        m.texture0 = textures.index_of(*spec.texture0.path, true, file);
    } else if (base.image >= 0) {
        m.texture0 = gltf_image_texture(model, base.image, file, textures);
        unit_state_from_gltf(base, 0, spec, where + ".pbrMetallicRoughness.baseColorTexture", file, notes, diagnostics, m);
    }
    if (spec.texture1.path) {
        m.texture1 = textures.index_of(*spec.texture1.path, true, file);
    } else if (spec.texture0.path && second.image < 0) {
        m.texture1 = m.texture0;  // the --texture0 file on both units, as for an OBJ
    } else if (second.image >= 0) {
        m.texture1 = gltf_image_texture(model, second.image, file, textures);
        const std::string unit_where = where + (emissive.image >= 0 ? ".emissiveTexture" : ".pbrMetallicRoughness.baseColorTexture");
        unit_state_from_gltf(second, 1, spec, unit_where, file, notes, diagnostics, m);
    }
    apply_overrides(spec.material_overrides, g.name, m);
    return m;
}

/// Whether a glTF texture some material binds has a trilinear sampler of its own (its mip levels
/// are then built at load).
bool gltf_needs_mipmaps(const loaders::GltfModel& model) {
    for (const loaders::GltfMaterial& g : model.materials) {
        for (const loaders::GltfTextureRef* ref : {&g.base_color_texture, &g.emissive_texture}) {
            if (ref->image < 0 || !ref->sampler) continue;
            bool exact = true;
            if (filter_from_gltf(*ref->sampler, exact) == raster::Filter::trilinear) return true;
        }
    }
    return false;
}

/// One raster material per glTF material, then glTF's default material (white, named "" for
/// the overrides) for primitives without one.
void convert_gltf_materials(const loaders::GltfModel& model, const SceneSpec& spec, const std::string& file,
                            raster::Scene& scene, std::vector<core::Diagnostic>& diagnostics) {
    if (!model.undrawn_material_terms.empty()) {
        std::string list;
        for (const std::string& term : model.undrawn_material_terms) list += (list.empty() ? "" : ", ") + term;
        diagnostics.push_back(make_warning(core::DiagCode::ignored_value, file,
                                           "materials: " + list + ": no GL 1.x fixed-function counterpart, not drawn"));
    }
    TextureTable textures(scene, diagnostics, needs_sampler_mipmaps(spec) || gltf_needs_mipmaps(model), spec.limits);
    const std::vector<bool> colored = vertex_colored_materials(model);
    ConversionNotes notes;
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        scene.materials.push_back(
            material_from_gltf(model, model.materials[i], i, colored[i], spec, file, textures, notes, diagnostics));
    }
    raster::Material fallback = material_from_gltf(model, loaders::GltfMaterial{}, model.materials.size(),
                                                   colored[model.materials.size()], spec, file, textures, notes, diagnostics);
    scene.materials.push_back(fallback);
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
    DrawnMesh drawn = drawn_mesh(model, *pose, scene, default_material);
    const loaders::Mesh& mesh = drawn.mesh;
    if (mesh.indices.empty() && mesh.line_indices.empty() && mesh.point_indices.empty()) {
        out.diagnostics.push_back(make_error(core::DiagCode::invalid_scene, file, "no triangles, lines or points to draw"));
        return out;
    }
    out.key_names.push_back(file);
    out.triangle_material = mesh.triangle_material;
    out.lines_points = lines_and_points_of(mesh);
    out.keys.push_back(frame_from_mesh(mesh));
    out.texcoords1 = std::move(drawn.texcoords1);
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

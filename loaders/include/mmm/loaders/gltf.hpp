#pragma once
// glTF 2.0 reader: `.gltf` (+ `.bin` files and data URIs) and `.glb`, into mmm's own types.
//
// What is read (details and reasons in loaders/README.md, "glTF"):
//  - Meshes: primitives of mode TRIANGLES, indexed or not, with POSITION, NORMAL, TEXCOORD_0,
//    TEXCOORD_1 and COLOR_0 as a loaders::Mesh each (texcoords (u, v) as in the file: glTF's v = 0 is the *top*
//    row, so a caller that samples like OBJ uses (u, 1 − v)). Primitives of any other mode are
//    skipped with an `unsupported-statement` warning. Float, normalized-integer and
//    KHR_mesh_quantization integer attributes, and sparse accessors, are all decoded to float.
//  - Morph targets: POSITION and NORMAL deltas per primitive (TANGENT deltas are ignored with a
//    warning), the mesh's default `weights` and `extras.targetNames`.
//  - Nodes (TRS or matrix, children), scenes and the default scene; cameras (perspective and
//    orthographic); materials' baseColorFactor, baseColorTexture and emissiveTexture with their
//    texCoord, sampler and KHR_texture_transform, and doubleSided (images are *not* decoded
//    here: a URI path or the embedded bytes are recorded for imageio::read_image).
//  - Animations: channels on node translation / rotation / scale and on morph weights, with
//    LINEAR, STEP and CUBICSPLINE samplers; sample_animation() evaluates one at a time t.
//
// Every index, count and byte range in the file is checked against what exists before anything
// is read or allocated for it; a violation is an error naming the JSON path, e.g.
// `accessors[3]: byteOffset 4096 + count 24 × stride 12 exceeds bufferViews[1] (byteLength 288)`.
// Any error leaves `model` empty.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/limits.hpp"
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders {

/// One morph target of a primitive: per-vertex displacements, as long as the primitive's
/// vertex arrays, or empty when the target does not move that attribute.
struct GltfMorphTarget {
    std::vector<glm::vec3> position_deltas;
    std::vector<glm::vec3> normal_deltas;
};

struct GltfPrimitive {
    /// positions, normals, texcoords (TEXCOORD_0), colors (COLOR_0, RGB gets alpha 1) and
    /// indices (3 per triangle; 0, 1, 2, ... when the primitive has none). triangle_material
    /// holds `material` for every triangle; materials and groups are empty.
    Mesh mesh;
    std::int32_t material = -1;  ///< index into GltfModel::materials; -1 = glTF's default material
    std::vector<GltfMorphTarget> targets;
    /// Where it is in the file, for following a pixel back to it: its index in the file's
    /// mesh.primitives (skipped primitives are not kept, so it can differ from its place in
    /// GltfMesh::primitives), and its POSITION and indices accessors (-1: none, drawn 0, 1, 2...).
    std::uint32_t file_index = 0;
    std::int32_t position_accessor = -1, indices_accessor = -1;
    /// 4 TRIANGLES, 5 TRIANGLE_STRIP, 6 TRIANGLE_FAN: mesh.indices holds strips and fans as
    /// triangles, in the specification's corner order (which keeps each one's winding); 1 LINES,
    /// 2 LINE_LOOP, 3 LINE_STRIP: mesh.line_indices holds their segments; 0 POINTS: mesh.point_indices.
    std::int32_t mode = 4;
    /// Skinning (JOINTS_n and WEIGHTS_n, n = 0, 1, ...): `influences` (4 per set) joint indices
    /// and weights per vertex, vertex after vertex, the sets in order. Joint indices index the
    /// joints of the skin of the node that draws the primitive. Empty without JOINTS_0.
    std::uint32_t influences = 0;
    std::vector<std::uint16_t> joints;
    std::vector<float> weights;
    /// TEXCOORD_1 as in the file (empty without it); mesh.texcoords holds TEXCOORD_0.
    std::vector<glm::vec2> texcoords1;
};

struct GltfMesh {
    std::string name;
    std::vector<GltfPrimitive> primitives;  ///< the primitives read (modes 0-6), in file order
    std::vector<float> weights;             ///< default morph weights, one per target (0 if absent)
    std::vector<std::string> target_names;  ///< from extras.targetNames, else empty
    std::size_t target_count() const { return weights.size(); }
};

/// A node's local transform: T * R * S, or `matrix` when the file gives one (has_matrix).
struct GltfTransform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  ///< glm's (w, x, y, z); the file's order is x, y, z, w
    glm::vec3 scale{1.0f};
    bool has_matrix = false;
    glm::mat4 matrix{1.0f};
};

struct GltfNode {
    std::string name;
    std::int32_t mesh = -1;
    std::int32_t camera = -1;
    std::int32_t parent = -1;        ///< -1 for a root (each node has at most one parent)
    std::vector<std::int32_t> children;
    GltfTransform transform;
    std::vector<float> weights;      ///< overrides the mesh's weights when not empty
    std::int32_t skin = -1;          ///< index into GltfModel::skins: its mesh is skinned
};

/// A skin (glTF 2.0 "Skins"): the joints, nodes whose world matrices move the vertices, and
/// the inverse bind matrix of each (identity when the file gives none).
struct GltfSkin {
    std::string name;
    std::vector<std::int32_t> joints;
    std::vector<glm::mat4> inverse_bind;
};

struct GltfCamera {
    std::string name;
    bool perspective = true;
    float yfov = 0.0f;    ///< radians (perspective)
    float aspect = 0.0f;  ///< 0 = not given: use the viewport's
    float znear = 0.0f;
    float zfar = 0.0f;    ///< 0 = infinite projection (perspective)
    float xmag = 0.0f, ymag = 0.0f;  ///< orthographic half extents
};

/// An image as the file names it: a path (resolved against the glTF file's folder) or the
/// encoded bytes (data URI or bufferView). Nothing is decoded here.
struct GltfImage {
    std::string path;                   ///< empty when embedded
    std::string mime_type;              ///< as given (embedded images must give one)
    std::vector<std::uint8_t> bytes;    ///< the encoded file (PNG, JPEG, ...) when embedded
};

/// A texture's sampler (glTF "samplers"), the GL enums as the file gives them; 0 = not given
/// (the filters; the wraps default to REPEAT, 10497).
struct GltfSamplerState {
    std::int32_t mag_filter = 0;  ///< 9728 NEAREST, 9729 LINEAR
    std::int32_t min_filter = 0;  ///< also 9984..9987, the *_MIPMAP_* filters
    std::int32_t wrap_s = 10497;  ///< 33071 CLAMP_TO_EDGE, 33648 MIRRORED_REPEAT, 10497 REPEAT
    std::int32_t wrap_t = 10497;
};

/// KHR_texture_transform on a textureInfo: uv' = T(offset) · R(rotation) · S(scale) · uv, in
/// glTF's uv space (v = 0 at the image's top).
struct GltfTextureTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f;  ///< radians
    glm::vec2 scale{1.0f};
};

/// A textureInfo: the image it samples, the TEXCOORD_n set (after the transform's texCoord
/// override), the texture's sampler (none given: glTF's defaults) and the transform.
struct GltfTextureRef {
    std::int32_t image = -1;  ///< index into GltfModel::images, via textures[].source; -1 = none
    std::int32_t texcoord = 0;
    std::optional<GltfSamplerState> sampler;
    std::optional<GltfTextureTransform> transform;
};

/// The part of glTF's metallic-roughness material mmm's GL 1.x pipeline uses (loaders/README.md
/// "glTF" has the mapping: diffuse = base_color_factor, texture unit 0 = base_color_texture).
struct GltfMaterial {
    std::string name;
    glm::vec4 base_color_factor{1.0f};
    GltfTextureRef base_color_texture;
    GltfTextureRef emissive_texture;
    float metallic_factor = 1.0f;
    float roughness_factor = 1.0f;
    bool double_sided = false;
};

enum class GltfInterpolation { linear, step, cubic_spline };
enum class GltfTargetPath { translation, rotation, scale, weights };

struct GltfSampler {
    GltfInterpolation interpolation = GltfInterpolation::linear;
    std::vector<float> times;   ///< strictly increasing, finite
    /// `components` floats per output element; CUBICSPLINE has 3 elements per key
    /// (in-tangent, value, out-tangent). Rotations are (x, y, z, w) as in the file.
    std::vector<float> values;
    std::size_t components = 0;  ///< 3, 4 (rotation) or the morph target count (weights)
};

struct GltfChannel {
    std::int32_t sampler = 0;
    std::int32_t node = 0;
    GltfTargetPath path = GltfTargetPath::translation;
};

struct GltfAnimation {
    std::string name;
    std::vector<GltfSampler> samplers;
    std::vector<GltfChannel> channels;
    float start = 0.0f;  ///< the smallest sampler time
    float end = 0.0f;    ///< the largest sampler time (the duration is end, times count from 0)
};

struct GltfScene {
    std::string name;
    std::vector<std::int32_t> nodes;  ///< roots
};

struct GltfModel {
    std::vector<GltfMesh> meshes;
    std::vector<GltfNode> nodes;
    std::vector<GltfCamera> cameras;
    std::vector<GltfMaterial> materials;
    std::vector<GltfImage> images;
    std::vector<GltfAnimation> animations;
    std::vector<GltfScene> scenes;
    std::vector<GltfSkin> skins;
    std::int32_t default_scene = -1;  ///< `scene`, or 0 when absent and there are scenes
    /// What the materials use that GL 1.x's fixed function cannot draw ("normalTexture",
    /// "alphaMode MASK/BLEND", "extension KHR_materials_anisotropy", ...), for one warning where
    /// the materials are drawn (the scene library); empty when nothing.
    std::vector<std::string> undrawn_material_terms;
};

struct GltfOptions {
    /// max_file_bytes bounds the .gltf / .glb and each external .bin (checked before reading).
    core::Limits limits;
    /// An accessor without a bufferView (all zeros, or sparse only) is not bounded by any data
    /// in the file, so its element count × components is bounded here: 2^24 floats (64 MiB).
    std::uint64_t max_unbacked_floats = std::uint64_t{1} << 24;
    /// The folder external buffers and images must lie in (asset_path.hpp); empty: the glTF
    /// file's folder (parse_gltf: base_dir). A URI outside it, absolute outside it, or with a
    /// scheme other than data: is an `asset_refused` error naming the JSON path.
    std::filesystem::path asset_root;
};

struct GltfResult {
    GltfModel model;
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// Reads a `.gltf` or `.glb` file (chosen by content: a .glb starts with "glTF") and the
/// buffers it names.
[[nodiscard]] GltfResult read_gltf(const std::filesystem::path& path, const GltfOptions& options = {});

/// Parses glTF JSON text or GLB bytes. `file_name` is used in diagnostics; `base_dir` resolves
/// external URIs; an empty base_dir refuses every external buffer (`file-unreadable`), so
/// only data URIs and the GLB chunk are read.
[[nodiscard]] GltfResult parse_gltf(std::string_view bytes, const std::string& file_name,
                                    const std::filesystem::path& base_dir, const GltfOptions& options = {});

// ---- Evaluation: poses, animation, world transforms, morphing ----

/// Every node's local transform and morph weights at one moment.
struct GltfPose {
    std::vector<GltfTransform> transforms;       ///< one per node
    std::vector<std::vector<float>> weights;     ///< one per node: its mesh's weights (empty if no mesh)
};

/// The file's own transforms; each node's weights are node.weights, else its mesh's weights.
[[nodiscard]] GltfPose rest_pose(const GltfModel& model);

/// Overwrites the channels of `animation` in `pose` with their values at time t (seconds).
/// Before the first key a sampler gives its first value, after the last its last value.
void sample_animation(const GltfModel& model, const GltfAnimation& animation, float t, GltfPose& pose);

/// The joint matrices of `skin`: world[joint] × inverse bind matrix, joint by joint (`world`
/// from world_matrices). A skinned vertex is Σ weight × joint matrix × vertex; the skinned
/// node's own world matrix is not applied (glTF 2.0, "Skins").
[[nodiscard]] std::vector<glm::mat4> joint_matrices(const GltfSkin& skin, const std::vector<glm::mat4>& world);

/// Linear blend skinning of `mesh` (the primitive, morphed) with `primitive`'s joints and
/// weights: each vertex's matrix is Σₖ wₖ·Jₖ summed in double in the file's order (set by set),
/// positions placed by it and rounded once to float, normals by its inverse transpose (the
/// cofactor matrix, signed by the determinant), renormalised. A primitive without joints is
/// returned as it is.
[[nodiscard]] Mesh skin_mesh(const Mesh& mesh, const GltfPrimitive& primitive, std::span<const glm::mat4> joints);

/// The local matrix of one transform: T * R * S (or the matrix).
[[nodiscard]] glm::mat4 local_matrix(const GltfTransform& transform);

/// World matrix of every node: parent's world × local, from the roots down.
[[nodiscard]] std::vector<glm::mat4> world_matrices(const GltfModel& model, const GltfPose& pose);

/// One node that draws a mesh: what a renderer needs at one moment.
struct GltfDrawItem {
    std::int32_t node = 0;
    std::int32_t mesh = 0;
    glm::mat4 world{1.0f};
    std::span<const float> weights;  ///< into the pose given to draw_list
    std::int32_t skin = -1;          ///< the node's skin: its primitives with joints are skinned, `world` is not used for them
};

/// The nodes of `scene` (and their descendants) that have a mesh, in depth-first order.
[[nodiscard]] std::vector<GltfDrawItem> draw_list(const GltfModel& model, const GltfPose& pose, std::int32_t scene);

/// base + Σ weights[k] × target k, for positions and normals (normals renormalised when any
/// weight moves them; a zero-length sum is kept as is). Other attributes are copied.
[[nodiscard]] Mesh morph_primitive(const GltfPrimitive& primitive, std::span<const float> weights);

/// The mesh placed by `world`: positions × world, normals × the inverse transpose, renormalised.
[[nodiscard]] Mesh transform_mesh(const Mesh& mesh, const glm::mat4& world);

}  // namespace mmm::loaders

#pragma once
// A scene turned into pixels. Shared by `mmm render`, `mmm sequence`, `mmm demo`, `mmm golden`
// and the Mesa cross-check, so all of them draw a scene the same way:
//
//   SceneSpec ──load_assets──▶ SceneAssets ──prepare_frame(t)──▶ PreparedScene ──render_scene──▶
//   Framebuffer ──write_framebuffer──▶ file
//
// prepare_scene() does the first two steps for choose_frame(spec). A glTF source's assets change
// with its animation's moment: LoadedGltf reads the file once and poses each moment's
// SceneAssets from it. SceneSpec and the scene file reader are in mmm/scene/spec.hpp. Nothing here prints or exits; problems come back as core::Diagnostic,
// and only running out of memory throws (std::bad_alloc).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mmm/core/diagnostics.hpp"
#include "mmm/loaders/obj.hpp"
#include "mmm/morph/morph.hpp"
#include "mmm/raster/raster.hpp"
#include "mmm/scene/spec.hpp"

namespace mmm::scene {

/// One key's materials as its reader gave them (MTL values, texture paths resolved against the
/// MTL's folder) and the material of each of its triangles: what a load takes from a key.
struct KeyMaterials {
    std::vector<loaders::Material> materials;
    std::vector<std::int32_t> triangle_material;  ///< one per triangle; -1 = GL's default material
};

/// True when two keys would give a load the same materials: the same triangle materials and,
/// material by material, the same name, values and texture maps (where a material was written
/// down is not compared).
[[nodiscard]] bool same_materials(const KeyMaterials& a, const KeyMaterials& b);

/// A mesh's lines and points beside its triangles, and the order between the three (the fields
/// raster::DrawMesh takes). Morphing moves their vertices like the triangles'; the lists
/// themselves are the first key's, and every key must have the same.
struct LinesAndPoints {
    std::vector<std::uint32_t> line_indices;   ///< 2 per segment
    std::vector<std::int32_t> line_material;   ///< one per segment; -1 = GL's default material
    std::vector<std::uint32_t> point_indices;
    std::vector<std::int32_t> point_material;
    std::vector<raster::PrimitiveRun> order;   ///< empty: triangles only, or triangles first
    bool empty() const { return line_indices.empty() && point_indices.empty(); }
    bool operator==(const LinesAndPoints& other) const;
};
/// The lines, points and order of a loaded mesh.
[[nodiscard]] LinesAndPoints lines_and_points_of(const loaders::Mesh& mesh);

/// The loaded meshes, materials and textures of a scene: everything that does not change with t.
/// `keys` holds the meshes loaded, in the order asked for (FrameChoice::keys, or a sequence's list).
struct SceneAssets {
    std::vector<morph::Frame> keys;
    std::vector<std::string> key_names;          ///< file names, for messages
    std::vector<KeyMaterials> key_materials;     ///< one per key once all morph (none for glTF)
    std::vector<std::int32_t> triangle_material; ///< from A; -1 = GL's default material
    /// The second texcoord set of a glTF source (TEXCOORD_1, as (u, 1 − v)); empty otherwise. Not
    /// morphed: a glTF pose is one key.
    std::vector<glm::vec2> texcoords1;
    LinesAndPoints lines_points;                 ///< from A
    /// A blend_shapes source without targets: keys[1...] are the base file's own blend shapes
    /// (loaders::AssimpResult::shapes), with their names and the weights the file gives them;
    /// prepare_frame weights them as the source says (file_shape_weights).
    bool file_shapes = false;
    std::vector<std::string> shape_names;
    std::vector<float> shape_weights;
    raster::Scene scene;                         ///< everything but the morph-dependent blend
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// Loads `keys` (in this order), checks that each can be morphed with the first
/// (morph::check_compatible; its message becomes a mesh-mismatch error), converts materials
/// (MTL → GL, Ns through raster::shininess_from_ns; texture0 from the first key, texture1 from
/// the second), loads textures, fills lights and camera. The camera is framed on the first key,
/// or for a keyframe scene on its meshes[0] (loaded for that when it is not the first key), so
/// every display frame of an animation has one camera. A missing map_Kd file is a warning and
/// samples as white; a missing --texture file or an unreadable image is an error.
/// The mesh files are read side by side on up to spec.threads threads (0 = all cores); their
/// diagnostics are kept per file and come in file order, so nothing depends on the count.
/// Precondition: keys is not empty.
[[nodiscard]] SceneAssets load_assets(const SceneSpec& spec, const std::vector<std::filesystem::path>& keys);

/// True for a model file holding its own vertex-animation frames, played as an Md2Keyframes
/// source: Quake II's .md2, Quake III's .md3 and Quake I's .mdl (loaders/md2.hpp, md3.hpp, mdl.hpp).
/// Any letter case.
[[nodiscard]] bool is_keyframe_model(const std::filesystem::path& path);
/// True for a Quake I .mdl (any letter case): the keyframe model a palette is for.
[[nodiscard]] bool is_mdl_model(const std::filesystem::path& path);

/// How long a glTF source's animation runs (its last key, in seconds): for `mmm sequence`, which
/// samples it at the display rate. No animation named is an error.
struct GltfTimeline {
    double end = 0.0;
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// A glTF file read once, its materials converted and its textures decoded, so that any moment
/// of any animation is posed from it without reading a file again (a sequence, the viewer's
/// playback). Copies share the loaded data, which never changes.
class LoadedGltf {
public:
    /// Reads `path` (loaders::read_gltf with spec.limits) and converts its materials with spec's
    /// texture0/texture1 paths, material overrides and samplers (mipmaps are built when one
    /// needs them). What goes wrong is kept, and reported by pose() as load_gltf_assets would.
    [[nodiscard]] static LoadedGltf load(const SceneSpec& spec, const std::filesystem::path& path);

    /// load_gltf_assets(spec, gltf) for the loaded file, diagnostics included and in the same
    /// order: gltf's scene, animation, moment, weights and use_camera, spec's render settings,
    /// lights and framing. gltf.path is not read (messages name the loaded file). Precondition:
    /// spec's textures, material overrides and samplers are the ones the file was loaded with.
    [[nodiscard]] SceneAssets pose(const SceneSpec& spec, const GltfScene& gltf) const;

    /// gltf_timeline for the loaded file: the end of gltf.animation.
    [[nodiscard]] GltfTimeline timeline(const GltfScene& gltf) const;

    /// The file loaded.
    [[nodiscard]] const std::filesystem::path& path() const;

private:
    LoadedGltf() = default;  // made by load() only, so there is always a file's data
    struct Data;
    std::shared_ptr<const Data> data_;
};

/// A glTF source's assets: LoadedGltf::load(spec, gltf.path).pose(spec, gltf). The file read
/// (loaders::read_gltf), its moment drawn as the one key (see GltfScene), its materials
/// converted (SCENE.md "gltf"), lights, and the camera: the file's with use_camera (when it has
/// one), else framed on the scene at rest. Errors name the JSON path: an unknown animation
/// lists those the file has, a frame or time past the animation's end gives its range.
/// load_assets calls it for a GltfScene source.
[[nodiscard]] SceneAssets load_gltf_assets(const SceneSpec& spec, const GltfScene& gltf);

/// The timeline of gltf.animation, read from the file (its textures are not decoded).
[[nodiscard]] GltfTimeline gltf_timeline(const SceneSpec& spec, const GltfScene& gltf);

/// load_assets(spec, choose_frame(spec).keys): the keys of the spec's one frame.
[[nodiscard]] SceneAssets load_assets(const SceneSpec& spec);

/// The render settings of `spec` (size, background, ambient, lighting switches, samplers, the
/// frame's blend, culling, debug view) written into `scene`: what load_assets puts there besides
/// the meshes, textures, lights and camera. A viewer changing only those settings calls it again.
void fill_scene_options(const SceneSpec& spec, raster::Scene& scene);

/// A scene ready to draw: the raster scene and the morphed vertex arrays it is drawn with.
struct PreparedScene {
    raster::Scene scene;
    morph::Frame frame;
    std::vector<std::int32_t> triangle_material;
    std::vector<glm::vec2> texcoords1;  ///< SceneAssets::texcoords1
    LinesAndPoints lines_points;
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
    /// Spans into `frame`, `triangle_material`, `texcoords1` and `lines_points`: valid while this
    /// object lives unchanged.
    raster::DrawMesh mesh() const;
};

/// keys[from] → keys[to] at `t` (morph::morph, exact at both ends), with `blend` as the texture
/// dissolve factor. The frame's raster scene shares the assets' textures (no texel is copied, so
/// the frames of an animation cost one set of textures) and stays valid when the assets go.
/// Precondition: assets.ok(), from and to index assets.keys.
[[nodiscard]] PreparedScene prepare_frame(const SceneAssets& assets, const SceneSpec& spec,
                                          std::size_t from, std::size_t to, float t, float blend);

/// The weights a blend_shapes source without targets gives the file's own shapes loaded in
/// `assets`: its `weights` (one per shape, in the file's order), else the file's weights with each
/// of its `named_weights` replacing the weight of every shape of that name. Returns "" or what is
/// wrong (a count that is not the file's, a name the file does not have), naming the shapes.
[[nodiscard]] std::string file_shape_weights(const BlendShapes& source, const SceneAssets& assets, std::vector<float>& weights);

/// The frame `choice` says from `assets`: prepare_frame(from, to, t, blend), or for blend shapes
/// (choice.weights given, or the file's own shapes loaded: file_shape_weights of spec's source)
/// morph::blend_shapes of keys[0] and the weighted keys[1...].
[[nodiscard]] PreparedScene prepare_frame(const SceneAssets& assets, const SceneSpec& spec, const FrameChoice& choice);

/// The frame of choose_frame(spec), read and drawn once: Player(spec, KeyLoading::pairwise)
/// .prepare(spec) (mmm/scene/player.hpp), which reads only the keys of that frame.
[[nodiscard]] PreparedScene prepare_scene(const SceneSpec& spec);

/// Camera that shows a sphere (centre, radius) whole, looking from centre + d * frame_from with
/// d = r / sin(fovy / 2) * 1.05. sin comes from cot(fovy/2) = projection_matrix()[1][1] (mmm's own
/// tan, the same bits everywhere) as 1/sin = sqrt(1 + cot²); the smaller of the horizontal and
/// vertical field of view is used so the sphere fits both ways. Fields set in `spec` win.
[[nodiscard]] raster::Camera frame_camera(const CameraSpec& spec, glm::vec3 centre, float radius, float aspect);

/// Centre of the bounding box and the largest distance from it to a position (1 when empty or 0).
struct BoundingSphere {
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
};
[[nodiscard]] BoundingSphere bounding_sphere(const std::vector<glm::vec3>& positions);

/// Draws the prepared scene with `threads` (0 = all cores). Same inputs, same bits.
[[nodiscard]] raster::Framebuffer render_scene(const PreparedScene& prepared, int threads,
                                               raster::DrawStats* stats = nullptr);
/// The same with every draw option (a cancellation flag: raster::DrawOptions::cancel).
[[nodiscard]] raster::Framebuffer render_scene(const PreparedScene& prepared, const raster::DrawOptions& options,
                                               raster::DrawStats* stats = nullptr);

/// Writes the framebuffer through imageio::write_image (temporary file + rename). The format
/// follows the extension; see OutputSpec for the pixel type and depth defaults. The float colour
/// is written, or, when the framebuffer keeps only 8-bit RGBA, its bytes (as v / 255, which the
/// 8-bit writers round back to v); the depth only when the framebuffer kept it.
/// Returns "" on success, else the error message.
[[nodiscard]] std::string write_framebuffer(const std::filesystem::path& path, const raster::Framebuffer& fb,
                                            const OutputSpec& output = {});

/// The same, releasing the framebuffer's memory before the file is encoded (a smaller peak).
[[nodiscard]] std::string write_framebuffer(const std::filesystem::path& path, raster::Framebuffer&& fb,
                                            const OutputSpec& output = {});

/// Draws the prepared scene and writes it to `path` (as write_framebuffer would write
/// render_scene's framebuffer, the same bytes), holding no more of the picture than the format
/// needs: a PNG is never held whole, its bands of rows go to the PNG encoder while the later ones
/// are drawn (raster::render_bands into imageio::PngRowWriter, which writes the file's temporary as
/// it encodes; the peak is a few bands); other formats get a framebuffer of the float colour, and the depth only when it
/// is written. A failed draw or write leaves the target as it was. Returns "" on success, else the
/// error message; throws std::bad_alloc when memory runs out.
[[nodiscard]] std::string render_to_file(const PreparedScene& prepared, const raster::DrawOptions& options,
                                         const std::filesystem::path& path, const OutputSpec& output = {},
                                         raster::DrawStats* stats = nullptr);

/// Refuses, before the OBJ reader sees it, a mesh file it would misread: anything that is not
/// a regular file, a name without the .obj extension (wrong-format), binary content. A name with
/// an extension of the assimp module (loaders::is_assimp_extension) passes: that reader checks it.
[[nodiscard]] std::optional<core::Diagnostic> mesh_file_problem(const std::filesystem::path& path);


/// "the morph at t = 1e+06 overflows: vertex 0 position is inf" when a position of `frame` is
/// not finite, else "".
[[nodiscard]] std::string morph_overflow(const morph::Frame& frame, float t);
[[nodiscard]] std::string morph_overflow_message(float t, const std::string& problem);

/// morph::Frame view of a loaded mesh (the vertex arrays and indices, copied).
[[nodiscard]] morph::Frame frame_from_mesh(const loaders::Mesh& mesh);

/// GL material from an MTL material (alpha of diffuse = d, Ns mapped to 0..128).
[[nodiscard]] raster::Material material_from_mtl(const loaders::Material& m);

}  // namespace mmm::scene

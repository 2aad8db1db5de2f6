#pragma once
// What a scene is: every render option in one struct (SceneSpec), and the reader of scene files
// (JSON, format in scene/SCENE.md) that builds one. Nothing here reads a mesh or a texture;
// mmm/scene/scene.hpp turns a SceneSpec into pixels. Nothing prints; problems come back as
// core::Diagnostic.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/limits.hpp"
#include "mmm/imageio/imageio.hpp"
#include "mmm/loaders/md2.hpp"
#include "mmm/morph/morph.hpp"
#include "mmm/raster/raster.hpp"

namespace mmm::scene {

/// gluLookAt/gluPerspective parameters; what is not given is chosen by auto-framing.
struct CameraSpec {
    /// Not given: frame mesh A's bounding sphere from `frame_from` (see frame_camera).
    std::optional<glm::vec3> eye;
    std::optional<glm::vec3> target;      ///< not given: the bounding sphere's centre
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovy_degrees = 45.0f;
    std::optional<float> z_near;          ///< not given: from the bounding sphere (or 0.1 with eye)
    std::optional<float> z_far;           ///< not given: from the bounding sphere (or 100 with eye)
    glm::vec3 frame_from{0.0f, 0.0f, 1.0f};  ///< auto-framing looks from centre + d * normalize(this)
};

/// One texture unit: an optional file replacing the materials' map_Kd, and its sampler.
struct TextureUnitSpec {
    std::optional<std::filesystem::path> path;
    raster::Sampler sampler;  ///< default bilinear, repeat, no mipmaps: GL's filtering without mipmap levels
    /// The filter / the wraps were given (--filter, --wrap, a scene file's key): they then replace
    /// a glTF texture's own sampler too. Not given: the file's sampler, where it has one.
    bool filter_given = false;
    bool wrap_given = false;
};

/// Replaces some fields of the materials named `name` ("" = every material, and the default
/// material of faces without usemtl). Colours are RGBA; shininess is GL's 0..128.
struct MaterialOverride {
    std::string name;
    std::optional<glm::vec4> ambient, diffuse, specular, emission;
    std::optional<float> shininess;
};

struct OutputSpec {
    std::filesystem::path path;  ///< the extension picks the format (PNG, EXR, TIFF, ...)
    /// Not given: float32 for EXR (with depth as a "Z" channel), uint8 for everything else.
    std::optional<core::PixelType> pixel_type;
    std::optional<bool> depth;   ///< write depth as an extra "Z" channel (EXR); default: EXR only
    bool force = false;          ///< --force: replace a read-only file (never from a scene file)
    std::optional<int> png_compression;  ///< zlib level 0..9 for PNG; default: loaders' fast level
};

/// What is drawn and how it moves: exactly one of the sources below (AnimationSource), so a
/// scene cannot say two contradictory things (a morph pair and keyframes, say). choose_frame()
/// turns any of them into the keys to load and the morph of one frame; mmm/scene/timeline.hpp
/// counts the frames of one pass and mmm/scene/player.hpp plays them.

/// One mesh, drawn as it is. `t` still drives the texture dissolve when `blend` is not given
/// (the mesh is morphed towards itself at t, so `render A.obj` and `render A.obj B.obj --t 0`
/// draw the very same arrays).
struct SingleMesh {
    std::filesystem::path path;  ///< empty: not given yet (the command line may supply it)
    float t = 0.0f;
};

/// The morph a → b at t: 0 = a, 1 = b, bit for bit.
struct MorphPair {
    std::filesystem::path a, b;
    float t = 0.0f;
};

/// Keyframe meshes authored at `source_fps` and played at `display_fps` (Quake MD2 style): the
/// scene draws display frame `frame` through morph::sample_keys (keyframe_sample). The camera
/// is framed on meshes[0] for every frame.
struct Keyframes {
    std::vector<std::filesystem::path> meshes;  ///< at least 2
    double source_fps = 0.0;                    ///< keys per second
    double display_fps = 0.0;                   ///< frames shown per second
    std::int64_t frame = 0;                     ///< display frame drawn (negative: before the start)
    morph::EndMode end = morph::EndMode::clamp;
};

/// glTF 2.0 morph targets (full meshes with the base's layout) and their weights: the frame is
/// morph::blend_shapes(base, targets, weights). `t` is only the texture dissolve's default.
/// Without targets, the targets are the base file's own blend shapes (an FBX file's, read through
/// the assimp module: loaders::AssimpResult::shapes), weighted by `weights` in the file's order
/// (one per shape), else by `named_weights` (the shapes not named keep the weight the file gives
/// them), else by the file's weights.
struct BlendShapes {
    std::filesystem::path base;
    std::vector<std::filesystem::path> targets;  ///< empty: the base file's own shapes
    std::vector<float> weights;                  ///< one per target (or per shape of the file)
    float t = 0.0f;
    std::vector<std::pair<std::string, float>> named_weights;  ///< the file's shapes by name, sorted by name
};

/// A Quake II MD2 (or Quake III MD3, Quake I MDL) model's own frames as keyframes
/// (loaders::read_md2, read_md3, read_mdl, by the file's extension): the frames of `animation` ("" = every frame of the file)
/// are the keys, played like Keyframes and framed on the first of them. The model's skin (an
/// MD3's: each surface's shader) is texture unit 0 unless texture0 is given. `normals` is an MD2's.
struct Md2Keyframes {
    std::filesystem::path path;
    std::string animation;                      ///< as loaders::Md2Model::animations names them
    double source_fps = 10.0;                   ///< MD2's usual 10 keys per second
    double display_fps = 10.0;                  ///< default: one display frame per key
    std::int64_t frame = 0;
    morph::EndMode end = morph::EndMode::clamp;
    loaders::Md2Normals normals = loaders::Md2Normals::table;
    /// A Quake I MDL's palette (loaders::read_mdl_palette: a 768-byte .lmp or a 256-pixel image):
    /// its first skin painted with it is texture unit 0 unless texture0 is given. Empty: an image
    /// named after the model next to it, else untextured with a warning. Other formats: refused.
    std::filesystem::path palette;
};

/// A glTF 2.0 file's node hierarchy at one moment (loaders/gltf.hpp): every node of `scene`
/// with a mesh, each primitive morphed by the node's weights and placed by its world matrix,
/// all drawn as one mesh. The moment is `time` seconds into `animation`, else display frame
/// `frame` at `display_fps`; without an animation, the file's rest pose. Framed (unless the
/// file's camera is used) on the scene at rest with every weight 0, so all frames share a camera.
struct GltfScene {
    std::filesystem::path path;
    std::int32_t scene = -1;                    ///< index into the file's scenes; -1 = its default
    std::string animation;                      ///< a name, or "#N" for index N; "" = the rest pose
    std::optional<double> time;                 ///< seconds; not given: frame / display_fps
    std::int64_t frame = 0;
    double display_fps = 60.0;
    /// Replace every drawn node's morph weights (after the animation); empty = keep them.
    std::vector<float> weights;
    bool use_camera = false;                    ///< the file's first camera node, when it has one
};

using AnimationSource = std::variant<SingleMesh, MorphPair, Keyframes, BlendShapes, Md2Keyframes, GltfScene>;

/// The first mesh of the source: the one drawn at t = 0 (a keyframe scene: meshes[0]; "" when
/// none is given).
[[nodiscard]] const std::filesystem::path& first_mesh(const AnimationSource& source);

/// The command line's and a layered scene file's ways of changing a source. set_mesh_a replaces
/// the first mesh (a keyframe source becomes that SingleMesh; an MD2 source takes it as its
/// file), set_mesh_b makes a MorphPair of the first mesh and `b` (keeping t), set_t sets t (a
/// keyframe or MD2 source has none: unchanged).
void set_mesh_a(AnimationSource& source, const std::filesystem::path& a);
void set_mesh_b(AnimationSource& source, const std::filesystem::path& b);
void set_t(AnimationSource& source, float t);
/// Shows display frame `frame` of a keyframe, MD2 or glTF source (a glTF source's time is given
/// up for it); no effect on the others.
void set_frame(AnimationSource& source, std::int64_t frame);
/// The t of the source; a keyframe source: the local t of its frame; an MD2 source: 0 (its
/// frames are counted only once the file is read).
[[nodiscard]] float source_t(const AnimationSource& source);

/// Largest image: 16384 × 16384, each side's limit (raster::k_max_frame_side). A PNG is streamed
/// to its encoder band by band, a few hundred MiB at that size; a float framebuffer (EXR, the
/// viewer) needs about 36 bytes a pixel (docs/commands.md, "Memory").
constexpr std::int64_t k_max_pixels = std::int64_t{16384} * 16384;

/// Every render option. Member initialisers are the defaults (those of `mmm render`).
struct SceneSpec {
    AnimationSource source;            ///< what is drawn: a single mesh until said otherwise
    int width = 512;
    int height = 512;
    CameraSpec camera;
    /// Empty: GL_LIGHT0's defaults (white, from the viewer: eye-space direction (0, 0, 1, 0)).
    std::vector<raster::Light> lights;
    glm::vec4 global_ambient{0.2f, 0.2f, 0.2f, 1.0f};
    bool lighting = true;
    bool local_viewer = false;
    bool two_sided = false;
    raster::ColorControl color_control = raster::ColorControl::single_color;
    bool color_material = false;
    TextureUnitSpec texture0;          ///< path not given: map_Kd of the first key's material
    TextureUnitSpec texture1;          ///< path not given: map_Kd of the second key's material, else texture0
    std::optional<float> blend;        ///< GL_INTERPOLATE factor; not given: follows the frame's t
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    int threads = 0;                   ///< 0 = all cores; the pixels never depend on it
    bool morph_texcoords = true;
    bool cull_back_faces = false;
    /// Follow each material's sidedness (glTF doubleSided): raster::Scene::material_sides.
    bool material_sides = false;
    raster::DebugView debug_view = raster::DebugView::none;
    std::vector<MaterialOverride> material_overrides;
    OutputSpec output;
    /// How large an input may be (--max-file-bytes, --max-texture-pixels; never from a scene file).
    core::Limits limits;
    /// Where the models' references (mtllib, texture maps, glTF buffers and images, MD2 skins)
    /// may lie (--asset-root, the scene key asset_root; loaders/asset_path.hpp). Empty: each
    /// model's own folder.
    std::filesystem::path asset_root;
};

/// Which keys and local t the keyframe scene's display frame shows (morph::sample_keys).
[[nodiscard]] morph::KeySample keyframe_sample(const Keyframes& keyframes);

/// One frame of a scene as load_assets and prepare_frame take it.
struct FrameChoice {
    std::vector<std::filesystem::path> keys;  ///< the meshes to load, in order; keys[0] sets the layout
    std::size_t from = 0, to = 0;             ///< the morph keys[from] → keys[to] at t
    float t = 0.0f;
    float blend = 0.0f;                       ///< the texture dissolve (spec.blend, else t)
    /// Blend shapes: keys[1...] are the targets with these weights; from, to and t are unused.
    std::vector<float> weights;
};

/// SingleMesh: {path}, 0 → 0 at t. MorphPair: {a, b}, 0 → 1 at t. Keyframes: {the frame's key,
/// the next key}, 0 → 1 at the local t of keyframe_sample (blend, when not given, follows that t,
/// so the texture dissolves from each key's map_Kd to the next one's). BlendShapes: {base,
/// targets...} with the weights. Md2Keyframes: {the file}; load_assets makes its frames the keys
/// and choose_md2_frame picks among them. GltfScene: {the file}, 0 → 0 (load_assets draws the
/// file's moment as the one key). The blend is spec.blend when given, else that t.
[[nodiscard]] FrameChoice choose_frame(const SceneSpec& spec);

/// The moment a glTF source shows, in seconds: `time`, else frame / display_fps.
[[nodiscard]] double gltf_seconds(const GltfScene& gltf);

/// The frame of an MD2 source once its `key_count` frames are loaded: keys[key] → keys[next]
/// at the local t of morph::sample_keys (keys itself is left empty).
[[nodiscard]] FrameChoice choose_md2_frame(const SceneSpec& spec, const Md2Keyframes& md2, std::size_t key_count);

struct SceneSpecResult {
    SceneSpec spec;
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// Reads a scene file (format: scene/SCENE.md). Paths in it are made relative to the
/// file's folder. Unknown keys and wrong types are errors naming the place and the JSON path,
/// e.g. `scene.json:7:9: error: lights[1].colour: unknown key`. Keys the file does not set keep
/// their value from `base`. Top-level keys listed in `ignored_keys` are allowed and skipped (the
/// golden suite keeps its tolerances next to the scene).
[[nodiscard]] SceneSpecResult load_scene_json(const std::filesystem::path& path, const SceneSpec& base = {},
                                              const std::vector<std::string>& ignored_keys = {});
/// The same for JSON text; `file_name` is used in diagnostics, `base_dir` resolves paths.
[[nodiscard]] SceneSpecResult parse_scene_json(std::string_view text, const std::string& file_name,
                                               const std::filesystem::path& base_dir,
                                               const SceneSpec& base = {},
                                               const std::vector<std::string>& ignored_keys = {});

/// Why `path` cannot be read as an input file: "not found", "is a directory", "is not a
/// regular file" (a device, a FIFO...), or "" when it is a regular file.
[[nodiscard]] std::string input_file_problem(const std::filesystem::path& path);

/// True when a and b are parallel (or either is zero), within float rounding: a camera whose
/// up vector is parallel to its view direction has no defined orientation.
[[nodiscard]] bool vectors_parallel(glm::vec3 a, glm::vec3 b);

}  // namespace mmm::scene

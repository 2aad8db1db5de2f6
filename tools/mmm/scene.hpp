#pragma once
// The scene: every render option in one struct, read from JSON or built from flags, and the
// steps that turn it into pixels. Shared by `mmm render`, `mmm sequence`, `mmm demo`, the golden
// suite and the Mesa cross-check, so all of them draw a scene the same way.
//
//   SceneSpec ──load_assets──▶ SceneAssets ──prepare_frame(t)──▶ PreparedScene ──render_scene──▶
//   Framebuffer ──write_framebuffer──▶ file
//
// prepare_scene() does the first two steps at spec.t. The format of scene files is documented
// in tools/mmm/SCENE.md. Nothing here prints; problems come back as loaders::Diagnostic.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mmm/loaders/diagnostics.hpp"
#include "mmm/loaders/image.hpp"
#include "mmm/loaders/limits.hpp"
#include "mmm/loaders/obj.hpp"
#include "mmm/morph/morph.hpp"
#include "mmm/raster/raster.hpp"

namespace mmm::cli {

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
    raster::Sampler sampler;  ///< bilinear, repeat (the issue's default; no mipmaps)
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
    std::optional<loaders::PixelType> pixel_type;
    std::optional<bool> depth;   ///< write depth as an extra "Z" channel (EXR); default: EXR only
    bool force = false;          ///< --force: replace a read-only file (never from a scene file)
    std::optional<int> png_compression;  ///< zlib level 0..9 for PNG; default: loaders' fast level
};

/// Keyframe meshes authored at `source_fps` and played at `display_fps` (Quake MD2 style): the
/// scene draws display frame `frame` through morph::sample_keys. resolve_keyframes() turns that
/// into mesh_a = key, mesh_b = next key and t = the local t, so everything that draws a
/// SceneSpec draws a keyframe scene unchanged. The camera is framed on meshes[0] for every frame.
struct KeyframesSpec {
    std::vector<std::filesystem::path> meshes;  ///< empty: not a keyframe scene; else at least 2
    double source_fps = 0.0;                    ///< keys per second
    double display_fps = 0.0;                   ///< frames shown per second
    std::int64_t frame = 0;                     ///< display frame drawn (negative: before the start)
    morph::EndMode end = morph::EndMode::clamp;
    bool active() const { return !meshes.empty(); }
};

/// Largest image (8192 × 8192: about 1.3 GB of colour and depth); either side may be up to 16384.
constexpr std::int64_t k_max_pixels = std::int64_t{8192} * 8192;

/// Every render option. Member initialisers are the defaults (those of `mmm render`).
struct SceneSpec {
    std::filesystem::path mesh_a;
    std::filesystem::path mesh_b;      ///< empty: draw A alone (no morph)
    /// glTF 2.0 morph targets (full meshes with A's layout) and their weights: the frame is
    /// morph::blend_shapes(A, targets, weights) instead of the A→B morph. Excludes mesh_b.
    std::vector<std::filesystem::path> blend_targets;
    std::vector<float> blend_weights;
    float t = 0.0f;                    ///< morph factor: 0 = A, 1 = B, bit for bit
    /// Active: mesh_a, mesh_b and t are derived from it (resolve_keyframes), never set directly.
    KeyframesSpec keyframes;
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
    TextureUnitSpec texture0;          ///< path not given: map_Kd of A's material
    TextureUnitSpec texture1;          ///< path not given: map_Kd of B's material, else texture0
    std::optional<float> blend;        ///< GL_INTERPOLATE factor; not given: follows t
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    int threads = 0;                   ///< 0 = all cores; the pixels never depend on it
    bool morph_texcoords = true;
    bool cull_back_faces = false;
    raster::DebugView debug_view = raster::DebugView::none;
    std::vector<MaterialOverride> material_overrides;
    OutputSpec output;
    /// How large an input may be (--max-file-bytes, --max-texture-pixels; never from a scene file).
    loaders::Limits limits;

    float effective_blend() const { return blend.value_or(t); }
};

/// Which keys and local t the keyframe scene's display frame shows (morph::sample_keys).
/// Precondition: keyframes.active().
[[nodiscard]] morph::KeySample keyframe_sample(const KeyframesSpec& keyframes);

/// For a keyframe scene: mesh_a = meshes[key], mesh_b = meshes[next], t = the local t of
/// keyframe_sample (blend, when not given, follows that t as in any A→B scene, so the texture
/// dissolves from each key's map_Kd to the next one's). Does nothing when keyframes are off.
void resolve_keyframes(SceneSpec& spec);

struct SceneSpecResult {
    SceneSpec spec;
    std::vector<loaders::Diagnostic> diagnostics;
    bool ok() const { return !loaders::has_errors(diagnostics); }
};

/// Reads a scene file (format: tools/mmm/SCENE.md). Paths in it are made relative to the
/// file's folder. A keyframe scene comes back resolved (resolve_keyframes). Unknown keys and wrong types are errors naming the place and the JSON path,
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

/// The loaded meshes, materials and textures of a scene: everything that does not change with t.
/// `keys` holds A, B (when given), and for keyframe sequences further meshes.
struct SceneAssets {
    std::vector<morph::Frame> keys;
    std::vector<std::string> key_names;          ///< file names, for messages
    std::vector<std::int32_t> triangle_material; ///< from A; -1 = GL's default material
    raster::Scene scene;                         ///< everything but the morph-dependent blend
    std::vector<loaders::Diagnostic> diagnostics;
    bool ok() const { return !loaders::has_errors(diagnostics); }
};

/// Loads spec.mesh_a, spec.mesh_b and `extra_keys` (in this order), checks that each key can
/// be morphed with the first (morph::check_compatible; its message becomes a mesh-mismatch
/// error), converts materials (MTL → GL, Ns through raster::shininess_from_ns), loads textures,
/// fills lights and camera. The camera is framed on A, or for a keyframe scene on its first key
/// (loaded for that when it is not A), so every display frame of an animation has one camera. A missing map_Kd file is a warning and samples as white; a missing --texture file
/// or an unreadable image is an error.
/// The mesh files are read side by side on up to spec.threads threads (0 = all cores); their
/// diagnostics are kept per file and come in file order, so nothing depends on the count.
[[nodiscard]] SceneAssets load_assets(const SceneSpec& spec,
                                      const std::vector<std::filesystem::path>& extra_keys = {});

/// A scene ready to draw: the raster scene and the morphed vertex arrays it is drawn with.
struct PreparedScene {
    raster::Scene scene;
    morph::Frame frame;
    std::vector<std::int32_t> triangle_material;
    std::vector<loaders::Diagnostic> diagnostics;
    bool ok() const { return !loaders::has_errors(diagnostics); }
    /// Spans into `frame` and `triangle_material`: valid while this object lives unchanged.
    raster::DrawMesh mesh() const;
};

/// keys[from] → keys[to] at `t` (morph::morph, exact at both ends), with `blend` as the texture
/// dissolve factor. Precondition: assets.ok(), from and to index assets.keys.
[[nodiscard]] PreparedScene prepare_frame(const SceneAssets& assets, const SceneSpec& spec,
                                          std::size_t from, std::size_t to, float t, float blend);

/// load_assets + prepare_frame(0, 1 or 0, spec.t, spec.effective_blend()).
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

/// Writes the framebuffer through loaders::write_image (temporary file + rename). The format
/// follows the extension; see OutputSpec for the pixel type and depth defaults.
/// Returns "" on success, else the error message.
[[nodiscard]] std::string write_framebuffer(const std::filesystem::path& path, const raster::Framebuffer& fb,
                                            const OutputSpec& output = {});

/// The same, releasing the framebuffer's memory before the file is encoded (a smaller peak).
[[nodiscard]] std::string write_framebuffer(const std::filesystem::path& path, raster::Framebuffer&& fb,
                                            const OutputSpec& output = {});

/// Why `path` cannot be read as an input file: "not found", "is a directory", "is not a
/// regular file" (a device, a FIFO...), or "" when it is a regular file.
[[nodiscard]] std::string input_file_problem(const std::filesystem::path& path);

/// Refuses, before the OBJ reader sees it, a mesh file it would misread: anything that is not
/// a regular file, a name without the .obj extension (wrong-format), binary content.
[[nodiscard]] std::optional<loaders::Diagnostic> mesh_file_problem(const std::filesystem::path& path);

/// True when a and b are parallel (or either is zero), within float rounding: a camera whose
/// up vector is parallel to its view direction has no defined orientation.
[[nodiscard]] bool vectors_parallel(glm::vec3 a, glm::vec3 b);

/// "the morph at t = 1e+06 overflows: vertex 0 position is inf" when a position of `frame` is
/// not finite, else "".
[[nodiscard]] std::string morph_overflow(const morph::Frame& frame, float t);
[[nodiscard]] std::string morph_overflow_message(float t, const std::string& problem);

/// morph::Frame view of a loaded mesh (the vertex arrays and indices, copied).
[[nodiscard]] morph::Frame frame_from_mesh(const loaders::Mesh& mesh);

/// GL material from an MTL material (alpha of diffuse = d, Ns mapped to 0..128).
[[nodiscard]] raster::Material material_from_mtl(const loaders::Material& m);

}  // namespace mmm::cli

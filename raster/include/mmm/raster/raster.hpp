#pragma once
// mmm's rasterizer: OpenGL 1.x fixed-function semantics on the CPU, the same bits everywhere.
//
// Conventions (each one is tested; see raster/README.md for the pipeline walk-through):
//  - Camera as gluLookAt + gluPerspective; clip space and NDC as OpenGL (z in -1..1, window
//    z = 0.5 * z_ndc + 0.5, depth range 0..1).
//  - Window y grows *downwards* in the framebuffer (row 0 is the top of the image), so the
//    picture reads like glReadPixels output flipped for image files.
//  - Pixel centres at +0.5; 8 subpixel bits (positions snapped to 1/256 pixel, round half
//    away from zero); top-left fill rule; edge functions in exact 64-bit integer arithmetic.
//  - CCW (in GL's window coordinates, y up) is front.
//  - Lighting per vertex in eye space (GL 1.5 §2.14.1), Gouraud interpolation, perspective
//    correct colors and texcoords. Our own pow for the specular exponent.
//  - Texture v = 0 is the bottom row of the image (OBJ and GL convention).
//  - Threads work on fixed screen tiles, triangles in submission order inside a tile: the
//    pixels never depend on the thread count. No FMA contraction, no libm transcendental.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace mmm::raster {

/// gluLookAt + gluPerspective parameters.
struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovy_degrees = 45.0f;
    float z_near = 0.1f;
    float z_far = 100.0f;
};

/// GL light (GL 1.5 §2.14.1, table 2.10 defaults for lights other than LIGHT0).
struct Light {
    /// w = 0: direction *towards* the light; w = 1: a point light. In world space, i.e. as
    /// GL_POSITION set after the view transform, unless `eye_space` (then as given, which is
    /// GL_LIGHT0's default (0, 0, 1, 0): a light at the viewer).
    glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
    bool eye_space = false;
    glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 diffuse{1.0f};
    glm::vec4 specular{1.0f};
    glm::vec3 spot_direction{0.0f, 0.0f, -1.0f};  ///< same space as position
    float spot_exponent = 0.0f;
    float spot_cutoff_degrees = 180.0f;  ///< 180 = not a spot light
    float constant_attenuation = 1.0f;
    float linear_attenuation = 0.0f;
    float quadratic_attenuation = 0.0f;
};

enum class Filter { nearest, bilinear, trilinear };
enum class Wrap { repeat, clamp_to_edge, mirrored_repeat };

struct Sampler {
    Filter filter = Filter::bilinear;
    Wrap wrap_s = Wrap::repeat;
    Wrap wrap_t = Wrap::repeat;
    friend bool operator==(const Sampler&, const Sampler&) = default;
};

/// GL material (defaults: GL's default material), with the GL state that a draw call of its
/// triangles sets: its textures' sampler and texture matrix per unit, its colour material and
/// its faces. The defaults leave all of that to the Scene, as before materials carried any.
struct Material {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.0f;  ///< GL's 0..128 (the caller maps MTL Ns)
    int texture0 = -1;       ///< index into Scene::textures, -1 = none
    int texture1 = -1;       ///< index into Scene::textures, -1 = none
    /// The sampler state of the texture bound on unit 0 / 1 (GL keeps it in the texture object;
    /// glTF's textures[].sampler). Empty: Scene::sampler0 / sampler1. Scene::sampler0_wins says
    /// which parts of the scene's sampler replace it anyway (unit_sampler).
    std::optional<Sampler> sampler0, sampler1;
    /// The texture coordinate set unit 0 / 1 reads: 0 = DrawMesh::texcoords, 1 = texcoords1 (GL
    /// has one current texcoord per unit; glTF's texCoord).
    int texcoord0 = 0, texcoord1 = 0;
    /// The texture matrix of unit 0 / 1 (GL 1.5 §2.11.2), applied to (s, t, 1) before sampling;
    /// only affine 2D maps (the last row stays (0, 0, 1)), e.g. KHR_texture_transform's.
    glm::mat3 texture_matrix0{1.0f}, texture_matrix1{1.0f};
    /// GL_COLOR_MATERIAL (AMBIENT_AND_DIFFUSE) on for this material's triangles: the vertex
    /// colour replaces ambient and diffuse (glTF's COLOR_0). Scene::color_material turns it on
    /// for every material.
    bool color_material = false;
    /// The file's word on the faces (glTF doubleSided); empty: none (OBJ, MD2). Only used when
    /// Scene::material_sides: false culls back faces, true lights them two-sided.
    std::optional<bool> double_sided;
};

/// Which parts of a Scene sampler replace a material's own sampler (an explicit --filter or
/// --wrap wins over the file's per-texture state).
struct SamplerPrecedence {
    bool filter = false;
    bool wrap = false;
};

/// RGBA texels, row 0 = the *top* row of the image file (the sampler maps v = 0 to the bottom
/// row), stored as the file has them: 8-bit values in `rgba8` (4 bytes a texel, a quarter of the
/// floats' memory), which read as float(v) / 255.0f, the value read_image gives for them; float
/// values (EXR, HDR, generated textures) in `texels`. One of the two holds the texels; `texels`
/// wins when both do. Mip levels are built on demand by prepare_mipmaps (2×2 box filter, GL's
/// floor-halving sizes) and are float.
struct Texture {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> texels;
    std::vector<std::uint8_t> rgba8;
    std::vector<Texture> mips;  ///< levels 1..n; empty until prepare_mipmaps
    /// Texels held: texels.size(), else rgba8.size() / 4.
    std::size_t texel_count() const { return texels.empty() ? rgba8.size() / 4 : texels.size(); }
    /// Texel `index` (row-major from the top row) as the sampler reads it, from either storage.
    glm::vec4 texel(std::size_t index) const;
};
/// The texture of float RGBA values (`rgba`: 4 floats a texel, top row first): 8-bit storage when
/// every value is exactly float(v) / 255.0f for a v in 0..255 (what an 8-bit file decodes to),
/// else float storage. Either way each texel reads back as the very float given.
Texture texture_from_rgba(int width, int height, std::span<const float> rgba);
void prepare_mipmaps(Texture& texture);

/// Debug views (the shaded image is replaced where a triangle is visible, the background stays):
///  - depth: window z of the visible surface, its range stretched to white (near) .. black (far);
///  - normals: eye-space normal n as n/2 + 1/2 (x red, y green, z blue);
///  - uv: (fract(u), fract(v), 0);
///  - coverage: white where any triangle covers the pixel centre (before the depth test);
///  - overdraw: n / k_overdraw_per_unit in r, g and b for a pixel covered n times (exact);
///  - wireframe: the shaded image with white lines within half a pixel inside each edge;
///  - triangle_id: triangle_id_color(index of the input triangle).
enum class DebugView { none, depth, normals, uv, coverage, overdraw, wireframe, triangle_id };
constexpr int k_overdraw_per_unit = 8;
/// A distinct colour per triangle, exact in 8 bits: triangle_id_from_rgb8 reads the id back
/// from the to_rgba8 bytes (0xFFFFFFFF for black, i.e. no triangle; ids are modulo 2^24).
glm::vec4 triangle_id_color(std::uint32_t triangle_id);
std::uint32_t triangle_id_from_rgb8(std::uint8_t r, std::uint8_t g, std::uint8_t b);

enum class ColorControl { single_color, separate_specular };

/// Everything that is drawn, apart from the vertex data.
struct Scene {
    Camera camera;
    int width = 512;
    int height = 512;
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    std::vector<Light> lights;                   ///< empty (with lighting): emission + ambient × global ambient only, as GL with every light off
    glm::vec4 global_ambient{0.2f, 0.2f, 0.2f, 1.0f};
    bool local_viewer = false;
    bool two_sided = false;
    ColorControl color_control = ColorControl::single_color;
    bool color_material = false;                 ///< vertex colors replace ambient + diffuse
    bool lighting = true;                        ///< false: vertex color (or white) unlit
    std::vector<Material> materials;             ///< triangle material -1 uses GL's default
    /// Indexed by Material::texture0/1; never null. Shared and read-only, so the frames of an
    /// animation (and copies of a Scene) refer to one copy of the texels.
    std::vector<std::shared_ptr<const Texture>> textures;
    Sampler sampler0;                            ///< for materials without their own (Material::sampler0)
    Sampler sampler1;
    SamplerPrecedence sampler0_wins;             ///< what of sampler0 replaces a material's own
    SamplerPrecedence sampler1_wins;
    float blend = 0.0f;                          ///< GL_INTERPOLATE factor: 0 = tex0, 1 = tex1
    bool cull_back_faces = false;
    /// Follow each material's double_sided (glTF's faces): a single-sided material's back faces
    /// are culled, a double-sided one's are lit with the flipped normal. Added to (never
    /// removing) cull_back_faces and two_sided; materials without a word are unaffected.
    bool material_sides = false;
    DebugView debug_view = DebugView::none;
};

/// The sampler unit 0 or 1 samples with for `material` (null: GL's default material): its own
/// sampler where it has one, with the filter and/or wraps of Scene::sampler0/1 where
/// Scene::sampler0_wins/sampler1_wins say so; else the scene's.
Sampler unit_sampler(const Scene& scene, const Material* material, int unit);
/// The faces GL draws for `material`'s triangles: back faces culled, and back faces lit
/// two-sided (Scene::cull_back_faces, two_sided and material_sides).
struct FaceState {
    bool cull_back = false;
    bool two_sided = false;
};
FaceState face_state(const Scene& scene, const Material* material);

/// The three kinds of primitive GL 1.x rasterizes (GL 1.5 §3.3 points, §3.4 lines, §3.5 polygons).
enum class PrimitiveKind : std::uint8_t { triangles, lines, points };
/// `count` primitives of one kind, the next ones of that kind in its index array.
struct PrimitiveRun {
    PrimitiveKind kind = PrimitiveKind::triangles;
    std::uint32_t count = 0;
};

/// The vertex data to draw; arrays are either empty or one entry per vertex. Lines and points
/// index the same vertex arrays as triangles (one transform, one lighting, one morph); their
/// members come last and have default initialisers, so `{positions, ..., triangle_material}`
/// still initialises a mesh of triangles.
struct DrawMesh {
    std::span<const glm::vec3> positions;
    std::span<const glm::vec3> normals;
    std::span<const glm::vec2> texcoords;
    std::span<const glm::vec4> colors;
    std::span<const std::uint32_t> indices;          ///< 3 per triangle
    std::span<const std::int32_t> triangle_material; ///< empty = all -1
    /// A second texcoord set (glTF's TEXCOORD_1), read by a unit whose Material::texcoord0/1 is 1
    /// (after the triangles' arrays, so that initialiser lists naming those keep their meaning).
    std::span<const glm::vec2> texcoords1{};
    /// GL_LINES: 2 per segment (strips and loops are expanded by the caller); width 1, not
    /// antialiased, the diamond-exit rule (raster/README.md, "Lines and points").
    std::span<const std::uint32_t> line_indices{};
    std::span<const std::int32_t> line_material{};     ///< one per segment; empty = all -1
    /// GL_POINTS: 1 per point; size 1, not antialiased.
    std::span<const std::uint32_t> point_indices{};
    std::span<const std::int32_t> point_material{};    ///< one per point; empty = all -1
    /// The submission order between the kinds, as runs drawn one after the other (a tie in the
    /// depth test goes to the first drawn). Empty: all triangles, then all lines, then all points.
    /// Primitives the runs do not reach are drawn after them in that same order.
    std::span<const PrimitiveRun> order{};
};

/// Which planes of the finished frame a draw keeps. The frame is drawn in 64×64 tiles into
/// buffers of the drawing thread; each finished tile is stored into the kept planes only, so a
/// plane nobody asked for is never made at full size.
struct Planes {
    bool rgba8 = false;  ///< 8-bit RGBA, round(clamp(c) · 255) per channel (GL's conversion)
    bool color = true;   ///< float RGBA, clamped 0..1 (debug views may exceed)
    bool depth = true;   ///< window z, 1 = far (cleared value)
};

struct Framebuffer {
    int width = 0;
    int height = 0;
    /// The planes render() fills (the others are left empty). The default, colour and depth in
    /// float, is 20 bytes a pixel; 8-bit RGBA alone is 4.
    Planes keep;
    std::vector<glm::vec4> color;     ///< row 0 = top; when keep.color
    std::vector<float> depth;         ///< when keep.depth
    std::vector<std::uint8_t> rgba8;  ///< 4 bytes a pixel, row 0 = top; when keep.rgba8
    /// Allocates w × h pixels of the kept planes: colour (0, 0, 0, 1), depth 1, bytes 0 0 0 255.
    void resize(int w, int h);
    /// Rounds each channel as GL does for 8-bit targets: round(clamp(v) * 255). The kept rgba8
    /// plane itself, else made from the float colour.
    std::vector<std::uint8_t> to_rgba8() const;
};

/// Rows of a finished frame, handed to a BandOutput: rows [y0, y0 + rows) of every kept plane,
/// row-major, `width` pixels a row. Valid only during the call.
struct FrameBand {
    int y0 = 0;
    int rows = 0;
    int width = 0;
    const std::uint8_t* rgba8 = nullptr;  ///< 4 bytes a pixel, when planes.rgba8
    const glm::vec4* color = nullptr;     ///< when planes.color
    const float* depth = nullptr;         ///< when planes.depth
};

/// The rows of one band of tiles (the last band may have fewer).
constexpr int k_band_rows = 64;

/// A frame that is never held whole: each band of k_band_rows rows goes to `write` as soon as all
/// of its tiles are drawn, top band first, one call at a time (on one of the drawing threads,
/// while the others draw the next bands). Only a few bands are held at once, so the memory is a
/// few bands, not the image. `write` returning false stops the draw (DrawStats::cancelled).
struct BandOutput {
    Planes planes{true, false, false};
    std::function<bool(const FrameBand&)> write;
};

struct DrawOptions {
    int threads = 0;  ///< 0 = all cores; the pixels never depend on it
    /// Polled between blocks of vertices, chunks of triangles and tiles (a 64x64 tile is the
    /// longest wait): once it reads true the draw stops early, leaving an unfinished picture,
    /// and DrawStats::cancelled says so. For a caller that must stay interruptible (Python's
    /// Ctrl-C); null: never cancelled. Never changes the pixels of a draw that finishes.
    const std::atomic<bool>* cancel = nullptr;
};

struct DrawStats {
    std::uint64_t triangles_in = 0;       ///< indices.size() / 3
    std::uint64_t triangles_culled = 0;   ///< back faces dropped by cull_back_faces
    std::uint64_t triangles_clipped = 0;  ///< inputs that crossed near, far or the guard band
    std::uint64_t triangles_drawn = 0;    ///< sent to the rasterizer after clipping (one input may
                                          ///< give several; zero-area and off-screen ones are not)
    std::uint64_t fragments = 0;          ///< pixel centres covered, before the depth test
                                          ///< (line and point fragments included)
    std::uint64_t lines_in = 0;           ///< line_indices.size() / 2
    std::uint64_t lines_drawn = 0;        ///< segments left after clipping with a fragment to make
    std::uint64_t points_in = 0;          ///< point_indices.size()
    std::uint64_t points_drawn = 0;       ///< points inside the view volume and the viewport
    bool cancelled = false;               ///< DrawOptions::cancel stopped the draw: the picture is unfinished
};

/// The largest side of a frame: render() clamps each side of the scene to 0..k_max_frame_side.
constexpr int k_max_frame_side = 16384;

/// Clears `target` to the scene's size (each side clamped to 0..16384) and background, then
/// draws. Same inputs, same bits. Triangles with an out-of-range index or a non-finite position
/// are skipped. The per-frame work arrays are kept per calling thread and reused by the next
/// call (no allocation per frame in an animation); they never influence the pixels.
/// Only the planes of target.keep are filled.
DrawStats render(const DrawMesh& mesh, const Scene& scene, const DrawOptions& options, Framebuffer& target);

/// The same draw, its rows streamed to `output` band by band (the same bits as render() gives in
/// the same planes). The bands of the depth view come once every tile is drawn: its grey levels
/// stretch the whole frame's depth range, so that view holds a float depth plane at full size.
/// A cancelled draw stops handing out bands.
DrawStats render_bands(const DrawMesh& mesh, const Scene& scene, const DrawOptions& options, const BandOutput& output);

/// The matrices the camera gives (gluLookAt, gluPerspective with width/height aspect), built
/// with mmm's own tan so every platform gets the same bits.
glm::mat4 view_matrix(const Camera& camera);
glm::mat4 projection_matrix(const Camera& camera, float aspect);

/// MTL Ns → GL shininess: clamp(Ns, 0, 128). Ns is a Blinn-Phong exponent already (the Khronos
/// converter writes 2/roughness⁴ − 2; three.js, assimp, tinyobjloader pass it through), so it is
/// not rescaled; exponents above GL's 128 limit are clamped (see raster/src/lighting.cpp).
float shininess_from_ns(float ns);

/// A texture matrix (Material::texture_matrix0/1) T(offset) · R(radians) · S(scale) on (s, t, 1),
/// as glTranslate, glRotate about the r axis (counter-clockwise in (s, t)) and glScale would
/// build it, with mmm's own sin and cos (the same bits everywhere).
glm::mat3 texture_matrix_trs(glm::vec2 offset, float radians, glm::vec2 scale);

/// x^y for x ≥ 0 with mmm's own log2/exp2 (libm's pow differs between platforms).
float pow_deterministic(float x, float y);

}  // namespace mmm::raster

#pragma once
// Wavefront OBJ + MTL reader and OBJ writer.
//
// Output: a triangulated, indexed mesh with *unified vertices*: one vertex per distinct
// (v, vt, vn) index triple, numbered in order of first appearance in the face list. Two files
// with the same face lines therefore give vertex arrays that correspond one to one, which is
// what the morph relies on.
//
// Conventions: texcoords are stored as in the file (OBJ v = 0 is the *bottom* row of the image;
// the sampler flips). Colors from `v x y z r g b` are stored as read (no colour-space conversion).
//
// Reading rules (details and reasons in loaders/README.md):
//  - Text: UTF-8 (a BOM is skipped), LF or CRLF, `\` continues a line. UTF-16, NUL bytes and
//    invalid UTF-8 are `not_text` errors. Columns are 1-based bytes of the physical line (after
//    the BOM on line 1). A `#` at the start of a field begins a comment.
//  - Floats are correctly rounded (std::from_chars); nan, inf and overflow are errors, underflow
//    gives a signed zero. Indices are 1-based or negative; they must refer to elements already
//    defined.
//  - Polygons: ear clipping on the best-fit plane; a convex polygon becomes the fan (0,1,2),
//    (0,2,3), ...; one `polygon_triangulated` warning per file.
//  - Normals: when corners lack vn (and generate_normals), area-weighted per (position, smoothing
//    group), across UV seams; a file without any `s` is one smooth group; `s off`/`s 0` faces are
//    flat. Corners without vn in a file that has some get generated normals, or (0,0,0) when
//    generation is off.
//  - Groups: each `g`/`o` starts a group (an empty one is renamed, never kept); faces before any
//    are in "default". `g a b` is named "a b".
//  - Materials: `usemtl` names are resolved after all libraries are read; the first material of
//    a name wins; `usemtl` alone is the material "" (Blender's unnamed one) or the default.
//  - Any error (in the OBJ or a library it names) leaves `mesh` empty except the three counts.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/limits.hpp"

namespace mmm::loaders {

/// Options of one `map_*` statement. Parsed and kept; mmm's renderer uses only the file name.
struct TextureMap {
    std::string path;            ///< resolved relative to the MTL file; backslashes become '/'
    std::string raw_options;     ///< the option text as written (e.g. "-s 2 2 1 -clamp on")
    glm::vec3 offset{0.0f};      ///< -o
    glm::vec3 scale{1.0f};       ///< -s
    glm::vec3 turbulence{0.0f};  ///< -t
    bool clamp = false;          ///< -clamp on
    bool blend_u = true;         ///< -blendu
    bool blend_v = true;         ///< -blendv
    float bump_multiplier = 1.0f;        ///< -bm
    float mm_base = 0.0f, mm_gain = 1.0f;  ///< -mm
    char imfchan = 0;            ///< -imfchan (0 = not given)
    std::string type;            ///< -type
    int texres = 0;              ///< -texres (0 = not given)
    bool empty() const { return path.empty(); }
};

/// An MTL material. The defaults are OpenGL's default material, so a mesh with no MTL renders
/// as OpenGL would draw it (GL 1.5 §2.14.1, table 2.10).
struct Material {
    std::string name;
    glm::vec3 ambient{0.2f};     ///< Ka
    glm::vec3 diffuse{0.8f};     ///< Kd
    glm::vec3 specular{0.0f};    ///< Ks
    glm::vec3 emission{0.0f};    ///< Ke
    float shininess = 0.0f;      ///< Ns, as written (0..1000); the renderer maps it to GL's 0..128
    float optical_density = 1.0f;  ///< Ni
    float dissolve = 1.0f;       ///< d (or 1 - Tr)
    int illum = 2;
    TextureMap map_Ka, map_Kd, map_Ks, map_Ns, map_d, map_bump;
    core::SourceLoc defined_at;
};

struct Group {
    std::string name;             ///< `g` names joined by a space, or the `o` name
    std::uint32_t first_triangle = 0;
    std::uint32_t triangle_count = 0;
};

/// The primitive kinds a mesh can hold besides triangles (OBJ `l` and `p`, glTF modes 0-3).
enum class PrimitiveKind : std::uint8_t { triangles, lines, points };
/// `count` primitives of one kind, the next ones of that kind in its index list.
struct PrimitiveRun {
    PrimitiveKind kind = PrimitiveKind::triangles;
    std::uint32_t count = 0;
    bool operator==(const PrimitiveRun&) const = default;
};

struct Mesh {
    // Unified vertex arrays, all the same length (or empty when the file lacks the attribute).
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;    ///< from the file, or generated (see normals_generated)
    std::vector<glm::vec2> texcoords;  ///< (u, v) as in the file; empty if no face uses vt
    std::vector<glm::vec4> colors;     ///< RGBA; empty unless some `v` has r g b
    std::vector<std::uint32_t> indices;           ///< 3 per triangle, CCW as in the file
    std::vector<std::int32_t> triangle_material;  ///< one per triangle; -1 = default material
    /// Line segments, 2 indices each (OBJ `l` chains and glTF strips and loops expanded), and
    /// points, 1 each, into the same vertex arrays; with their materials (-1 = default).
    std::vector<std::uint32_t> line_indices;
    std::vector<std::int32_t> line_material;
    std::vector<std::uint32_t> point_indices;
    std::vector<std::int32_t> point_material;
    /// The order the file gives triangles, lines and points in, as runs; empty when the mesh
    /// has triangles only (then there is no order to keep). See add_primitive_run.
    std::vector<PrimitiveRun> primitive_order;
    std::vector<Material> materials;
    std::vector<Group> groups;
    bool normals_generated = false;

    // Counts of the raw statements, for `mmm info`.
    std::size_t position_count = 0;  ///< `v` lines
    std::size_t texcoord_count = 0;  ///< `vt` lines
    std::size_t normal_count = 0;    ///< `vn` lines
    std::size_t vertex_count() const { return positions.size(); }
    std::size_t triangle_count() const { return indices.size() / 3; }
    std::size_t line_count() const { return line_indices.size() / 2; }
    std::size_t point_count() const { return point_indices.size(); }
};

/// Records that `count` primitives of `kind` were just appended to `mesh` (after their index
/// lists grew): extends primitive_order, which starts with the triangles so far the first time
/// a line or point arrives.
void add_primitive_run(Mesh& mesh, PrimitiveKind kind, std::uint32_t count);

struct ObjOptions {
    bool load_materials = true;   ///< read mtllib files
    bool generate_normals = true; ///< when the file has none: area-weighted, per smoothing group
    /// Files over limits.max_file_bytes (the OBJ) or limits.max_mtl_bytes (each MTL), or an MTL
    /// with more than limits.max_materials materials, are `too_large` errors, found before the
    /// work (limits.hpp). Nothing is allocated in proportion to a number read from the file.
    core::Limits limits;
    /// The folder `mtllib` files and their texture maps must lie in (asset_path.hpp); empty: the
    /// OBJ file's folder. A reference outside it is an `asset_refused` error.
    std::filesystem::path asset_root;
    /// Keep where each triangle and vertex was written (ObjResult::sources), for following a
    /// pixel back to the file (`mmm trace`). Off by default: it costs 4 bytes per statement and
    /// triangle and 12 per vertex, which loading alone has no use for.
    bool record_sources = false;
    /// Threads for the parse of a large text (0 = every core): it is cut into chunks at line
    /// ends, read in parallel and joined in file order (loaders/README.md, "Speed"). The mesh,
    /// the sources and the diagnostics, in their order, never depend on it.
    int threads = 0;
};

/// Where the mesh's parts were written in the OBJ file (ObjOptions::record_sources). Line
/// numbers are 1-based physical lines where the statement starts; statement indices are 0-based
/// (the k-th `v` line is index k - 1, as `f 1 2 3` counts from 1).
struct ObjSources {
    std::vector<std::uint32_t> position_lines;  ///< the line of each `v`
    std::vector<std::uint32_t> texcoord_lines;  ///< the line of each `vt`
    std::vector<std::uint32_t> normal_lines;    ///< the line of each `vn`
    std::vector<std::uint32_t> face_lines;      ///< per triangle: the line of the `f` it came from
    std::vector<std::uint32_t> segment_lines;   ///< per line segment: the line of its `l`
    std::vector<std::uint32_t> point_lines;     ///< per point: the line of its `p`
    /// Per unified vertex (Mesh's arrays): the `v`, `vt` and `vn` statements of its face corners,
    /// -1 where the corners have none.
    struct Corner {
        std::int32_t v = -1, vt = -1, vn = -1;
    };
    std::vector<Corner> vertices;
    bool empty() const { return face_lines.empty() && segment_lines.empty() && point_lines.empty(); }
};

struct ObjResult {
    Mesh mesh;
    ObjSources sources;  ///< empty unless ObjOptions::record_sources (and the parse succeeded)
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// Reads an OBJ file and the MTL files it names. The file is mapped, not copied, and the pages
/// the parse has passed are handed back as it goes, so the text costs a window of memory, not
/// its size. The file must not shrink while it is read (another process truncating it raises
/// SIGBUS, as with any mapped file); a change of size is reported as `file_unreadable`.
[[nodiscard]] ObjResult read_obj(const std::filesystem::path& path, const ObjOptions& options = {});

/// Parses OBJ text. `file_name` is used in diagnostics; `base_dir` resolves mtllib paths
/// (an empty base_dir skips materials).
[[nodiscard]] ObjResult parse_obj(std::string_view text, const std::string& file_name,
                                  const std::filesystem::path& base_dir, const ObjOptions& options = {});

struct MtlResult {
    std::vector<Material> materials;
    std::vector<core::Diagnostic> diagnostics;
};

/// Parses MTL text; texture paths are resolved against `base_dir` and must lie inside
/// `asset_root` (empty: base_dir), else they are `asset_refused` errors (asset_path.hpp). More
/// than `limits.max_materials` materials is a `too_large` error (the rest is not read).
[[nodiscard]] MtlResult parse_mtl(std::string_view text, const std::string& file_name,
                                  const std::filesystem::path& base_dir, const core::Limits& limits = {},
                                  const std::filesystem::path& asset_root = {});

/// Writes `mesh` as OBJ text: v, vt, vn, (v r g b when colors), then its primitives in
/// primitive_order: `f v/t/n` triangles, `l v/t` chains of line segments (a segment starting
/// where the last one ended continues its statement) and `p v` points, one index per unified
/// vertex, in the mesh's own vertex order. Floats are printed shortest-round-trip, so reading the
/// text back gives the same float bits, corner by corner, and the same segments and points in
/// the same order. The arrays come back identical when the triangles visit the vertices in
/// order of first appearance (any mesh read from a file of triangles or convex polygons);
/// otherwise the reader renumbers them (a line or point corner written without the vt or vn
/// of a face corner it shares a vertex with is a vertex of its own when read). `mtllib` is written when non-empty; `g` and `usemtl` follow groups and materials (a
/// return to material -1 after another cannot be expressed and is not written). OBJ's `l`
/// corner has no normal slot and its `p` corner no texture slot either: those values are not
/// written (obj_write_warnings says when that loses any).
[[nodiscard]] std::string format_obj(const Mesh& mesh, const std::string& mtllib = {});

/// What format_obj(mesh) cannot hold, as `ignored_value` warnings for `file_name` (the OBJ
/// written), at most one of each: the normals of vertices that lines or points use (read back as
/// GL's current normal (0, 0, 1)) and the texture coordinates of vertices points use (read back
/// as (0, 0)), counting only the vertices whose values differ from those in their bits. None:
/// every line and point corner reads back to the values it had, as every triangle corner does.
[[nodiscard]] std::vector<core::Diagnostic> obj_write_warnings(const Mesh& mesh, const std::string& file_name);

}  // namespace mmm::loaders

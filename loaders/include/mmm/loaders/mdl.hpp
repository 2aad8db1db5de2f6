#pragma once
// Quake I MDL reader (magic "IDPO", version 6): one mmm mesh per pose, the vertex animation Quake
// plays (assimp's MDL reader gives the first frame only, so mmm reads the format itself).
//
// Output: every pose is a loaders::Mesh with the *same vertex layout*: one vertex per distinct
// (MDL vertex, seam side) pair of the triangles, numbered in order of first appearance, with the
// same triangle list in every pose. An MDL vertex on the skin's seam (onseam) used by a triangle
// that faces back (facesfront 0) samples the back half of the skin, s + skinwidth / 2, as Quake
// draws it; so such a vertex becomes two mmm vertices, one per side.
//
// Conventions (as MD2's, md2.hpp; reasons in loaders/README.md):
//  - Positions: byte * scale + translate, in double, rounded once to float. Z-up; with `y_up`
//    (the default) (x, y, z) becomes mmm's Y-up (x, z, -y).
//  - Texcoords: GLQuake's texel centres, u = (s + 0.5) / skinwidth, v = 1 - (t + 0.5) / skinheight
//    (t counts down from the skin's top row), in double, rounded once.
//  - Winding: MDL triangles are clockwise seen from the front; (a, b, c) becomes (a, c, b).
//  - Normals: the lightnormalindex byte decoded with the 162-entry table Quake shares with MD2
//    (md2_normal_table()).
//  - Frames: a single frame is one pose; a frame group's poses follow one another, each a
//    frame of `frames` (their intervals are in `frame_entries`). Animations: the poses' names
//    grouped as an MD2's (group_md2_animations).
//  - Skins: 8-bit indices into Quake's 256-colour palette, which the file does not hold (it is
//    the game's gfx/palette.lmp): kept as indices; mdl_skin_image() paints one with a palette
//    the caller gives (read_mdl_palette()). The meshes have a material only when options.skin,
//    or (read_mdl) an image named after the model next to it, gives one (MD2's skin_inferred
//    lookup: STEM.pcx, .png, .bmp, .jpg, .tga).
//
// Other formats share the extension: Half-Life's MDL ("IDST", "IDSQ") and 3D GameStudio's
// ("MDL2" .. "MDL7") are refused as wrong_format errors naming them.
//
// Bad input: the file has no offsets, its sections follow one another; each count is checked
// against Quake's (raised) maxima and every section against the bytes left, every triangle's
// indices against numverts, every normal index against the table, every name for its NUL, and
// every interval for a positive finite number, before anything is allocated in proportion to
// them. Errors name the byte offset of the field at fault: `a.mdl: error: byte 68: numframes 0
// is not in 1..65536 [malformed-statement]`.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/image.hpp"
#include "mmm/core/limits.hpp"
#include "mmm/loaders/md2.hpp"

namespace mmm::loaders {

struct MdlOptions {
    bool y_up = true;  ///< convert MDL's Z-up to mmm's Y-up: (x, y, z) -> (x, z, -y)
    /// The image every triangle samples (map_Kd), used as given. Empty: read_mdl looks for an
    /// image named after the model next to it (a skin_inferred warning names it); none: no
    /// material (parse_mdl looks for nothing).
    std::string skin;
    /// read_mdl looks for an image named after the model when `skin` is empty (false: a caller
    /// that paints the file's own skin with a palette).
    bool find_skin = true;
    /// The file is refused (`too_large`) above limits.max_file_bytes, from its size, unread.
    core::Limits limits;
};

/// A skin: one picture, or a group of pictures Quake cycles through on its own clock.
struct MdlSkin {
    bool group = false;
    std::vector<float> intervals;  ///< a group's: the end time of each picture, in seconds
    /// skinwidth x skinheight palette indices each, top row first.
    std::vector<std::vector<std::uint8_t>> pictures;
};

/// A bounding box as stored (bytes, decoded like the vertices), in the file's Z-up axes.
struct MdlBounds {
    glm::vec3 min{0.0f}, max{0.0f};
};

/// One entry of the file's frame list: a single frame (one pose) or a frame group (its poses).
struct MdlFrameEntry {
    bool group = false;
    std::size_t first_pose = 0;    ///< into MdlModel::frames
    std::size_t pose_count = 1;
    std::vector<float> intervals;  ///< a group's: the end time of each pose, in seconds
    MdlBounds bounds;              ///< a group's own box (a single frame's is its pose's)
};

struct MdlModel {
    glm::vec3 scale{1.0f}, translate{0.0f}, eye_position{0.0f};  ///< as stored (Z-up)
    float bounding_radius = 0.0f, size = 0.0f;
    int skin_width = 0, skin_height = 0;
    std::int32_t synctype = 0, flags = 0;
    std::size_t mdl_vertex_count = 0;  ///< numverts
    std::vector<MdlSkin> skins;
    std::string skin;                  ///< the skin image the meshes' material uses ("" when none)
    std::vector<MdlFrameEntry> frame_entries;
    std::vector<Md2Frame> frames;      ///< every pose, groups expanded; one vertex layout
    std::vector<MdlBounds> pose_bounds;  ///< per pose
    std::vector<Md2Animation> animations;
    /// Per mesh vertex: the MDL vertex it was made from, and 1 when it is the back-side copy of
    /// a seam vertex (s + skinwidth / 2). Mesh triangle k is the file's triangle k.
    std::vector<std::uint32_t> vertex_mdl;
    std::vector<std::uint8_t> vertex_back;
};

struct MdlResult {
    MdlModel model;
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// Reads an MDL file. Any error leaves `model` empty.
[[nodiscard]] MdlResult read_mdl(const std::filesystem::path& path, const MdlOptions& options = {});

/// Parses an MDL file held in memory; `file_name` is used in diagnostics. No image is looked for.
[[nodiscard]] MdlResult parse_mdl(std::string_view bytes, const std::string& file_name, const MdlOptions& options = {});

/// 256 RGB colours: what a skin's indices stand for.
using MdlPalette = std::array<std::array<std::uint8_t, 3>, 256>;

struct MdlPaletteResult {
    MdlPalette palette{};
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// A palette file: Quake's own form, 768 bytes of R, G, B (gfx/palette.lmp, any name), or any
/// image imageio reads with exactly 256 pixels (16 x 16, 256 x 1, ...), its pixels in row order.
[[nodiscard]] MdlPaletteResult read_mdl_palette(const std::filesystem::path& path, const core::Limits& limits = {});

/// Picture `picture` of skin `skin` painted with `palette`: RGBA of the values byte / 255 (as
/// imageio gives a PNG's), alpha 1. Precondition: both indices exist.
[[nodiscard]] core::Image mdl_skin_image(const MdlModel& model, std::size_t skin, std::size_t picture,
                                         const MdlPalette& palette);

}  // namespace mmm::loaders

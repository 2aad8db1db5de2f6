#pragma once
// Quake II MD2 reader (magic "IDP2", version 8): one mmm mesh per keyframe.
//
// Output: every frame is a loaders::Mesh with the *same vertex layout*: one vertex per distinct
// (vertex index, st index) pair of the triangles, numbered in order of first appearance, with
// the same triangle list in every frame. So any two frames can be morphed as they come.
//
// Conventions (reasons in loaders/README.md):
//  - Positions: byte * scale + translate, computed in double and rounded once to float. MD2 is
//    Z-up; with `y_up` (the default) a point (x, y, z) becomes mmm's Y-up (x, z, -y), a rotation.
//  - Texcoords: u = s / skinwidth, v = 1 - t / skinheight: MD2's t counts down from the top row
//    of the skin, OBJ's v (and mmm's) up from the bottom row.
//  - Winding: MD2 triangles are clockwise seen from the front; each (a, b, c) becomes (a, c, b),
//    mmm's counter-clockwise front face.
//  - Normals: the format's 162-entry table (md2_normal_table()), or, with
//    Md2Normals::area_weighted, area-weighted vertex normals computed per frame from the
//    positions, exactly as the OBJ reader generates them for a file without vn.
//  - Animations: consecutive frames whose names are equal after the trailing digits are
//    stripped ("run001".."run006" -> "run"), in file order.
//
// Bad input: every count and offset of the header is checked against the file size and the
// format's maxima, every triangle's indices against their counts and every name for its NUL,
// before anything is allocated in proportion to them. Errors name the byte offset of the field
// at fault: `sydney.md2: error: byte 40: num_frames 70000 ... [malformed-statement]`.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/limits.hpp"
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders {

enum class Md2Normals {
    table,          ///< the normal index stored with each vertex, decoded with md2_normal_table()
    area_weighted,  ///< generated per frame from the positions (the OBJ reader's generator)
};

struct Md2Options {
    Md2Normals normals = Md2Normals::table;
    bool y_up = true;  ///< convert MD2's Z-up to mmm's Y-up: (x, y, z) -> (x, z, -y)
    /// The skin every frame's material samples (map_Kd), used as given. Empty: read_md2 finds one
    /// next to the file (parse_md2 keeps the header's first name as stored):
    ///  - the header's first skin name under its stored path relative to the MD2 file's folder,
    ///    else its file name alone in that folder, else a file there whose name differs from it
    ///    only in letter case (a `texture_case_mismatch` warning naming both); none: the stored
    ///    path, with a `texture_missing` warning;
    ///  - no skin name: the first of STEM.pcx, .png, .bmp, .jpg, .tga in the file's folder (each
    ///    also in another letter case), with a `skin_inferred` warning naming it; none: no skin.
    std::string skin;
    /// The file is refused (`too_large`) above limits.max_file_bytes, from its size, unread.
    core::Limits limits;
    /// The folder a stored skin name must lead into (asset_path.hpp); empty: the MD2 file's
    /// folder. A stored skin that is absolute or climbs out of it is an `asset_refused` error.
    std::filesystem::path asset_root;
};

struct Md2Frame {
    std::string name;  ///< as stored (up to 15 characters)
    Mesh mesh;
};

/// A run of frames sharing a name once the trailing digits are stripped.
struct Md2Animation {
    std::string name;
    std::size_t first_frame = 0;
    std::size_t frame_count = 0;
};

struct Md2Model {
    int skin_width = 0;
    int skin_height = 0;
    std::vector<std::string> skins;  ///< the header's skin names, as stored (often Quake paths to PCX files)
    std::string skin;                ///< the skin the meshes' material uses ("" when none)
    std::size_t md2_vertex_count = 0;   ///< num_xyz: vertices per frame in the file
    std::size_t texcoord_count = 0;     ///< num_st
    std::vector<Md2Frame> frames;       ///< every mesh has the same vertex count and triangles
    std::vector<Md2Animation> animations;
    /// Per mesh vertex: the MD2 vertex (0 .. num_xyz - 1) and texture coordinate (0 .. num_st - 1)
    /// it was made from, the pair that makes it distinct. Mesh triangle k is the file's triangle k.
    std::vector<std::uint16_t> vertex_xyz, vertex_st;

    /// The first animation called `name` (a name can recur when its frames are not consecutive), or nullptr.
    const Md2Animation* find_animation(std::string_view name) const;
    /// The meshes of find_animation(name), in frame order (empty if there is none): what a morph
    /// or a sequence over that animation takes as its keys.
    std::vector<const Mesh*> animation_meshes(std::string_view name) const;
};

struct Md2Result {
    Md2Model model;
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// Reads an MD2 file. Any error leaves `model` empty.
[[nodiscard]] Md2Result read_md2(const std::filesystem::path& path, const Md2Options& options = {});

/// Parses an MD2 file held in memory; `file_name` is used in diagnostics.
[[nodiscard]] Md2Result parse_md2(std::string_view bytes, const std::string& file_name, const Md2Options& options = {});

/// Groups frame names into animations (see the conventions above).
[[nodiscard]] std::vector<Md2Animation> group_md2_animations(std::span<const std::string> frame_names);

/// The format's 162 unit normals, indexed by the byte stored with each vertex (MD2's Z-up axes).
[[nodiscard]] std::span<const glm::vec3, 162> md2_normal_table();

}  // namespace mmm::loaders

#pragma once
// Quake III MD3 reader (magic "IDP3", version 15): one mmm mesh per frame, the vertex animation
// Quake III plays (assimp's MD3 reader gives the first frame only, so mmm reads the format itself).
//
// Output: every frame is a loaders::Mesh with the *same vertex layout*: the surfaces' vertices
// one after another in file order (an MD3 surface stores one texture coordinate per vertex, so
// its vertices are already mmm's), and the same triangle list in every frame.
//
// Conventions (as MD2's, md2.hpp; reasons in loaders/README.md):
//  - Positions: int16 / 64, exact in float. Z-up; with `y_up` (the default) (x, y, z) becomes
//    mmm's Y-up (x, z, -y).
//  - Texcoords: u = s, v = 1 - t: MD3's t counts down from the top row of the image.
//  - Winding: MD3 triangles are clockwise seen from the front; (a, b, c) becomes (a, c, b).
//  - Normals: the stored latitude/longitude bytes, each a multiple of 2π/256 (Quake III's decoding):
//    (cos lat sin lng, sin lat sin lng, cos lng), with mmm's own sine and cosine in double
//    (md3_reader.cpp), rounded once to float, so every platform decodes the same bits.
//  - Animations: frame names grouped as MD2's (group_md2_animations).
//  - Textures: each surface's first shader name is its skin, found as an MD2's skin name is
//    (md2.hpp: the stored path, else its file name next to the model, else another letter case);
//    a surface without a shader has GL's default material. A skin given in the options is every
//    triangle's texture instead. Quake III's .shader scripts and .skin files are not read.
//  - Tags (attachment points) are not read.
//
// Bad input: every count and offset of the header and of each surface is checked against the
// file size and Quake III's maxima, every triangle's indices against the surface's vertex count,
// every name for its NUL, before anything is allocated in proportion to them. Errors name the
// byte offset of the field at fault: `a.md3: error: byte 76: num_frames 5000 is not in 1..1024
// [malformed-statement]`.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/limits.hpp"
#include "mmm/loaders/md2.hpp"

namespace mmm::loaders {

struct Md3Options {
    bool y_up = true;  ///< convert MD3's Z-up to mmm's Y-up: (x, y, z) -> (x, z, -y)
    std::string skin;  ///< the image every triangle samples (map_Kd), used as given; "" = the shaders'
    /// The file is refused (`too_large`) above limits.max_file_bytes, from its size, unread.
    core::Limits limits;
    /// The folder a shader's image must lie in (asset_path.hpp); empty: the MD3 file's folder.
    std::filesystem::path asset_root;
};

struct Md3Model {
    std::vector<std::string> surfaces;     ///< the surfaces' names, in file order
    std::vector<std::string> shaders;      ///< each surface's first shader name ("" when none)
    std::vector<std::size_t> surface_triangles;  ///< each surface's triangles, in mesh order
    std::vector<Md2Frame> frames;          ///< every mesh has the same vertex count and triangles
    std::vector<Md2Animation> animations;  ///< frame names grouped as an MD2's
};

struct Md3Result {
    Md3Model model;
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// Reads an MD3 file. Any error leaves `model` empty.
[[nodiscard]] Md3Result read_md3(const std::filesystem::path& path, const Md3Options& options = {});

/// Parses an MD3 file held in memory; `file_name` is used in diagnostics. No image is looked for:
/// the materials are options.skin's alone.
[[nodiscard]] Md3Result parse_md3(std::string_view bytes, const std::string& file_name, const Md3Options& options = {});

}  // namespace mmm::loaders

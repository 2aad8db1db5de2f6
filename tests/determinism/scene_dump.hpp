#pragma once
// The scene dump: everything raster::render and the morph kernel need for one scene, in a small
// binary file, so a driver that links only mmm::raster and mmm::morph (no loaders, no
// OpenImageIO, no JSON) can redo the work on another compiler, optimisation level or CPU and
// show that the bits are the same.
//
// Format (version 3), all integers little-endian, floats as their IEEE 754 bit patterns:
//   "MMMDUMP\n"  u32 version  string name
//   Scene        camera, size, lights, materials (with their texture-unit state: own samplers,
//                texcoord sets, texture matrices, colour material, sides), textures (8-bit
//                texels stored as bytes when every value is exactly k / 255.0f), samplers and
//                their precedence, blend, flags
//   Morph        kind (none | lerp | blend_shapes), t, options, frame A, frame B, targets+weights
//   triangle materials, the second texcoord set, lines and points (indices and materials) and
//   the runs that order them
//   u8 has_reference [Hashes]   the hashes the host computed from the scene it loaded, before
//                               serialisation: they prove the dump lost nothing
// Mip levels are not stored: a texture that had them gets them rebuilt by prepare_mipmaps on
// reading, which puts the mip filter inside the comparison too.
//
// Reading never trusts the file: every count is checked against the bytes that remain, sizes
// and indices are range-checked, and a problem comes back as "file: byte N: message".
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mmm/morph/morph.hpp"
#include "mmm/raster/raster.hpp"

namespace mmm::determinism {

/// How the drawn vertex arrays come from the stored frames.
enum class MorphKind : std::uint8_t {
    none,          ///< draw A as stored
    lerp,          ///< morph::morph(A, B, t)
    blend_shapes,  ///< morph::blend_shapes(A, targets, weights)
};

/// FNV-1a 64 of each result buffer (see fnv1a.hpp for the byte order).
struct Hashes {
    std::uint64_t rgba8 = 0;        ///< Framebuffer::to_rgba8()
    std::uint64_t color = 0;        ///< the float colour buffer
    std::uint64_t depth = 0;        ///< the depth buffer
    std::uint64_t morph = 0;        ///< the morphed vertex arrays that were drawn
    std::uint64_t morph_sweep = 0;  ///< the morph at a fixed set of factors (see scene_hashes.hpp)
    bool operator==(const Hashes&) const = default;
};

struct SceneDump {
    std::string name;
    raster::Scene scene;
    MorphKind kind = MorphKind::none;
    float t = 0.0f;
    bool morph_texcoords = true;
    bool renormalize_normals = true;
    morph::Frame a;
    morph::Frame b;                      ///< used by lerp
    std::vector<morph::Frame> targets;   ///< used by blend_shapes
    std::vector<float> weights;          ///< one per target
    std::vector<std::int32_t> triangle_material;
    std::vector<glm::vec2> texcoords1;   ///< the second texcoord set (glTF TEXCOORD_1), not morphed
    std::vector<std::uint32_t> line_indices;   ///< raster::DrawMesh's lines and points, into frame A's vertices
    std::vector<std::int32_t> line_material;
    std::vector<std::uint32_t> point_indices;
    std::vector<std::int32_t> point_material;
    std::vector<raster::PrimitiveRun> order;
    std::optional<Hashes> reference;
};

/// The dump as bytes (format above).
[[nodiscard]] std::vector<std::uint8_t> serialize_dump(const SceneDump& dump);

struct DumpResult {
    SceneDump dump;
    std::string error;  ///< "" on success, else "file: byte N: message"
    bool ok() const { return error.empty(); }
};

/// Parses and validates a dump; `file_name` is used in the error message.
[[nodiscard]] DumpResult parse_dump(std::span<const std::uint8_t> bytes, const std::string& file_name);

/// Reads a dump file (refuses files over 1 GiB).
[[nodiscard]] DumpResult read_dump(const std::filesystem::path& path);

/// Writes serialize_dump(dump) to `path`. Returns "" on success, else the error message.
[[nodiscard]] std::string write_dump(const std::filesystem::path& path, const SceneDump& dump);

}  // namespace mmm::determinism

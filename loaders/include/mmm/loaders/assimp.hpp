#pragma once
// The mesh formats mmm does not parse itself (3DS, Collada, FBX, LWO, DirectX .X, ASE, DXF,
// X3D, PLY, STL, ...), read by assimp in a process of its own, mmm-assimp-read, whose memory and
// CPU time are capped, so assimp's allocations, loops and crashes stay there and mmm never maps
// libassimp (loaders/README.md, "Other formats through assimp").
//
// The file is parsed by assimp's code, not mmm's: what it makes of a file is assimp's reading
// (mmm's reference is its own readers). What mmm does with the result is deterministic: the
// node hierarchy is flattened in node order with every transform in double rounded once, the
// vertex layout is the importer's own (no vertex is merged by value), and the module's output is
// bounded before it is built.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/limits.hpp"
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders {

/// True for the extensions (any letter case) read through the module: those of assimp 5.2's
/// importers, without the formats mmm reads itself (.obj, .md2, .md3, .mdl, .gltf, .glb) and without the
/// names too generic to mean a mesh (.xml, .raw).
[[nodiscard]] bool is_assimp_extension(const std::filesystem::path& path);

/// The module's extensions, lower case with the dot, in byte order (for messages and docs).
[[nodiscard]] const std::vector<std::string>& assimp_extensions();

/// A blend shape the file carries (an FBX blend-shape channel; assimp's aiAnimMesh): the mesh's
/// positions and normals with the shape fully applied, in the mesh's layout (one per vertex;
/// vertices the shape does not move hold the mesh's own values), placed by the same node
/// transforms. Drawn as morph::blend_shapes(mesh, shapes, weights) draws full targets.
struct AssimpShape {
    std::string name;                 ///< as the file names it ("" when it names none)
    float weight = 0.0f;              ///< the weight assimp reports (see loaders/README.md: not always the file's)
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;   ///< empty when the mesh has none
};

struct AssimpResult {
    Mesh mesh;
    std::vector<AssimpShape> shapes;     ///< in the order the file gives them (first appearance)
    std::string importer;                ///< assimp's name for the importer that read the file
    std::size_t mesh_count = 0;          ///< assimp meshes drawn, once per node that draws them
    std::size_t skipped_primitives = 0;  ///< point and line primitives not drawn
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// The caps of the reader process for a file of `file_bytes` (core::Limits says how the defaults
/// are chosen, and why).
struct AssimpCaps {
    std::uint64_t memory_bytes = 0;    ///< its address space (RLIMIT_AS)
    std::uint64_t cpu_seconds = 0;     ///< its CPU time (RLIMIT_CPU)
    std::uint64_t wall_seconds = 0;    ///< how long mmm waits for it: four times cpu_seconds
    bool memory_from_process = false;  ///< memory_bytes is this process's own RLIMIT_AS (mmm --max-memory)
};
[[nodiscard]] AssimpCaps assimp_caps(std::uint64_t file_bytes, const core::Limits& limits);

/// Reads a mesh file with assimp, in the reader process. Uses from `options`: limits
/// (max_file_bytes, checked before the file is read, for every file assimp opens; max_materials;
/// the caps of assimp_caps), asset_root (every file assimp opens and every texture must lie in
/// it), load_materials. Errors have no line or column: `FILE: error: ... [code]`
/// (format-unavailable without the reader, malformed-statement with assimp's own message or when
/// assimp crashed, too-large over a limit or a cap). Any error leaves the mesh empty. A shape
/// whose positions or normals are not finite is an error; a weight that is not finite is taken
/// as 0 with an `ignored-value` warning.
[[nodiscard]] AssimpResult read_assimp(const std::filesystem::path& path, const ObjOptions& options = {});

/// read_obj, or read_assimp for an extension of the module (its mesh and diagnostics): the
/// reader of every mesh file that is not MD2 or glTF.
[[nodiscard]] ObjResult read_mesh_file(const std::filesystem::path& path, const ObjOptions& options = {});

}  // namespace mmm::loaders

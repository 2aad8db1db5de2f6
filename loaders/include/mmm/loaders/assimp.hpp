#pragma once
// The mesh formats mmm does not parse itself (3DS, Collada, FBX, LWO, DirectX .X, ASE, DXF,
// X3D, PLY, STL, ...), read by assimp in the optional mmm_assimp module, which is opened with
// dlopen the first time such a file is read (loaders/README.md, "Other formats through assimp").
//
// The file is parsed by assimp's code, not mmm's: what it makes of a file is assimp's reading
// (mmm's reference is its own readers). What mmm does with the result is deterministic: the
// node hierarchy is flattened in node order with every transform in double rounded once, the
// vertex layout is the importer's own (no vertex is merged by value), and the module's output is
// bounded before it is built.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "mmm/core/diagnostics.hpp"
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders {

/// True for the extensions (any letter case) read through the module: those of assimp 5.2's
/// importers, without the formats mmm reads itself (.obj, .md2, .md3, .mdl, .gltf, .glb) and without the
/// names too generic to mean a mesh (.xml, .raw).
[[nodiscard]] bool is_assimp_extension(const std::filesystem::path& path);

/// The module's extensions, lower case with the dot, in byte order (for messages and docs).
[[nodiscard]] const std::vector<std::string>& assimp_extensions();

struct AssimpResult {
    Mesh mesh;
    std::string importer;                ///< assimp's name for the importer that read the file
    std::size_t mesh_count = 0;          ///< assimp meshes drawn, once per node that draws them
    std::size_t skipped_primitives = 0;  ///< point and line primitives not drawn
    std::vector<core::Diagnostic> diagnostics;
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// Reads a mesh file through the module. Uses from `options`: limits (max_file_bytes, checked
/// before the file is read, for every file assimp opens; max_materials), asset_root (every file
/// assimp opens and every texture must lie in it), load_materials. Errors have no line or
/// column: `FILE: error: ... [code]` (format-unavailable without the module, malformed-statement
/// with assimp's own message, too-large over a limit). Any error leaves the mesh empty.
[[nodiscard]] AssimpResult read_assimp(const std::filesystem::path& path, const ObjOptions& options = {});

/// read_obj, or read_assimp for an extension of the module (its mesh and diagnostics): the
/// reader of every mesh file that is not MD2 or glTF.
[[nodiscard]] ObjResult read_mesh_file(const std::filesystem::path& path, const ObjOptions& options = {});

}  // namespace mmm::loaders

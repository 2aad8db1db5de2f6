#pragma once
// Where a drawn triangle, segment or point and its vertices were written in a scene's model files, for following a
// pixel back to its file (`mmm trace`, Python's mmm.trace). The files are read again with their
// places kept (loaders::ObjOptions::record_sources, the MD2 vertex layout, the glTF primitives'
// accessors), so an ordinary load never pays for them. Nothing prints.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mmm/core/diagnostics.hpp"
#include "mmm/scene/spec.hpp"

namespace mmm::scene {

/// One place in a model file.
struct SourcePlace {
    std::string file;
    std::uint32_t line = 0;  ///< an OBJ statement's line (1-based); 0 in MD2 and glTF files
    /// What is there: an OBJ statement ("f", "v 12": the 12th v, as faces count them), an MD2
    /// element ("triangle 17", "frame 3 (run4)", "vertex 40, texcoord 12"), or a glTF element by
    /// its JSON path ("nodes[2] (Arm), meshes[0].primitives[1], triangle 5: indices accessor 3,
    /// elements 15 to 17").
    std::string what;
};

/// The primitive (an index into the drawn mesh's triangles, line segments or points: at most one
/// of the three) and the vertices (indices into its vertex arrays) to look up.
struct SourceQuery {
    std::optional<std::uint32_t> triangle;
    std::vector<std::uint32_t> vertices;
    std::optional<std::uint32_t> line;   ///< a segment (DrawMesh::line_indices / 2)
    std::optional<std::uint32_t> point;  ///< a point (DrawMesh::point_indices)
};

struct Sources {
    /// The primitive's places: for a morph, one per mesh file it is morphed between (the frame's
    /// keys, in order); an MD2 triangle and the frames it is morphed between.
    std::vector<SourcePlace> primitive;
    std::vector<std::vector<SourcePlace>> vertices;  ///< per vertex asked for, likewise per file
    std::vector<core::Diagnostic> diagnostics;       ///< a file that could not be read again
    bool ok() const { return !core::has_errors(diagnostics); }
};

/// The places of `query` in the files of the frame `spec` draws (choose_frame, or the MD2 frame
/// pair, or the glTF file). Indices beyond the mesh give no places.
[[nodiscard]] Sources find_sources(const SceneSpec& spec, const SourceQuery& query);

}  // namespace mmm::scene

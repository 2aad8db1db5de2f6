#pragma once
// The checks every MD3 fuzz input goes through (fuzz_md3 and the corpus replay): decode from
// memory, then verify the reader's promises (mmm/loaders/md3.hpp) with the MD2 checks' mesh
// invariants (one layout in every frame, indices in range, finite positions, unit normals).
#include <string_view>

#include "fuzz_md2_check.hpp"
#include "mmm/loaders/md3.hpp"

namespace mmm::loaders::fuzz {

inline void check_md3(std::string_view bytes) {
    const Md3Result r = parse_md3(bytes, "fuzz.md3");
    if (!check_keyframe_result(r)) return;
    const Md3Model& m = r.model;
    require_md2(!m.frames.empty() && !m.surfaces.empty(), "a model without frames or surfaces decoded as ok");
    require_md2(m.shaders.size() == m.surfaces.size() && m.surface_triangles.size() == m.surfaces.size(),
                "per-surface lists of different lengths");
    std::size_t triangles = 0;
    for (const std::size_t t : m.surface_triangles) triangles += t;
    for (const Md2Frame& f : m.frames) {
        check_md2_mesh(f.mesh, m.frames.front().mesh);
        require_md2(f.mesh.triangle_count() == triangles, "surface triangles do not add up to the mesh's");
    }
    check_animations_tile(m.animations, m.frames.size());
}

}  // namespace mmm::loaders::fuzz

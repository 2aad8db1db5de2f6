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
    if (!r.ok()) {
        require_md2(r.diagnostics.size() == 1, "more than one error");
        require_md2(!r.diagnostics[0].message.empty(), "an error without a message");
        require_md2(r.model.frames.empty(), "frames returned with an error");
        return;
    }
    require_md2(r.diagnostics.empty(), "a diagnostic on success");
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
    std::size_t next = 0;
    for (const Md2Animation& a : m.animations) {
        require_md2(a.first_frame == next && a.frame_count > 0, "animations do not tile the frames in order");
        next += a.frame_count;
    }
    require_md2(next == m.frames.size(), "animations do not cover every frame");
}

}  // namespace mmm::loaders::fuzz

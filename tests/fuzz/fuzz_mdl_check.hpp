#pragma once
// The checks every MDL fuzz input goes through (fuzz_mdl and the corpus replay): decode from
// memory, then verify the reader's promises (mmm/loaders/mdl.hpp) with the MD2 checks' mesh
// invariants (one layout in every pose, indices in range, finite positions, unit normals), the
// frame list tiling the poses, the seam bookkeeping and the skins' sizes.
#include <string_view>

#include "fuzz_md2_check.hpp"
#include "mmm/loaders/mdl.hpp"

namespace mmm::loaders::fuzz {

inline void check_mdl(std::string_view bytes) {
    const MdlResult r = parse_mdl(bytes, "fuzz.mdl");
    if (!check_keyframe_result(r)) return;
    const MdlModel& m = r.model;
    require_md2(!m.frames.empty() && !m.skins.empty(), "a model without poses or skins decoded as ok");
    require_md2(m.pose_bounds.size() == m.frames.size(), "a box per pose");
    const std::size_t vertices = m.frames.front().mesh.vertex_count();
    require_md2(m.vertex_mdl.size() == vertices && m.vertex_back.size() == vertices, "seam lists of the wrong length");
    for (std::size_t u = 0; u < vertices; ++u) require_md2(m.vertex_mdl[u] < m.mdl_vertex_count, "a vertex past numverts");
    for (const Md2Frame& f : m.frames) check_md2_mesh(f.mesh, m.frames.front().mesh);
    std::size_t next = 0;
    for (const MdlFrameEntry& e : m.frame_entries) {
        require_md2(e.first_pose == next && e.pose_count > 0, "frame entries do not tile the poses in order");
        require_md2(e.group ? e.intervals.size() == e.pose_count : e.pose_count == 1 && e.intervals.empty(),
                    "a frame entry's intervals do not match its poses");
        next += e.pose_count;
    }
    require_md2(next == m.frames.size(), "frame entries do not cover every pose");
    const std::size_t texels = std::size_t(m.skin_width) * std::size_t(m.skin_height);
    for (const MdlSkin& s : m.skins) {
        require_md2(!s.pictures.empty(), "a skin without pictures");
        for (const auto& picture : s.pictures) require_md2(picture.size() == texels, "a skin picture of the wrong size");
    }
    check_animations_tile(m.animations, m.frames.size());
}

}  // namespace mmm::loaders::fuzz

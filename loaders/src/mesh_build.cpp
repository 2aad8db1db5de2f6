// Unified vertex arrays and normal generation.
#include "mesh_build.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace mmm::loaders::detail {

void MeshBuilder::reserve(const StatementCounts& counts) {
    raw.positions_raw.reserve(counts.v);
    raw.texcoords_raw.reserve(counts.vt);
    raw.normals_raw.reserve(counts.vn);
    key_by_texcoord_ = counts.vt > counts.v;
    if (key_by_texcoord_) texcoord_heads_.reserve(counts.vt);
    else heads_.reserve(counts.v);
    // At least one vertex per position, usually a little more (seams): a guess, not a bound.
    const std::size_t vertices = std::max({counts.v, counts.vt, counts.vn});
    keys_.reserve(vertices);
    next_.reserve(vertices);
}

void MeshBuilder::build(Mesh& out, bool generate) const {
    const std::size_t n = keys_.size();
    bool any_vt = false, any_vn = false, any_missing_vn = false;
    for (const UnifiedKey& k : keys_) {
        any_vt |= k.vt >= 0;
        any_vn |= k.vn >= 0;
        any_missing_vn |= k.vn < 0;
    }
    out.positions.resize(n);
    for (std::size_t u = 0; u < n; ++u) out.positions[u] = raw.positions_raw[static_cast<std::size_t>(keys_[u].v)];
    if (any_vt) {
        out.texcoords.resize(n);
        for (std::size_t u = 0; u < n; ++u)
            out.texcoords[u] = keys_[u].vt < 0 ? glm::vec2(0.0f) : raw.texcoords_raw[static_cast<std::size_t>(keys_[u].vt)];
    }
    if (!raw.colors_raw.empty()) {
        out.colors.resize(n);
        for (std::size_t u = 0; u < n; ++u)
            out.colors[u] = glm::vec4(raw.colors_raw[static_cast<std::size_t>(keys_[u].v)], 1.0f);
    }
    if (any_vn || (generate && any_missing_vn && n > 0)) {
        out.normals.assign(n, glm::vec3(0.0f));
        for (std::size_t u = 0; u < n; ++u)
            if (keys_[u].vn >= 0) out.normals[u] = raw.normals_raw[static_cast<std::size_t>(keys_[u].vn)];
        if (generate && any_missing_vn) {
            generate_normals(out, out.normals);
            out.normals_generated = true;
        }
    }
}

// Area-weighted vertex normals (the cross product of two triangle edges has length twice the
// triangle's area, so summing unnormalised face normals weights each face by its area). A
// corner's normal is the sum over all triangles that share its position *and* smoothing group,
// whatever their texcoords, so UV seams stay smooth; `s off` faces have a group of their own,
// hence flat. Summed in double, in triangle order: the same bits everywhere. A vertex whose sum
// is zero (only degenerate triangles) gets (0,0,1).
void MeshBuilder::generate_normals(const Mesh& out, std::vector<glm::vec3>& normals) const {
    const std::size_t n = keys_.size();
    constexpr std::uint32_t k_none = std::numeric_limits<std::uint32_t>::max();
    // One accumulator slot per (position, smoothing group) among the corners that lack vn.
    std::vector<std::uint32_t> slot(n, k_none);
    std::uint32_t slot_count = 0;
    const bool one_group = std::all_of(keys_.begin(), keys_.end(), [](const UnifiedKey& k) { return k.vn >= 0 || k.smooth == 0; });
    if (one_group) {  // the usual file without `s`: the slot is simply the position (same sums)
        for (std::size_t u = 0; u < n; ++u)
            if (keys_[u].vn < 0) slot[u] = static_cast<std::uint32_t>(keys_[u].v);
        slot_count = static_cast<std::uint32_t>(raw.positions_raw.size());
    }
    if (!one_group) {  // with `s` groups: a slot per distinct (position, group), numbered in vertex order
        std::unordered_map<std::uint64_t, std::uint32_t> slot_of;
        for (std::size_t u = 0; u < n; ++u) {
            const UnifiedKey& k = keys_[u];
            if (k.vn >= 0) continue;
            const std::uint64_t position_and_group = (std::uint64_t(std::uint32_t(k.v)) << 32) | k.smooth;
            slot[u] = slot_of.try_emplace(position_and_group, slot_count).first->second;
            if (slot[u] == slot_count) ++slot_count;
        }
    }
    std::vector<double> sum(std::size_t{3} * slot_count, 0.0);
    for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3) {
        const std::uint32_t corner[3] = {out.indices[t], out.indices[t + 1], out.indices[t + 2]};
        const glm::vec3& a = out.positions[corner[0]];
        const glm::vec3& b = out.positions[corner[1]];
        const glm::vec3& c = out.positions[corner[2]];
        const double e1x = double(b.x) - a.x, e1y = double(b.y) - a.y, e1z = double(b.z) - a.z;
        const double e2x = double(c.x) - a.x, e2y = double(c.y) - a.y, e2z = double(c.z) - a.z;
        const double nx = e1y * e2z - e1z * e2y;
        const double ny = e1z * e2x - e1x * e2z;
        const double nz = e1x * e2y - e1y * e2x;
        for (std::uint32_t u : corner) {
            if (slot[u] == k_none) continue;
            double* s = &sum[std::size_t{3} * slot[u]];
            s[0] += nx;
            s[1] += ny;
            s[2] += nz;
        }
    }
    for (std::size_t u = 0; u < n; ++u) {
        if (slot[u] == k_none) continue;
        const double* s = &sum[std::size_t{3} * slot[u]];
        const double length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);  // sqrt is exact-rounded IEEE
        normals[u] = length > 0 ? glm::vec3(float(s[0] / length), float(s[1] / length), float(s[2] / length))
                                : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

}  // namespace mmm::loaders::detail

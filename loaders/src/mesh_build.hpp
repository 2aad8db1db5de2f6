#pragma once
// Internal: the raw OBJ lists and the unified-vertex table built from face corners.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "mmm/loaders/obj.hpp"

namespace mmm::loaders::detail {

/// The v / vt / vn lists as read (0-based). colors_raw is empty or parallel to positions_raw.
struct RawMesh {
    std::vector<glm::vec3> positions_raw;
    std::vector<glm::vec2> texcoords_raw;
    std::vector<glm::vec3> normals_raw;
    std::vector<glm::vec3> colors_raw;
};

/// What makes a unified vertex distinct. vt / vn are -1 when absent; `smooth` separates corners
/// whose normals will be generated (0 for corners that have vn).
struct UnifiedKey {
    std::int32_t v, vt, vn;
    std::uint64_t smooth;
};

class MeshBuilder {
public:
    RawMesh raw;

    /// The unified vertex of `key`, created (numbered next) on first sight.
    std::uint32_t unify(UnifiedKey key) {
        if (key.vn >= 0) key.smooth = 0;
        const auto v = static_cast<std::size_t>(key.v);
        if (v >= head_.size()) head_.resize(raw.positions_raw.size(), -1);
        for (std::int32_t u = head_[v]; u >= 0; u = next_[static_cast<std::size_t>(u)]) {
            const UnifiedKey& k = keys_[static_cast<std::size_t>(u)];
            if (k.vt == key.vt && k.vn == key.vn && k.smooth == key.smooth) return static_cast<std::uint32_t>(u);
        }
        const auto u = static_cast<std::int32_t>(keys_.size());
        keys_.push_back(key);
        next_.push_back(head_[v]);
        head_[v] = u;
        return static_cast<std::uint32_t>(u);
    }

    /// Fills the unified arrays of `out` (whose indices are complete). Corners without vn get
    /// generated normals when `generate`, else (0,0,0) if other corners have normals.
    void build(Mesh& out, bool generate) const;

private:
    void generate_normals(const Mesh& out, std::vector<glm::vec3>& normals) const;

    std::vector<UnifiedKey> keys_;
    std::vector<std::int32_t> head_;  // per position: newest unified vertex using it, or -1
    std::vector<std::int32_t> next_;  // per unified vertex: the previous one with its position
};

}  // namespace mmm::loaders::detail

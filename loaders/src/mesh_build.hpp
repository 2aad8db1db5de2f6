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
/// whose normals will be generated (0 for corners that have vn). 16 bytes, compared as a whole.
struct UnifiedKey {
    std::int32_t v, vt, vn;
    std::uint32_t smooth;
};

/// Counts of the statements in a file, from a quick pre-scan, used only to reserve memory
/// (never trusted: the arrays still grow if the guess is short).
struct StatementCounts {
    std::size_t v = 0, vt = 0, vn = 0, f = 0;
};

class MeshBuilder {
public:
    RawMesh raw;

    void reserve(const StatementCounts& counts);

    /// The unified vertex of `key`, created (numbered next) on first sight.
    ///
    /// Each `v` (or each `vt`, in files with more texcoords than positions, where a texcoord is
    /// usually used by one vertex only) owns an 8-byte head entry naming its first vertex, whose
    /// key is then compared: in a file written in order that vertex was made a few faces ago, so
    /// both loads hit the cache. The other vertices of that entry (UV or normal seams, typically
    /// 1-8) hang off it in a short list of chain nodes, allocated only for them. The numbering
    /// does not depend on which attribute keys the table.
    std::uint32_t unify(UnifiedKey key) {
        if (key.vn >= 0) key.smooth = 0;
        Head& head = head_of(key);
        if (head.first_plus_1 != 0) {
            const std::uint32_t first = head.first_plus_1 - 1;
            if (same(keys_[first], key)) return first;
            for (std::uint32_t c = head.chain_plus_1; c != 0; c = chain_[c - 1].next_plus_1)
                if (same(keys_[chain_[c - 1].vertex], key)) return chain_[c - 1].vertex;
            const std::uint32_t u = add_vertex(key);
            chain_.push_back(ChainNode{u, head.chain_plus_1});  // insert after the head
            head.chain_plus_1 = static_cast<std::uint32_t>(chain_.size());
            return u;
        }
        const std::uint32_t u = add_vertex(key);
        head.first_plus_1 = u + 1;
        return u;
    }

    /// Fills the unified arrays of `out` (whose indices are complete). Corners without vn get
    /// generated normals when `generate`, else (0,0,0) if other corners have normals.
    void build(Mesh& out, bool generate) const;

private:
    struct Head {
        std::uint32_t first_plus_1;  // the entry's first unified vertex + 1, or 0
        std::uint32_t chain_plus_1;  // its first chain node + 1, or 0
    };
    struct ChainNode {
        std::uint32_t vertex;
        std::uint32_t next_plus_1;
    };
    static bool same(const UnifiedKey& a, const UnifiedKey& b) {
        return a.v == b.v && a.vt == b.vt && a.vn == b.vn && a.smooth == b.smooth;
    }
    Head& head_of(const UnifiedKey& key) {
        if (key_by_texcoord_ && key.vt >= 0) {
            const auto t = static_cast<std::size_t>(key.vt);
            if (t >= texcoord_heads_.size()) texcoord_heads_.resize(raw.texcoords_raw.size(), Head{0, 0});
            return texcoord_heads_[t];
        }
        const auto v = static_cast<std::size_t>(key.v);
        if (v >= heads_.size()) heads_.resize(raw.positions_raw.size(), Head{0, 0});
        return heads_[v];
    }
    std::uint32_t add_vertex(const UnifiedKey& key) {
        const auto u = static_cast<std::uint32_t>(keys_.size());
        keys_.push_back(key);
        any_vt_ |= key.vt >= 0;
        any_vn_ |= key.vn >= 0;
        any_missing_vn_ |= key.vn < 0;
        several_groups_ |= key.vn < 0 && key.smooth != 0;
        return u;
    }
    void generate_normals(const Mesh& out, std::vector<glm::vec3>& normals) const;
    std::vector<std::uint32_t> normal_slots(std::uint32_t& slot_count) const;

    std::vector<UnifiedKey> keys_;      // per unified vertex
    bool key_by_texcoord_ = false;
    std::vector<Head> heads_;           // per position
    std::vector<Head> texcoord_heads_;  // per texcoord, when key_by_texcoord_
    std::vector<ChainNode> chain_;      // the vertices after an entry's first
    bool any_vt_ = false, any_vn_ = false, any_missing_vn_ = false;
    bool several_groups_ = false;       // a corner without vn has a smoothing key other than 0
};

}  // namespace mmm::loaders::detail

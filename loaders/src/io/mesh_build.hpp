#pragma once
// Internal: the raw OBJ lists and the unified-vertex table built from face corners.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "io/scratch_arena.hpp"
#include "io/text_check.hpp"
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders::detail {

/// The v / vt / vn lists as read (0-based). colors_raw is empty or parallel to positions_raw.
/// Scratch: they live in the parse's arena (scratch_arena.hpp).
struct RawMesh {
    explicit RawMesh(ScratchArena* arena)
        : positions_raw(ArenaAllocator<glm::vec3>(arena)), texcoords_raw(ArenaAllocator<glm::vec2>(arena)),
          normals_raw(ArenaAllocator<glm::vec3>(arena)), colors_raw(ArenaAllocator<glm::vec3>(arena)) {}
    ScratchVector<glm::vec3> positions_raw;
    ScratchVector<glm::vec2> texcoords_raw;
    ScratchVector<glm::vec3> normals_raw;
    ScratchVector<glm::vec3> colors_raw;
};

/// What makes a unified vertex distinct. vt / vn are -1 when absent; `smooth` separates corners
/// whose normals will be generated (0 for corners that have vn). 16 bytes, compared as a whole.
struct UnifiedKey {
    std::int32_t v, vt, vn;
    std::uint32_t smooth;
};


class MeshBuilder {
    // First, so that it is destroyed after every vector that lives in it. Mutable: the const
    // normal generation takes its sums from it too.
    mutable ScratchArena arena_;

public:
    MeshBuilder()
        : raw(&arena_), keys_(ArenaAllocator<UnifiedKey>(&arena_)), heads_(ArenaAllocator<Head>(&arena_)),
          texcoord_heads_(ArenaAllocator<Head>(&arena_)), next_(ArenaAllocator<std::int32_t>(&arena_)) {}
    MeshBuilder(const MeshBuilder&) = delete;
    MeshBuilder& operator=(const MeshBuilder&) = delete;

    RawMesh raw;

    void reserve(const StatementCounts& counts);

    /// The unified vertex of `key`, created (numbered next) on first sight.
    ///
    /// Each `v` (or each `vt`, in files with more texcoords than positions, where a texcoord is
    /// usually used by one vertex only) owns a 16-byte head entry holding the rest of its first
    /// vertex's key inline (the index that selects the entry is not repeated), so the common case
    /// costs one memory access even when faces visit the table in random order (texture atlases).
    /// The other vertices of that entry hang off it in a short list (UV or normal seams,
    /// typically 1-8). The numbering does not depend on which attribute keys the table.
    [[gnu::always_inline]] std::uint32_t unify(UnifiedKey key) {
        if (key.vn >= 0) key.smooth = 0;
        std::int32_t other = 0;
        Head& head = head_of(key, other);
        if (head.first_plus_1 != 0) {
            if (head.other == other && head.vn == key.vn && head.smooth == key.smooth) return head.first_plus_1 - 1;
            const std::uint32_t first = head.first_plus_1 - 1;
            for (std::int32_t u = next_[first]; u >= 0; u = next_[static_cast<std::size_t>(u)])
                if (same(keys_[static_cast<std::size_t>(u)], key)) return static_cast<std::uint32_t>(u);
            const std::uint32_t u = add_vertex(key);
            next_.push_back(next_[first]);  // insert after the head
            next_[first] = static_cast<std::int32_t>(u);
            return u;
        }
        const std::uint32_t u = add_vertex(key);
        next_.push_back(-1);
        head = Head{other, key.vn, key.smooth, u + 1};
        return u;
    }

    /// Starts loading the table entry unify() will read for this corner, so that the cache miss
    /// (the entries are visited in random order in texture atlases) overlaps parsing the rest
    /// of the face. Only a hint: no effect on any result.
    void prefetch(std::int32_t v, std::int32_t vt) const {
        const ScratchVector<Head>& table = key_by_texcoord_ && vt >= 0 ? texcoord_heads_ : heads_;
        const auto i = static_cast<std::size_t>(key_by_texcoord_ && vt >= 0 ? vt : v);
        if (i < table.size()) __builtin_prefetch(table.data() + i);
    }

    std::size_t arena_bytes() const { return arena_.size(); }

    /// The key of each unified vertex, in vertex order.
    const ScratchVector<UnifiedKey>& keys() const { return keys_; }

    /// Fills the unified arrays of `out` (whose indices are complete). Corners without vn get
    /// generated normals when `generate`, else (0,0,0) if other corners have normals. Called
    /// once, last: it releases the lookup table and each raw list as soon as the output no
    /// longer needs it, so the peak holds the raw lists or their output, rarely both; keys()
    /// stays. With `threads` > 1, a big mesh's positions are gathered on a second thread while
    /// this one gathers the other arrays (each array is written by one thread, in vertex order:
    /// the same bytes). `beside`, when given, runs after the positions, on the same thread: work
    /// of the caller's that touches none of the arrays build writes.
    void build(Mesh& out, bool generate, int threads = 1, const std::function<void()>& beside = {});

private:
    struct Head {
        std::int32_t other;          // of the first vertex: v when the table is keyed by vt, else vt
        std::int32_t vn;             // of the first vertex
        std::uint32_t smooth;        // of the first vertex
        std::uint32_t first_plus_1;  // the entry's first unified vertex + 1, or 0
    };
    static bool same(const UnifiedKey& a, const UnifiedKey& b) {
        return a.v == b.v && a.vt == b.vt && a.vn == b.vn && a.smooth == b.smooth;
    }
    /// The entry of `key`, and in `other` the index of the key the entry does not imply.
    Head& head_of(const UnifiedKey& key, std::int32_t& other) {
        if (key_by_texcoord_ && key.vt >= 0) {
            const auto t = static_cast<std::size_t>(key.vt);
            if (t >= texcoord_heads_.size()) texcoord_heads_.resize(raw.texcoords_raw.size());  // zeroed: empty
            other = key.v;
            return texcoord_heads_[t];
        }
        const auto v = static_cast<std::size_t>(key.v);
        if (v >= heads_.size()) heads_.resize(raw.positions_raw.size());  // zeroed: empty
        other = key.vt;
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
    /// build's texcoords, colors and normals (not generated ones), each raw list released after.
    void gather_the_rest(Mesh& out, bool generate);
    /// Below this many vertices a second thread costs more than it saves.
    static constexpr std::size_t k_min_vertices_for_two_threads = std::size_t{1} << 16;
    void generate_normals(const Mesh& out, std::size_t position_count, std::vector<glm::vec3>& normals) const;
    ScratchVector<std::uint32_t> normal_slots(std::size_t position_count, std::uint32_t& slot_count) const;
    template <class T>
    ScratchVector<T> scratch(std::size_t n, T value) const {
        return ScratchVector<T>(n, value, ArenaAllocator<T>(&arena_));
    }

    ScratchVector<UnifiedKey> keys_;      // per unified vertex
    bool key_by_texcoord_ = false;
    ScratchVector<Head> heads_;           // per position
    ScratchVector<Head> texcoord_heads_;  // per texcoord, when key_by_texcoord_
    ScratchVector<std::int32_t> next_;    // per unified vertex: the next one of its entry, or -1
    bool any_vt_ = false, any_vn_ = false, any_missing_vn_ = false;
    bool several_groups_ = false;       // a corner without vn has a smoothing key other than 0
};

/// The one material of a model painted by a skin (MD2, MD3): the skin's colours as painted
/// (ambient 0, diffuse 1, lit), or no material for no skin.
std::vector<Material> skin_material(const std::string& skin);

}  // namespace mmm::loaders::detail

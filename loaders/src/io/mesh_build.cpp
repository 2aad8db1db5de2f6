// Unified vertex arrays and normal generation.
#include "io/mesh_build.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <system_error>
#include <thread>

namespace mmm::loaders::detail {

void MeshBuilder::reserve(const StatementCounts& counts) {
    // At least one vertex per position, usually a little more (seams): a guess, not a bound.
    const std::size_t vertices = std::max({counts.v, counts.vt, counts.vn});
    key_by_texcoord_ = counts.vt > counts.v;
    // The arena holds what is reserved below, plus the normal sums when the file has no normals.
    const std::size_t table_bytes = counts.v * sizeof(glm::vec3) + counts.vt * sizeof(glm::vec2) +
                                    counts.vn * sizeof(glm::vec3) +
                                    (key_by_texcoord_ ? counts.vt : counts.v) * sizeof(Head) +
                                    vertices * (sizeof(UnifiedKey) + sizeof(std::int32_t)) +
                                    (counts.vn == 0 ? 3 * sizeof(double) * counts.v : 0) + 4096;
    arena_.map(table_bytes);
    raw.positions_raw.reserve(counts.v);
    raw.texcoords_raw.reserve(counts.vt);
    raw.normals_raw.reserve(counts.vn);
    if (key_by_texcoord_) texcoord_heads_.reserve(counts.vt);
    else heads_.reserve(counts.v);
    keys_.reserve(vertices);
    next_.reserve(vertices);
}

namespace {

/// `out` = make(0), make(1), ... make(n - 1), written once (resize would zero-fill first and
/// touch every page twice).
template <class T, class Make>
void fill(std::vector<T>& out, std::size_t n, Make make) {
    out.clear();
    reserve_in_huge_pages(out, n);
    for (std::size_t u = 0; u < n; ++u) out.push_back(make(u));
}

constexpr std::uint32_t k_no_slot = std::numeric_limits<std::uint32_t>::max();

/// Adds each triangle's unnormalised normal (twice its area times the unit normal) to the slots
/// of its corners, in triangle order, in double.
template <class SlotOf>
void accumulate_face_normals(const Mesh& out, SlotOf slot_of, ScratchVector<double>& sum) {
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
            const std::uint32_t slot = slot_of(u);
            if (slot == k_no_slot) continue;
            double* s = &sum[std::size_t{3} * slot];
            s[0] += nx;
            s[1] += ny;
            s[2] += nz;
        }
    }
}

/// Normalises each accumulator in place, once per slot however many vertices share it: the
/// three doubles become the unit normal's floats (held exactly as doubles). A zero sum (only
/// degenerate triangles) gives (0,0,1).
void normalise_sums(ScratchVector<double>& sum) {
    for (std::size_t i = 0; i + 2 < sum.size(); i += 3) {
        double* s = &sum[i];
        const double length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);  // sqrt is exact-rounded IEEE
        const glm::vec3 unit = length > 0 ? glm::vec3(float(s[0] / length), float(s[1] / length), float(s[2] / length))
                                          : glm::vec3(0.0f, 0.0f, 1.0f);
        s[0] = unit.x, s[1] = unit.y, s[2] = unit.z;
    }
}

/// Each vertex with a slot gets its slot's unit normal.
template <class SlotOf>
void gather_normals(std::size_t n, SlotOf slot_of, const ScratchVector<double>& unit, std::vector<glm::vec3>& normals) {
    for (std::size_t u = 0; u < n; ++u) {
        const std::uint32_t slot = slot_of(static_cast<std::uint32_t>(u));
        if (slot == k_no_slot) continue;
        const double* s = &unit[std::size_t{3} * slot];
        normals[u] = glm::vec3(float(s[0]), float(s[1]), float(s[2]));
    }
}

}  // namespace

void MeshBuilder::build(Mesh& out, bool generate, int threads, const std::function<void()>& beside) {
    const std::size_t n = keys_.size();
    const std::size_t position_count = raw.positions_raw.size();
    const auto at = [](std::int32_t i) { return static_cast<std::size_t>(i); };
    // The lookup table is done: its pages go before the first output array takes new ones.
    release(heads_);
    release(texcoord_heads_);
    release(next_);
    // Each raw list goes as soon as its output array is written, before the next one is filled.
    const auto gather_positions = [&] {
        fill(out.positions, n, [&](std::size_t u) { return raw.positions_raw[at(keys_[u].v)]; });
        release(raw.positions_raw);
        if (beside) beside();
    };
    std::thread helper;
    std::exception_ptr helper_failure;
    if (threads > 1 && n >= k_min_vertices_for_two_threads) {
        try {
            helper = std::thread([&] {
                try {
                    gather_positions();
                } catch (...) {
                    helper_failure = std::current_exception();
                }
            });
        } catch (const std::system_error&) {  // no thread: this one does it
        }
    }
    if (!helper.joinable()) gather_positions();
    try {
        gather_the_rest(out, generate);
    } catch (...) {
        if (helper.joinable()) helper.join();
        throw;
    }
    if (helper.joinable()) helper.join();
    if (helper_failure) std::rethrow_exception(helper_failure);
    if (generate && any_missing_vn_ && !out.normals.empty()) {  // reads out.positions
        generate_normals(out, position_count, out.normals);
        out.normals_generated = true;
    }
}

void MeshBuilder::gather_the_rest(Mesh& out, bool generate) {
    const std::size_t n = keys_.size();
    const auto at = [](std::int32_t i) { return static_cast<std::size_t>(i); };
    if (any_vt_) {
        fill(out.texcoords, n, [&](std::size_t u) {
            return keys_[u].vt < 0 ? glm::vec2(0.0f) : raw.texcoords_raw[at(keys_[u].vt)];
        });
    }
    release(raw.texcoords_raw);
    if (!raw.colors_raw.empty())
        fill(out.colors, n, [&](std::size_t u) { return glm::vec4(raw.colors_raw[at(keys_[u].v)], 1.0f); });
    release(raw.colors_raw);
    if (any_vn_ || (generate && any_missing_vn_ && n > 0)) {
        fill(out.normals, n, [&](std::size_t u) {
            return keys_[u].vn < 0 ? glm::vec3(0.0f) : raw.normals_raw[at(keys_[u].vn)];
        });
    }
    release(raw.normals_raw);
}

// Area-weighted vertex normals (the cross product of two triangle edges has length twice the
// triangle's area, so summing unnormalised face normals weights each face by its area). A
// corner's normal is the sum over all triangles that share its position *and* smoothing group,
// whatever their texcoords, so UV seams stay smooth; `s off` faces have a group of their own,
// hence flat. Summed in double, in triangle order: the same bits everywhere, whatever number
// each (position, group) accumulator gets. A vertex whose sum is zero gets (0,0,1).
void MeshBuilder::generate_normals(const Mesh& out, std::size_t position_count, std::vector<glm::vec3>& normals) const {
    const std::size_t n = keys_.size();
    if (!several_groups_) {  // the usual file without `s`: the slot is simply the position
        const auto slot_of = [&](std::uint32_t u) {
            return keys_[u].vn >= 0 ? k_no_slot : static_cast<std::uint32_t>(keys_[u].v);
        };
        ScratchVector<double> sum = scratch(std::size_t{3} * position_count, 0.0);
        accumulate_face_normals(out, slot_of, sum);
        normalise_sums(sum);
        return gather_normals(n, slot_of, sum, normals);
    }
    std::uint32_t slot_count = 0;
    const ScratchVector<std::uint32_t> slots = normal_slots(position_count, slot_count);
    const auto slot_of = [&](std::uint32_t u) { return slots[u]; };
    ScratchVector<double> sum = scratch(std::size_t{3} * slot_count, 0.0);
    accumulate_face_normals(out, slot_of, sum);
    normalise_sums(sum);
    gather_normals(n, slot_of, sum, normals);
}

// With `s` groups: one accumulator per distinct (position, smoothing key) among the corners
// without vn, found through a list per position (as the unified-vertex table does), numbered in
// vertex order.
ScratchVector<std::uint32_t> MeshBuilder::normal_slots(std::size_t position_count, std::uint32_t& slot_count) const {
    struct SlotNode {
        std::uint32_t smooth, next_plus_1;  // node i is slot i
    };
    ScratchVector<std::uint32_t> slots = scratch(keys_.size(), k_no_slot);
    ScratchVector<std::uint32_t> first_plus_1 = scratch(position_count, std::uint32_t{0});
    std::vector<SlotNode> nodes;
    for (std::size_t u = 0; u < keys_.size(); ++u) {
        const UnifiedKey& k = keys_[u];
        if (k.vn >= 0) continue;
        std::uint32_t& head = first_plus_1[static_cast<std::size_t>(k.v)];
        std::uint32_t c = head;
        while (c != 0 && nodes[c - 1].smooth != k.smooth) c = nodes[c - 1].next_plus_1;
        if (c == 0) {
            nodes.push_back(SlotNode{k.smooth, head});
            c = head = static_cast<std::uint32_t>(nodes.size());
        }
        slots[u] = c - 1;
    }
    slot_count = static_cast<std::uint32_t>(nodes.size());
    return slots;
}

std::vector<Material> skin_material(const std::string& skin) {
    if (skin.empty()) return {};
    Material m;
    m.name = "skin";
    m.ambient = glm::vec3(0.0f);
    m.diffuse = glm::vec3(1.0f);  // the skin's colours as painted
    m.illum = 1;
    m.map_Kd.path = skin;
    return {m};
}

}  // namespace mmm::loaders::detail

// glTF meshes: primitives of every mode (triangles, strips, fans, lines, loops, strips of lines,
// points) with their attributes and morph targets, checked and decoded.
#include <cmath>

#include "gltf/gltf_internal.hpp"

namespace mmm::loaders::gltf_detail {

namespace {

template <class Vec>
std::vector<Vec> as_vectors(const std::vector<float>& flat, int components) {
    std::vector<Vec> out(flat.size() / static_cast<std::size_t>(components), Vec(0.0f));
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int c = 0; c < components && c < Vec::length(); ++c)
            out[i][c] = flat[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)];
    return out;
}

int find_attribute(const std::map<std::string, int>& attributes, const char* key) {
    const auto it = attributes.find(key);
    return it == attributes.end() ? -1 : it->second;
}

/// One attribute: decoded, and as long as the primitive's POSITION (`count`, 0 = it sets it).
template <class Vec>
bool read_attribute(Reader& r, const std::map<std::string, int>& attributes, const char* key, const std::string& owner,
                    std::initializer_list<int> types, std::uint64_t count, std::vector<Vec>& out) {
    const int index = find_attribute(attributes, key);
    if (index == -1) return true;
    std::vector<float> flat;
    int components = 0;
    const std::string where = owner + "." + key;
    if (count != 0 && r.count_of(index) != 0 && r.count_of(index) != count) {  // before decoding it
        r.error(where + ": accessors[" + std::to_string(index) + "] has " + std::to_string(r.count_of(index)) +
                    " elements, POSITION has " + std::to_string(count),
                core::DiagCode::mesh_mismatch);
        return false;
    }
    if (!r.read_floats(index, where, types, flat, components)) return false;
    out = as_vectors<Vec>(flat, components);
    if constexpr (Vec::length() == 4)
        if (components == 3)
            for (Vec& v : out) v.w = 1.0f;  // an RGB COLOR_0 is opaque
    return true;
}

bool read_targets(Reader& r, const tinygltf::Primitive& p, const std::string& owner, std::uint64_t count,
                  GltfPrimitive& out) {
    for (std::size_t k = 0; k < p.targets.size(); ++k) {
        const std::string name = owner + ".targets[" + std::to_string(k) + "]";
        GltfMorphTarget target;
        if (!read_attribute(r, p.targets[k], "POSITION", name, {TINYGLTF_TYPE_VEC3}, count, target.position_deltas) ||
            !read_attribute(r, p.targets[k], "NORMAL", name, {TINYGLTF_TYPE_VEC3}, count, target.normal_deltas))
            return false;
        for (const auto& [key, index] : p.targets[k])
            if (key != "POSITION" && key != "NORMAL") r.warning(name + "." + key + ": ignored (only POSITION and NORMAL deltas are read)");
        out.targets.push_back(std::move(target));
    }
    return true;
}

/// The primitive's vertex sequence: its indices, or 0, 1, 2, ... without them.
bool read_vertex_sequence(Reader& r, const tinygltf::Primitive& p, const std::string& owner, std::size_t vertices,
                          std::vector<std::uint32_t>& out) {
    if (p.indices != -1) return r.read_indices(p.indices, owner + ".indices", vertices, out);
    out.resize(vertices);
    for (std::size_t i = 0; i < vertices; ++i) out[i] = static_cast<std::uint32_t>(i);
    return true;
}

/// Strips and fans as triangle lists with the glTF specification's corner order (3.7.2.1,
/// "Topology"), which keeps every triangle's winding that of the first:
///   strip: triangle i = (v_i, v_{i+1+i%2}, v_{i+2-i%2});   fan: triangle i = (v_{i+1}, v_{i+2}, v_0).
std::vector<std::uint32_t> triangle_list(const std::vector<std::uint32_t>& v, int mode) {
    std::vector<std::uint32_t> out;
    out.reserve(3 * (v.size() - 2));
    for (std::size_t i = 0; i + 2 < v.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
        else out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
    }
    return out;
}

bool read_primitive_indices(Reader& r, const tinygltf::Primitive& p, int mode, const std::string& owner,
                            std::size_t vertices, Mesh& mesh) {
    std::vector<std::uint32_t> sequence;
    if (!read_vertex_sequence(r, p, owner, vertices, sequence)) return false;
    const std::string what = p.indices == -1 ? owner + ": " + std::to_string(sequence.size()) + " vertices without indices"
                                             : owner + ".indices: " + std::to_string(sequence.size()) + " indices";
    if (is_line_or_point_mode(mode)) return read_lines_or_points(r, std::move(sequence), mode, what, mesh);
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (sequence.size() % 3 != 0) {
            r.error(what + " is not a whole number of triangles", core::DiagCode::face_too_few_vertices);
            return false;
        }
        mesh.indices = std::move(sequence);
        return true;
    }
    if (sequence.size() < 3) {
        r.error(what + " make no triangle (a strip or fan needs at least 3)", core::DiagCode::face_too_few_vertices);
        return false;
    }
    mesh.indices = triangle_list(sequence, mode);
    return true;
}

/// One set of 4 influences per vertex added after those already read: out.joints and
/// out.weights hold `influences` per vertex, so each vertex's entries are widened by 4.
bool append_influences(Reader& r, const std::string& where, const std::vector<glm::vec4>& joints,
                       const std::vector<glm::vec4>& weights, GltfPrimitive& out) {
    const std::size_t before = out.influences, after = before + 4;
    std::vector<std::uint16_t> j(joints.size() * after);
    std::vector<float> w(joints.size() * after);
    for (std::size_t v = 0; v < joints.size(); ++v) {
        for (std::size_t k = 0; k < before; ++k) {
            j[v * after + k] = out.joints[v * before + k];
            w[v * after + k] = out.weights[v * before + k];
        }
        for (int k = 0; k < 4; ++k) {
            const float index = joints[v][k];
            if (!(index >= 0.0f && index <= 65535.0f && index == static_cast<float>(static_cast<int>(index)))) {
                r.error(where + "[" + std::to_string(v) + "]: joint " + std::to_string(index) + " is not an index");
                return false;
            }
            j[v * after + before + std::size_t(k)] = static_cast<std::uint16_t>(index);
            w[v * after + before + std::size_t(k)] = weights[v][k];
        }
    }
    out.joints = std::move(j);
    out.weights = std::move(w);
    out.influences = static_cast<std::uint32_t>(after);
    return true;
}

/// JOINTS_n and WEIGHTS_n, n = 0, 1, ... while JOINTS_n is there: VEC4 each, as many as the
/// vertices, joints unsigned byte or short (so below 65536), weights float or normalized.
bool read_skinning(Reader& r, const tinygltf::Primitive& p, const std::string& owner, std::uint64_t count,
                   GltfPrimitive& out) {
    for (int set = 0;; ++set) {
        const std::string joints_key = "JOINTS_" + std::to_string(set), weights_key = "WEIGHTS_" + std::to_string(set);
        const int joints = find_attribute(p.attributes, joints_key.c_str());
        const int weights = find_attribute(p.attributes, weights_key.c_str());
        if (joints == -1 && weights == -1) return true;
        if (joints == -1 || weights == -1) {
            r.error(owner + ".attributes: " + (joints == -1 ? weights_key + " without " + joints_key : joints_key + " without " + weights_key),
                    core::DiagCode::mesh_mismatch);
            return false;
        }
        std::vector<glm::vec4> j, w;
        if (!read_attribute(r, p.attributes, joints_key.c_str(), owner + ".attributes", {TINYGLTF_TYPE_VEC4}, count, j) ||
            !read_attribute(r, p.attributes, weights_key.c_str(), owner + ".attributes", {TINYGLTF_TYPE_VEC4}, count, w))
            return false;
        const std::string where = owner + ".attributes." + joints_key;
        if (!append_influences(r, where, j, w, out)) return false;
    }
}

constexpr auto k_vec3 = {TINYGLTF_TYPE_VEC3};

/// False after an error; `keep` is false when the primitive is skipped (with a warning).
bool read_primitive(Reader& r, const tinygltf::Primitive& p, const std::string& owner, GltfPrimitive& out, bool& keep) {
    keep = false;
    const int mode = p.mode == -1 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
        r.warning(owner + ": mode " + std::to_string(mode) + " skipped (glTF's modes are 0 to 6)");
        return true;
    }
    const int position = find_attribute(p.attributes, "POSITION");
    if (position == -1) {
        r.warning(owner + ": no POSITION; skipped");
        return true;
    }
    if (p.material != -1 && (p.material < 0 || static_cast<std::size_t>(p.material) >= r.model.materials.size())) {
        r.error(owner + ": materials[" + std::to_string(p.material) + "] does not exist (" +
                std::to_string(r.model.materials.size()) + " materials)");
        return false;
    }
    Mesh& mesh = out.mesh;
    if (!read_attribute(r, p.attributes, "POSITION", owner + ".attributes", k_vec3, 0, mesh.positions)) return false;
    const std::uint64_t count = mesh.positions.size();
    if (count > 0xffffffffu) {
        r.error(owner + ": more than 2^32 - 1 vertices", core::DiagCode::too_large);
        return false;
    }
    const std::string attrs = owner + ".attributes";
    if (!read_attribute(r, p.attributes, "NORMAL", attrs, k_vec3, count, mesh.normals) ||
        !read_attribute(r, p.attributes, "TEXCOORD_0", attrs, {TINYGLTF_TYPE_VEC2}, count, mesh.texcoords) ||
        !read_attribute(r, p.attributes, "TEXCOORD_1", attrs, {TINYGLTF_TYPE_VEC2}, count, out.texcoords1) ||
        !read_attribute(r, p.attributes, "COLOR_0", attrs, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, count, mesh.colors) ||
        !read_primitive_indices(r, p, mode, owner, count, mesh) || !read_targets(r, p, owner, count, out) ||
        !read_skinning(r, p, owner, count, out))
        return false;
    out.material = p.material;
    out.position_accessor = position;
    out.indices_accessor = p.indices;
    out.mode = mode;
    mesh.triangle_material.assign(mesh.triangle_count(), out.material);
    mesh.line_material.assign(mesh.line_count(), out.material);
    mesh.point_material.assign(mesh.point_count(), out.material);
    mesh.position_count = count;
    mesh.normal_count = mesh.normals.size();
    mesh.texcoord_count = mesh.texcoords.size();
    keep = true;
    return true;
}

/// extras.targetNames, when it is an array of as many strings as there are targets.
std::vector<std::string> target_names(Reader& r, const tinygltf::Mesh& m, const std::string& owner, std::size_t targets) {
    if (!m.extras.IsObject() || !m.extras.Has("targetNames")) return {};
    const tinygltf::Value& names = m.extras.Get("targetNames");
    std::vector<std::string> out;
    for (std::size_t i = 0; names.IsArray() && i < names.ArrayLen(); ++i)
        if (names.Get(static_cast<int>(i)).IsString()) out.push_back(names.Get(static_cast<int>(i)).Get<std::string>());
    if (out.size() != targets || !names.IsArray() || names.ArrayLen() != targets) {
        r.warning(owner + ".extras.targetNames: not " + std::to_string(targets) + " strings; ignored", core::DiagCode::ignored_value);
        return {};
    }
    return out;
}

bool read_mesh(Reader& r, const tinygltf::Mesh& m, const std::string& owner, GltfMesh& out) {
    out.name = m.name;
    std::size_t targets = 0;
    for (std::size_t i = 0; i < m.primitives.size(); ++i) {
        const std::string name = owner + ".primitives[" + std::to_string(i) + "]";
        if (i > 0 && m.primitives[i].targets.size() != targets) {
            r.error(name + ": " + std::to_string(m.primitives[i].targets.size()) + " morph targets, primitives[0] has " +
                        std::to_string(targets),
                    core::DiagCode::mesh_mismatch);
            return false;
        }
        targets = m.primitives[i].targets.size();
        GltfPrimitive primitive;
        bool keep = false;
        if (!read_primitive(r, m.primitives[i], name, primitive, keep)) return false;
        primitive.file_index = static_cast<std::uint32_t>(i);
        if (keep) out.primitives.push_back(std::move(primitive));
    }
    if (!m.weights.empty() && m.weights.size() != targets) {
        r.error(owner + ".weights: " + std::to_string(m.weights.size()) + " weights for " + std::to_string(targets) +
                    " morph targets",
                core::DiagCode::mesh_mismatch);
        return false;
    }
    out.weights.assign(targets, 0.0f);
    for (std::size_t k = 0; k < m.weights.size(); ++k) {
        out.weights[k] = static_cast<float>(m.weights[k]);
        if (!std::isfinite(out.weights[k])) {
            r.error(owner + ".weights[" + std::to_string(k) + "]: not a finite float", core::DiagCode::non_finite_number);
            return false;
        }
    }
    out.target_names = target_names(r, m, owner, targets);
    return true;
}

}  // namespace

void convert_meshes(Reader& r, GltfModel& out) {
    for (std::size_t i = 0; i < r.model.meshes.size(); ++i) {
        GltfMesh mesh;
        if (!read_mesh(r, r.model.meshes[i], "meshes[" + std::to_string(i) + "]", mesh)) return;
        out.meshes.push_back(std::move(mesh));
    }
}

}  // namespace mmm::loaders::gltf_detail

// Evaluating a glTF model at one moment: animation sampling, node transforms, morphing.
//
// Sampling (glTF 2.0 §3.11 and its Appendix C). For a time t between keys t_k ≤ t < t_{k+1},
// with td = t_{k+1} − t_k and u = (t − t_k) / td:
//   STEP         v_k
//   LINEAR       (1 − u)·v_k + u·v_{k+1}                      (translation, scale, weights)
//   LINEAR       slerp(q_k, q_{k+1}, u) for rotations: with d = q_k·q_{k+1} (q_{k+1} negated
//                when d < 0, the shorter arc), θ = acos(d):
//                  sin((1 − u)θ)/sin θ · q_k + sin(uθ)/sin θ · q_{k+1}
//                and (1 − u)·q_k + u·q_{k+1}, normalised, when sin θ < 1e-6 (nearly equal keys)
//   CUBICSPLINE  (2u³ − 3u² + 1)·v_k + td·(u³ − 2u² + u)·b_k + (−2u³ + 3u²)·v_{k+1} + td·(u³ − u²)·a_{k+1}
//                with a = in-tangent, v = value, b = out-tangent of each key (output holds a, v, b
//                per key); rotations are normalised after.
// Before the first key the first value holds, after the last key the last value.
//
// Determinism: the arithmetic is done in double and rounded to float once per component, in a
// fixed order. The only transcendental functions are acos and sin in slerp (the glTF spec asks
// for slerp, and no exact formulation without them exists); they are glibc's double versions,
// the same on every machine running the same glibc. A time equal to a key's gives u = 0 and
// returns the key's value exactly in every mode (sin(θ)/sin θ = 1, sin 0 = 0).
#include <array>
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include "mmm/loaders/gltf.hpp"

namespace mmm::loaders {

namespace {

/// Which key interval t falls in: k and u, or u = 0 with k the first / last key outside.
struct KeySpan {
    std::size_t k = 0, next = 0;
    double u = 0.0, td = 0.0;
};

KeySpan find_span(const std::vector<float>& times, float t) {
    KeySpan s;
    if (times.empty() || !(t > times.front())) return s;
    if (t >= times.back()) {
        s.k = s.next = times.size() - 1;
        return s;
    }
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    s.next = static_cast<std::size_t>(it - times.begin());
    s.k = s.next - 1;
    s.td = double(times[s.next]) - double(times[s.k]);
    s.u = (double(t) - double(times[s.k])) / s.td;
    return s;
}

/// Element `part` (0 in-tangent, 1 value, 2 out-tangent for CUBICSPLINE) of key k, component c.
double element(const GltfSampler& s, std::size_t k, std::size_t part, std::size_t c) {
    const std::size_t per_key = s.interpolation == GltfInterpolation::cubic_spline ? 3 : 1;
    const std::size_t base = s.interpolation == GltfInterpolation::cubic_spline ? k * per_key + part : k;
    return double(s.values[base * s.components + c]);
}

std::vector<double> value_of_key(const GltfSampler& s, std::size_t k) {
    std::vector<double> out(s.components);
    for (std::size_t c = 0; c < s.components; ++c) out[c] = element(s, k, 1, c);
    return out;
}

std::vector<double> cubic(const GltfSampler& s, const KeySpan& span) {
    const double u = span.u, u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = span.td * (u3 - 2 * u2 + u);
    const double h01 = -2 * u3 + 3 * u2, h11 = span.td * (u3 - u2);
    std::vector<double> out(s.components);
    for (std::size_t c = 0; c < s.components; ++c)
        out[c] = h00 * element(s, span.k, 1, c) + h10 * element(s, span.k, 2, c) + h01 * element(s, span.next, 1, c) +
                 h11 * element(s, span.next, 0, c);
    return out;
}

void normalise(std::vector<double>& q) {
    double n = 0.0;
    for (const double v : q) n += v * v;
    n = std::sqrt(n);
    if (n > 0.0)
        for (double& v : q) v /= n;
}

std::vector<double> slerp(std::vector<double> a, std::vector<double> b, double u) {
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (d < 0.0) {
        for (double& v : b) v = -v;
        d = -d;
    }
    const double theta = std::acos(std::min(d, 1.0)), sin_theta = std::sin(theta);
    std::vector<double> out(4);
    if (sin_theta < 1e-6) {
        for (int c = 0; c < 4; ++c) out[c] = (1.0 - u) * a[c] + u * b[c];
        normalise(out);
        return out;
    }
    const double wa = std::sin((1.0 - u) * theta) / sin_theta, wb = std::sin(u * theta) / sin_theta;
    for (int c = 0; c < 4; ++c) out[c] = wa * a[c] + wb * b[c];
    return out;
}

std::vector<double> sample(const GltfSampler& s, float t, bool rotation) {
    const KeySpan span = find_span(s.times, t);
    if (span.u == 0.0 || s.interpolation == GltfInterpolation::step) return value_of_key(s, span.k);
    if (s.interpolation == GltfInterpolation::cubic_spline) {
        std::vector<double> out = cubic(s, span);
        if (rotation) normalise(out);
        return out;
    }
    const std::vector<double> a = value_of_key(s, span.k), b = value_of_key(s, span.next);
    if (rotation) return slerp(a, b, span.u);
    std::vector<double> out(s.components);
    for (std::size_t c = 0; c < s.components; ++c) out[c] = (1.0 - span.u) * a[c] + span.u * b[c];
    return out;
}

glm::vec3 normalised(glm::vec3 v) {
    const float length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return length > 0.0f ? v / length : v;
}

}  // namespace

GltfPose rest_pose(const GltfModel& model) {
    GltfPose pose;
    pose.transforms.reserve(model.nodes.size());
    pose.weights.resize(model.nodes.size());
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const GltfNode& n = model.nodes[i];
        pose.transforms.push_back(n.transform);
        if (n.mesh >= 0) pose.weights[i] = n.weights.empty() ? model.meshes[static_cast<std::size_t>(n.mesh)].weights : n.weights;
    }
    return pose;
}

void sample_animation(const GltfModel& model, const GltfAnimation& animation, float t, GltfPose& pose) {
    (void)model;
    for (const GltfChannel& c : animation.channels) {
        const GltfSampler& s = animation.samplers[static_cast<std::size_t>(c.sampler)];
        const std::vector<double> v = sample(s, t, c.path == GltfTargetPath::rotation);
        GltfTransform& tr = pose.transforms[static_cast<std::size_t>(c.node)];
        switch (c.path) {
            case GltfTargetPath::translation: tr.translation = {float(v[0]), float(v[1]), float(v[2])}; break;
            case GltfTargetPath::scale: tr.scale = {float(v[0]), float(v[1]), float(v[2])}; break;
            case GltfTargetPath::rotation: tr.rotation = glm::quat(float(v[3]), float(v[0]), float(v[1]), float(v[2])); break;
            case GltfTargetPath::weights: {
                std::vector<float>& w = pose.weights[static_cast<std::size_t>(c.node)];
                w.resize(v.size());
                for (std::size_t k = 0; k < v.size(); ++k) w[k] = float(v[k]);
                break;
            }
        }
    }
}

glm::mat4 local_matrix(const GltfTransform& t) {
    if (t.has_matrix) return t.matrix;
    glm::mat4 m = glm::mat4_cast(t.rotation);  // R, then its columns scaled (R·S), then T
    m[0] *= t.scale.x;
    m[1] *= t.scale.y;
    m[2] *= t.scale.z;
    m[3] = glm::vec4(t.translation, 1.0f);
    return m;
}

std::vector<glm::mat4> world_matrices(const GltfModel& model, const GltfPose& pose) {
    std::vector<glm::mat4> world(model.nodes.size(), glm::mat4(1.0f));
    std::vector<std::int32_t> stack;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
        if (model.nodes[i].parent == -1) stack.push_back(static_cast<std::int32_t>(i));
    while (!stack.empty()) {
        const auto n = static_cast<std::size_t>(stack.back());
        stack.pop_back();
        const glm::mat4 local = local_matrix(pose.transforms[n]);
        const std::int32_t parent = model.nodes[n].parent;
        world[n] = parent == -1 ? local : world[static_cast<std::size_t>(parent)] * local;
        for (const std::int32_t c : model.nodes[n].children) stack.push_back(c);
    }
    return world;
}

std::vector<GltfDrawItem> draw_list(const GltfModel& model, const GltfPose& pose, std::int32_t scene) {
    std::vector<GltfDrawItem> out;
    if (scene < 0 || static_cast<std::size_t>(scene) >= model.scenes.size()) return out;
    const std::vector<glm::mat4> world = world_matrices(model, pose);
    const auto& roots = model.scenes[static_cast<std::size_t>(scene)].nodes;
    std::vector<std::int32_t> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
        const auto n = static_cast<std::size_t>(stack.back());
        stack.pop_back();
        const GltfNode& node = model.nodes[n];
        if (node.mesh >= 0) out.push_back({static_cast<std::int32_t>(n), node.mesh, world[n], pose.weights[n], node.skin});
        stack.insert(stack.end(), node.children.rbegin(), node.children.rend());
    }
    return out;
}

Mesh morph_primitive(const GltfPrimitive& primitive, std::span<const float> weights) {
    Mesh out = primitive.mesh;
    bool normals_moved = false;
    for (std::size_t k = 0; k < primitive.targets.size() && k < weights.size(); ++k) {
        const float w = weights[k];
        if (w == 0.0f) continue;  // keeps the base bits exactly (−0 + 0 would not)
        const GltfMorphTarget& t = primitive.targets[k];
        for (std::size_t i = 0; i < t.position_deltas.size(); ++i) out.positions[i] += w * t.position_deltas[i];
        if (!out.normals.empty() && !t.normal_deltas.empty()) {
            for (std::size_t i = 0; i < t.normal_deltas.size(); ++i) out.normals[i] += w * t.normal_deltas[i];
            normals_moved = true;
        }
    }
    if (normals_moved)
        for (glm::vec3& n : out.normals) n = normalised(n);
    return out;
}

Mesh transform_mesh(const Mesh& mesh, const glm::mat4& world) {
    Mesh out = mesh;
    for (glm::vec3& p : out.positions) p = glm::vec3(world * glm::vec4(p, 1.0f));
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
    for (glm::vec3& n : out.normals) n = normalised(normal_matrix * n);
    return out;
}

std::vector<glm::mat4> joint_matrices(const GltfSkin& skin, const std::vector<glm::mat4>& world) {
    std::vector<glm::mat4> out;
    out.reserve(skin.joints.size());
    for (std::size_t k = 0; k < skin.joints.size(); ++k)
        out.push_back(world[static_cast<std::size_t>(skin.joints[k])] * skin.inverse_bind[k]);
    return out;
}

namespace {

using DMat4 = std::array<std::array<double, 4>, 4>;  // [column][row], as glm

/// Σₖ wₖ·Jₖ over one vertex's influences, in double, in order.
DMat4 blended_matrix(const GltfPrimitive& p, std::size_t v, std::span<const glm::mat4> joints) {
    DMat4 m{};
    for (std::size_t k = 0; k < p.influences; ++k) {
        const double w = p.weights[v * p.influences + k];
        if (w == 0.0) continue;  // an unused slot's joint index means nothing
        const glm::mat4& j = joints[p.joints[v * p.influences + k]];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[std::size_t(c)][std::size_t(r)] += w * static_cast<double>(j[c][r]);
    }
    return m;
}

glm::vec3 place(const DMat4& m, glm::vec3 p) {
    glm::vec3 out;
    for (int r = 0; r < 3; ++r)
        out[r] = static_cast<float>(m[0][std::size_t(r)] * p.x + m[1][std::size_t(r)] * p.y + m[2][std::size_t(r)] * p.z +
                                    m[3][std::size_t(r)]);
    return out;
}

/// The normal by the inverse transpose of m's linear part: its cofactor matrix (the inverse
/// transpose times the determinant) times the determinant's sign, renormalised in double.
glm::vec3 place_normal(const DMat4& m, glm::vec3 n) {
    const auto a = [&](int row, int col) { return m[std::size_t(col)][std::size_t(row)]; };
    double cof[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            cof[i][j] = a(i1, j1) * a(i2, j2) - a(i1, j2) * a(i2, j1);
        }
    const double det = a(0, 0) * cof[0][0] + a(0, 1) * cof[0][1] + a(0, 2) * cof[0][2];
    const double sign = det < 0.0 ? -1.0 : 1.0;
    double out[3];
    for (int i = 0; i < 3; ++i) out[i] = sign * (cof[i][0] * n.x + cof[i][1] * n.y + cof[i][2] * n.z);
    const double length = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
    if (length == 0.0) return n;  // a collapsed vertex keeps its normal
    return glm::vec3(static_cast<float>(out[0] / length), static_cast<float>(out[1] / length),
                     static_cast<float>(out[2] / length));
}

}  // namespace

Mesh skin_mesh(const Mesh& mesh, const GltfPrimitive& primitive, std::span<const glm::mat4> joints) {
    Mesh out = mesh;
    if (primitive.influences == 0) return out;
    for (std::size_t v = 0; v < out.positions.size(); ++v) {
        const DMat4 m = blended_matrix(primitive, v, joints);
        out.positions[v] = place(m, out.positions[v]);
        if (v < out.normals.size()) out.normals[v] = place_normal(m, out.normals[v]);
    }
    return out;
}

}  // namespace mmm::loaders

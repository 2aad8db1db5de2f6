#pragma once
// The checks every glTF fuzz input goes through, shared by the libFuzzer target and the corpus
// replay test: parse (text or GLB, no folder, so no external file is read), then verify the
// model's invariants and evaluate it: the rest pose, every animation at its start, middle and
// end, the world matrices and draw list of every scene, and every primitive morphed and placed.
// A violated invariant aborts (libFuzzer then saves the input).
#include <string_view>

#include "fuzz_check.hpp"
#include "mmm/loaders/gltf.hpp"

namespace mmm::loaders::fuzz {

inline void check_primitive(const GltfPrimitive& p, std::size_t targets) {
    const Mesh& m = p.mesh;
    const std::size_t n = m.positions.size();
    require(n > 0, "a primitive without vertices");
    require(m.normals.empty() || m.normals.size() == n, "normals length");
    require(m.texcoords.empty() || m.texcoords.size() == n, "texcoords length");
    require(m.colors.empty() || m.colors.size() == n, "colors length");
    require(m.indices.size() % 3 == 0, "indices not triangles");
    require(m.triangle_material.size() == m.triangle_count(), "triangle_material length");
    for (const std::uint32_t i : m.indices) require(i < n, "index out of range");
    require(p.targets.size() == targets, "target count");
    for (const GltfMorphTarget& t : p.targets) {
        require(t.position_deltas.empty() || t.position_deltas.size() == n, "position deltas length");
        require(t.normal_deltas.empty() || t.normal_deltas.size() == n, "normal deltas length");
    }
}

inline void check_model(const GltfModel& model) {
    for (const GltfMesh& mesh : model.meshes)
        for (const GltfPrimitive& p : mesh.primitives) check_primitive(p, mesh.target_count());
    for (const GltfNode& node : model.nodes) {
        require(node.mesh < static_cast<std::int32_t>(model.meshes.size()), "node mesh");
        require(node.parent < static_cast<std::int32_t>(model.nodes.size()), "node parent");
        require(node.skin < static_cast<std::int32_t>(model.skins.size()), "node skin");
        if (node.skin < 0 || node.mesh < 0) continue;
        const std::size_t joints = model.skins[static_cast<std::size_t>(node.skin)].joints.size();
        for (const GltfPrimitive& p : model.meshes[static_cast<std::size_t>(node.mesh)].primitives)
            for (const std::uint16_t j : p.joints) require(j < joints, "joint index within its skin");
    }
    for (const GltfSkin& skin : model.skins) {
        require(skin.inverse_bind.size() == skin.joints.size(), "one inverse bind matrix per joint");
        for (const std::int32_t j : skin.joints) require(j >= 0 && static_cast<std::size_t>(j) < model.nodes.size(), "joint node");
    }
    for (const GltfAnimation& a : model.animations)
        for (const GltfChannel& c : a.channels) {
            require(c.sampler >= 0 && static_cast<std::size_t>(c.sampler) < a.samplers.size(), "channel sampler");
            require(c.node >= 0 && static_cast<std::size_t>(c.node) < model.nodes.size(), "channel node");
        }
}

inline void evaluate(const GltfModel& model, const GltfPose& pose) {
    const std::vector<glm::mat4> world = world_matrices(model, pose);
    for (std::size_t s = 0; s < model.scenes.size(); ++s)
        for (const GltfDrawItem& item : draw_list(model, pose, static_cast<std::int32_t>(s))) {
            const GltfMesh& mesh = model.meshes[static_cast<std::size_t>(item.mesh)];
            require(item.weights.size() == mesh.target_count(), "pose weights length");
            for (const GltfPrimitive& p : mesh.primitives) {
                const Mesh morphed = morph_primitive(p, item.weights);
                const Mesh placed = item.skin >= 0
                                        ? skin_mesh(morphed, p, joint_matrices(model.skins[static_cast<std::size_t>(item.skin)], world))
                                        : transform_mesh(morphed, item.world);
                require(placed.positions.size() == p.mesh.positions.size(), "morphed length");
            }
        }
}

inline void check_gltf(std::string_view bytes) {
    GltfOptions options;
    options.max_unbacked_floats = std::uint64_t{1} << 20;  // keeps one input's memory small
    const GltfResult r = parse_gltf(bytes, "fuzz.gltf", {}, options);
    check_diagnostics(r.diagnostics);
    if (!r.ok()) {
        require(r.model.meshes.empty() && r.model.nodes.empty() && r.model.animations.empty(), "a failed parse returned a model");
        return;
    }
    check_model(r.model);
    GltfPose pose = rest_pose(r.model);
    evaluate(r.model, pose);
    for (const GltfAnimation& a : r.model.animations)
        for (const float t : {a.start, 0.5f * (a.start + a.end), a.end, a.end + 1.0f}) {
            sample_animation(r.model, a, t, pose);
            evaluate(r.model, pose);
        }
}

}  // namespace mmm::loaders::fuzz

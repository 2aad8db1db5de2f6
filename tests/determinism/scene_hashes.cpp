// Morph, draw, hash. Every step is a library call: nothing here may change a bit on its own.
#include "scene_hashes.hpp"

#include <utility>

#include "fnv1a.hpp"

namespace mmm::determinism {

morph::Frame morphed_frame(const SceneDump& dump, float t, float weight_scale, int threads) {
    morph::MorphOptions options;
    options.morph_texcoords = dump.morph_texcoords;
    options.renormalize_normals = dump.renormalize_normals;
    options.threads = threads;
    switch (dump.kind) {
    case MorphKind::lerp:
        return morph::morph(dump.a, dump.b, t, options);
    case MorphKind::blend_shapes: {
        std::vector<float> weights = dump.weights;
        for (float& w : weights) w *= weight_scale;
        return morph::blend_shapes(dump.a, dump.targets, weights, options);
    }
    case MorphKind::none:
        break;
    }
    return dump.a;
}

std::uint64_t hash_frame(const morph::Frame& frame) {
    Fnv1a64 h;
    determinism::add_frame(h, frame);
    return h.value();
}

std::uint64_t hash_morph_sweep(const SceneDump& dump, int threads) {
    Fnv1a64 h;
    if (dump.kind == MorphKind::blend_shapes) {
        for (int k = 0; k <= 6; ++k) h.u64(hash_frame(morphed_frame(dump, dump.t, static_cast<float>(k) / 4.0f, threads)));
    } else {
        for (int k = -2; k <= 10; ++k) h.u64(hash_frame(morphed_frame(dump, static_cast<float>(k) / 8.0f, 1.0f, threads)));
    }
    return h.value();
}

Hashes compute_hashes(const SceneDump& dump, int threads, raster::Framebuffer* picture) {
    const morph::Frame frame = morphed_frame(dump, dump.t, 1.0f, threads);
    raster::DrawMesh mesh;
    mesh.positions = frame.positions;
    mesh.normals = frame.normals;
    mesh.texcoords = frame.texcoords;
    mesh.colors = frame.colors;
    mesh.indices = frame.indices;
    mesh.triangle_material = dump.triangle_material;
    mesh.texcoords1 = dump.texcoords1;
    mesh.line_indices = dump.line_indices;
    mesh.line_material = dump.line_material;
    mesh.point_indices = dump.point_indices;
    mesh.point_material = dump.point_material;
    mesh.order = dump.order;
    raster::DrawOptions options;
    options.threads = threads;
    raster::Framebuffer target;
    (void)raster::render(mesh, dump.scene, options, target);

    Hashes hashes;
    Fnv1a64 rgba8;
    rgba8.bytes(target.to_rgba8());
    hashes.rgba8 = rgba8.value();
    Fnv1a64 color;
    color.vec4s(target.color);
    hashes.color = color.value();
    Fnv1a64 depth;
    depth.floats(target.depth);
    hashes.depth = depth.value();
    hashes.morph = hash_frame(frame);
    hashes.morph_sweep = hash_morph_sweep(dump, threads);
    if (picture) *picture = std::move(target);
    return hashes;
}

}  // namespace mmm::determinism

#pragma once
// The checks every scene-file fuzz input goes through, shared by the libFuzzer target
// (fuzz_scene.cpp) and the corpus replay (scene_corpus_replay_test.cpp): parse_scene_json must
// return (never throw or crash), every diagnostic must be well formed, and a scene it accepts
// must hold only values in the ranges SCENE.md promises. A violated invariant aborts.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <variant>

#include "mmm/scene/scene.hpp"

namespace mmm::scene::fuzz {

inline void require(bool condition, const char* what) {
    if (condition) return;
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
    std::abort();
}

inline bool finite(glm::vec4 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }
inline bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

inline void check_accepted(const SceneSpec& s) {
    require(s.width >= 1 && s.height >= 1 && s.width <= 16384 && s.height <= 16384, "size range");
    require(std::int64_t{s.width} * s.height <= k_max_pixels, "pixel count");
    require(s.threads >= 0 && s.threads <= 1024, "threads range");
    require(std::isfinite(source_t(s.source)), "t not finite");
    require(!s.blend || (*s.blend >= 0.0f && *s.blend <= 1.0f), "blend range");
    require(s.camera.fovy_degrees >= 0.001f && s.camera.fovy_degrees <= 179.0f, "fovy range");
    require(!s.camera.z_near || *s.camera.z_near > 0.0f, "near not positive");
    require(!(s.camera.z_near && s.camera.z_far) || *s.camera.z_near < *s.camera.z_far, "far not beyond near");
    require(finite(s.camera.up) && finite(s.camera.frame_from), "camera vector not finite");
    require(finite(s.global_ambient) && finite(s.background), "colour not finite");
    for (const raster::Light& l : s.lights) {
        require(finite(l.position) && finite(l.ambient) && finite(l.diffuse) && finite(l.specular), "light not finite");
        require(l.spot_cutoff_degrees == 180.0f || (l.spot_cutoff_degrees >= 0.0f && l.spot_cutoff_degrees <= 90.0f),
                "spot cutoff range");
    }
    if (const BlendShapes* b = std::get_if<BlendShapes>(&s.source)) {
        // Without targets the shapes are the base file's own, counted when it is read; weights
        // come by order or by name, not both.
        require(b->targets.empty() ? b->weights.empty() || b->named_weights.empty() : b->targets.size() == b->weights.size(),
                "one weight per blend target");
        require(b->targets.empty() || b->named_weights.empty(), "named weights with targets");
        for (float w : b->weights) require(std::isfinite(w), "blend weight not finite");
        for (const auto& named : b->named_weights) require(std::isfinite(named.second), "blend weight not finite");
    }
    if (const Md2Keyframes* m = std::get_if<Md2Keyframes>(&s.source)) {
        require(!m->path.empty(), "md2 without a file");
        require(m->source_fps > 0.0 && m->display_fps > 0.0, "md2 rate not positive");
    }
    if (const GltfScene* g = std::get_if<GltfScene>(&s.source)) {
        require(!g->path.empty(), "gltf without a file");
        require(g->display_fps > 0.0 && g->frame >= 0, "gltf rate or frame out of range");
        require(!g->time || (std::isfinite(*g->time) && *g->time >= 0.0), "gltf time out of range");
        for (float w : g->weights) require(std::isfinite(w), "gltf weight not finite");
        require(std::isfinite(gltf_seconds(*g)), "gltf moment not finite");
    }
    if (const Keyframes* k = std::get_if<Keyframes>(&s.source)) {
        require(k->meshes.size() >= 2, "fewer than 2 keyframes");
        require(k->source_fps > 0.0 && k->display_fps > 0.0, "keyframe rate not positive");
        const morph::KeySample sample = keyframe_sample(*k);
        require(sample.t >= 0.0f && sample.t < 1.0f, "keyframe t outside [0, 1)");
        require(sample.key < k->meshes.size() && sample.next < k->meshes.size(), "keyframe index out of range");
        const FrameChoice c = choose_frame(s);
        require(c.keys.size() == 2 && c.keys[0] == k->meshes[sample.key] && c.keys[1] == k->meshes[sample.next],
                "keyframe choice not the sampled keys");
    }
}

inline void check_scene(std::string_view text) {
    const SceneSpecResult r = parse_scene_json(text, "fuzz.json", "/fuzz");
    for (const core::Diagnostic& d : r.diagnostics) {
        require(d.where.line >= 0 && d.where.column >= 0, "negative location");
        require(d.where.file == "fuzz.json", "diagnostic names another file");
        require(core::code_name(d.code) != "unknown", "code without a name");
        require(!d.message.empty(), "empty message");
    }
    if (r.ok()) check_accepted(r.spec);
}

}  // namespace mmm::scene::fuzz

#pragma once
// The checks every MD2 and PCX fuzz input goes through (fuzz_md2, fuzz_pcx and the corpus
// replay): decode, then verify the readers' promises (mmm/loaders/md2.hpp, imageio/src/pcx.hpp);
// and what the MD3 and MDL checks share with them (a keyframe mesh, the result's form, the
// animations). A violated invariant aborts, so libFuzzer saves the input.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <glm/geometric.hpp>

#include "mmm/loaders/md2.hpp"
#include "pcx.hpp"

namespace mmm::loaders::fuzz {

inline void require_md2(bool condition, const char* what) {
    if (condition) return;
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
    std::abort();
}

inline bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// One mesh of a decoded model: every index refers to a vertex, every array has one entry per vertex.
inline void check_md2_mesh(const Mesh& mesh, const Mesh& first) {
    require_md2(mesh.vertex_count() == first.vertex_count(), "frames differ in vertex count");
    require_md2(mesh.indices == first.indices, "frames differ in triangles");
    require_md2(mesh.texcoords == first.texcoords, "frames differ in texcoords");
    require_md2(mesh.normals.size() == mesh.vertex_count() && mesh.texcoords.size() == mesh.vertex_count(),
                "an attribute array of the wrong length");
    require_md2(mesh.indices.size() % 3 == 0 && !mesh.indices.empty(), "no whole triangles");
    require_md2(mesh.triangle_material.size() == mesh.triangle_count(), "one material per triangle");
    for (const std::uint32_t i : mesh.indices) require_md2(i < mesh.vertex_count(), "an index past the vertices");
    for (const glm::vec3& p : mesh.positions) require_md2(finite(p), "a non-finite position");
    for (const glm::vec3& n : mesh.normals) {
        require_md2(finite(n), "a non-finite normal");
        require_md2(std::abs(glm::length(n) - 1.0f) < 1e-3f, "a normal that is not unit length");
    }
}

/// What every keyframe reader (MD2, MD3, MDL) promises of its result's form: a failure is one
/// error with a message and no frames, a success has no diagnostic. True when it succeeded (then
/// the model is for the caller to check).
template <class Result>
bool check_keyframe_result(const Result& r) {
    if (!r.ok()) {
        require_md2(r.diagnostics.size() == 1, "more than one error");
        require_md2(!r.diagnostics[0].message.empty(), "an error without a message");
        require_md2(r.model.frames.empty(), "frames returned with an error");
        return false;
    }
    require_md2(r.diagnostics.empty(), "a diagnostic on success");
    return true;
}

/// The animations (frame names grouped as MD2's, which MD3 and MDL share) cut the `frames`
/// frames into runs, in order, none empty, together all of them.
inline void check_animations_tile(const std::vector<Md2Animation>& animations, std::size_t frames) {
    std::size_t next = 0;
    for (const Md2Animation& a : animations) {
        require_md2(a.first_frame == next && a.frame_count > 0, "animations do not tile the frames in order");
        next += a.frame_count;
    }
    require_md2(next == frames, "animations do not cover every frame");
}

inline void check_md2(std::string_view bytes, Md2Normals normals) {
    Md2Options options;
    options.normals = normals;
    const Md2Result r = parse_md2(bytes, "fuzz.md2", options);
    if (!check_keyframe_result(r)) return;
    const Md2Model& m = r.model;
    require_md2(!m.frames.empty(), "a model without frames decoded as ok");
    for (const Md2Frame& f : m.frames) check_md2_mesh(f.mesh, m.frames.front().mesh);
    check_animations_tile(m.animations, m.frames.size());
    for (const Md2Animation& a : m.animations) {
        if (m.find_animation(a.name) == &a)  // the first of its name
            require_md2(m.animation_meshes(a.name).size() == a.frame_count, "animation_meshes misses frames");
    }
}

inline void check_md2(std::string_view bytes) {
    check_md2(bytes, Md2Normals::table);
    check_md2(bytes, Md2Normals::area_weighted);
}

inline void check_pcx(std::string_view bytes) {
    constexpr std::uint64_t k_max_pixels = std::uint64_t{1} << 16;
    imageio::detail::PcxImage image;
    const imageio::detail::PcxResult r = imageio::detail::decode_pcx(bytes, k_max_pixels, image);
    if (r.status != imageio::detail::PcxStatus::ok) {
        require_md2(!r.message.empty(), "an error without a message");
        require_md2(image.rgb.empty(), "pixels returned with an error");
        return;
    }
    require_md2(r.message.empty(), "a message on success");
    require_md2(image.width > 0 && image.height > 0, "empty image decoded as ok");
    require_md2(std::uint64_t(image.width) * std::uint64_t(image.height) <= k_max_pixels, "more pixels than the budget");
    require_md2(image.rgb.size() == std::size_t(image.width) * std::size_t(image.height) * 3,
                "sample count is not width * height * 3");
    require_md2(imageio::detail::is_pcx(bytes), "decoded without the signature");
}

}  // namespace mmm::loaders::fuzz

#pragma once
// The checks every input of the reply reader goes through (fuzz_assimp_wire and the corpus
// replay): the bytes are taken as a reply of mmm-assimp-read (assimp_wire.hpp) under small
// bounds. A refused reply says why; an accepted one keeps its counts, indices and materials
// within the bounds, writes back to the very same bytes, and converts to a mesh whose arrays
// agree (read_assimp_with, fed the reply instead of a process). A violated invariant aborts.
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "assimp/assimp_process.hpp"
#include "assimp_wire.hpp"
#include "fuzz_assimp_check.hpp"

namespace mmm::loaders::fuzz {

inline constexpr assimp_wire::Bounds k_wire_fuzz_bounds{4096, 4096, 64};

/// The reply a wire check feeds to read_assimp_with.
inline std::string_view& wire_fuzz_input() {
    static std::string_view input;
    return input;
}

inline bool read_fuzzed_reply(const std::string&, const mmm_assimp_limits&, const AssimpCaps&, assimp_wire::Reply& reply,
                              detail::ReaderFailure& failure) {
    assimp_wire::StringSource source(wire_fuzz_input());
    assimp_wire::ReadResult read = assimp_wire::read_opening(source, reply);
    if (read.ok()) read = assimp_wire::read_scene(source, k_wire_fuzz_bounds, reply);
    require(read.ok() == read.why.empty(), "a refusal without a reason, or a reason without a refusal");
    if (!read.ok()) {
        failure.message = read.why;
        return false;
    }
    const mmm_assimp_scene& s = reply.scene;
    require(s.vertex_count <= k_wire_fuzz_bounds.max_vertices && s.triangle_count <= k_wire_fuzz_bounds.max_triangles &&
                s.material_count <= k_wire_fuzz_bounds.max_materials,
            "a count above its bound");
    require(s.shape_count * std::max<std::size_t>(s.vertex_count, 1) <= k_wire_fuzz_bounds.max_vertices, "shapes above their bound");
    for (std::size_t i = 0; i < 3 * s.triangle_count; ++i) require(s.indices[i] < s.vertex_count, "an index past the vertices");
    assimp_wire::StringSink again;
    require(assimp_wire::write_opening(again, reply.importer.c_str()) && assimp_wire::write_scene(again, s), "an accepted reply does not write");
    require(again.bytes == wire_fuzz_input(), "an accepted reply writes other bytes");
    return true;
}

/// An empty model file for read_assimp_with to check (it reads the reply, not the file).
inline const std::filesystem::path& wire_fuzz_model() {
    static const std::filesystem::path file = [] {
        const std::filesystem::path p = assimp_fuzz_folder() / "wire.3ds";
        std::ofstream(p, std::ios::binary).put('\0');
        return p;
    }();
    return file;
}

inline void check_assimp_wire(std::string_view input) {
    wire_fuzz_input() = input;
    ObjOptions options;
    options.asset_root = wire_fuzz_model().parent_path();
    const AssimpResult r = detail::read_assimp_with(wire_fuzz_model(), options, read_fuzzed_reply);
    check_diagnostics(r.diagnostics);
    if (!r.ok()) {
        require(r.mesh.indices.empty() && r.mesh.positions.empty(), "a failed read returned a mesh");
        return;
    }
    check_mesh_arrays(r.mesh);
}

}  // namespace mmm::loaders::fuzz

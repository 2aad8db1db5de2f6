#pragma once
// The checks every fuzz input goes through, shared by the libFuzzer targets and the corpus replay
// test: parse, then verify the result's invariants and that format_obj → parse_obj gives the same
// triangles. A violated invariant aborts (libFuzzer then saves the input).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include <sys/mman.h>  // memfd_create
#include <unistd.h>

#include <string>
#include <vector>

#include "mmm/core/input_file.hpp"
#include "mmm/loaders/obj.hpp"
#include "obj/obj_chunks.hpp"
#include "obj/obj_parse.hpp"
#include "obj_compare.hpp"

namespace mmm::loaders::fuzz {

inline void require(bool condition, const char* what) {
    if (condition) return;
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
    std::abort();
}

inline void check_diagnostics(const std::vector<core::Diagnostic>& diagnostics) {
    for (const core::Diagnostic& d : diagnostics) {
        require(d.where.line >= 0 && d.where.column >= 0, "negative location");
        require(!core::code_name(d.code).empty() && core::code_name(d.code) != "unknown", "code without a name");
        require(!d.message.empty(), "empty message");
    }
}

/// A mesh a reader accepted: every attribute array empty or one per vertex, whole triangles,
/// one material entry per triangle, every index a vertex.
inline void check_mesh_arrays(const Mesh& m) {
    const std::size_t n = m.positions.size();
    require(m.normals.empty() || m.normals.size() == n, "normals length");
    require(m.texcoords.empty() || m.texcoords.size() == n, "texcoords length");
    require(m.colors.empty() || m.colors.size() == n, "colors length");
    require(m.indices.size() % 3 == 0, "indices not triangles");
    require(m.triangle_material.size() == m.triangle_count(), "triangle_material length");
    for (std::uint32_t i : m.indices) require(i < n, "index out of range");
}

/// The parallel parse (obj_chunks.hpp) in chunks of a few bytes must give the one-thread result
/// exactly: every array bit for bit, the diagnostics in the same order. One input in eight runs
/// it on two threads; the others take the same path on the calling thread alone (starting a
/// thread per input would slow the fuzzing down several times).
inline void check_obj_chunked(std::string_view text, const ObjResult& serial) {
    ObjOptions options;
    detail::ParseTuning tuning;
    tuning.chunk_bytes = 1 + (text.size() * 7) % 97;  // varies with the input, so every size is tried
    options.threads = text.size() % 8 == 0 ? 2 : 1;
    tuning.chunks_on_one_thread = true;
    const ObjResult chunked = detail::parse_obj_text(text, "fuzz.obj", {}, options, nullptr, nullptr, tuning);
    require(compare::difference(serial, chunked).empty(), "the parallel parse differs from the one-thread parse");
}

/// A mapped file's text is cut into windows through small pread blocks (split_file_text), never
/// touching the mapping: the cuts must be the ones split_chunks finds in the same bytes in memory.
/// The file is a memfd, so no disk is involved; one input in four, at a target that varies with
/// it.
inline void check_file_split(std::string_view text) {
    if (text.empty() || text.size() % 4 != 1) return;
    const int fd = ::memfd_create("fuzz.obj", MFD_CLOEXEC);
    require(fd >= 0, "memfd_create failed");
    for (std::size_t done = 0; done < text.size();) {
        const ssize_t put = ::write(fd, text.data() + done, text.size() - done);
        require(put > 0, "write to the memfd failed");
        done += static_cast<std::size_t>(put);
    }
    core::InputFile file;
    std::string why;
    const std::string path = "/proc/self/fd/" + std::to_string(fd);
    require(file.open(path, std::uint64_t{1} << 30, "limit", why) == core::InputStatus::ok, "the memfd did not open");
    const std::size_t target = 1 + (text.size() * 13) % 5000;  // below and above the 4 KiB blocks
    const std::vector<detail::TextChunk> from_file = detail::split_file_text(file.text(), target, file);
    const std::vector<detail::TextChunk> in_memory = detail::split_chunks(text, target);
    require(from_file.size() == in_memory.size(), "a file is cut into another number of chunks");
    for (std::size_t i = 0; i < in_memory.size(); ++i)
        require(from_file[i].begin == in_memory[i].begin && from_file[i].end == in_memory[i].end,
                "a file is cut elsewhere than its text");
    file.close();
    ::close(fd);
}

inline void check_obj(std::string_view text) {
    check_file_split(text);
    ObjOptions options;
    options.threads = 1;
    const ObjResult r = parse_obj(text, "fuzz.obj", {}, options);  // no base folder: no file access
    check_obj_chunked(text, r);
    check_diagnostics(r.diagnostics);
    const Mesh& m = r.mesh;
    if (!r.ok()) {
        require(m.indices.empty() && m.positions.empty(), "a failed parse returned a mesh");
        return;
    }
    check_mesh_arrays(m);
    std::size_t grouped = 0;
    for (const Group& g : m.groups) {
        require(g.first_triangle == grouped, "groups not contiguous");
        grouped += g.triangle_count;
    }
    require(grouped == m.triangle_count(), "groups do not cover the triangles");
    // Writing and reading back gives the same triangles, segments and points, corner by corner,
    // bit for bit, but for what obj_write_warnings names (the normals of line and point corners,
    // the texcoords of points). (The vertex numbering itself survives only when the triangles
    // visit the vertices in order of first appearance, which ear clipping of a concave polygon
    // need not do.)
    ObjOptions no_generation;
    no_generation.generate_normals = false;
    const ObjResult back = parse_obj(format_obj(m), "written.obj", {}, no_generation);
    require(back.ok(), "written OBJ does not parse");
    const Mesh& b = back.mesh;
    // A line or point corner written without the vt or vn of a face corner it shares a vertex
    // with reads back as a vertex of its own: the vertex arrays then differ in length.
    const bool triangles_only = m.line_indices.empty() && m.point_indices.empty();
    require(b.indices.size() == m.indices.size(), "round trip sizes");
    require(b.line_indices.size() == m.line_indices.size() && b.point_indices.size() == m.point_indices.size(),
            "round trip line and point sizes");
    require(b.primitive_order == m.primitive_order, "round trip primitive order");
    require(!triangles_only || b.positions.size() == m.positions.size(), "round trip vertex count");
    require(b.normals.empty() == m.normals.empty() && b.texcoords.empty() == m.texcoords.empty() &&
                b.colors.empty() == m.colors.empty(),
            "round trip attributes");
    require(!triangles_only || (b.normals.size() == m.normals.size() && b.texcoords.size() == m.texcoords.size() &&
                                b.colors.size() == m.colors.size()),
            "round trip attribute sizes");
    const bool lossless = obj_write_warnings(m, "written.obj").empty();
    const auto same_corner = [&](std::uint32_t u, std::uint32_t w, bool normal_kept, bool texcoord_kept) {
        require(std::memcmp(&m.positions[u], &b.positions[w], sizeof(glm::vec3)) == 0, "round trip position");
        if (!m.normals.empty() && normal_kept) require(std::memcmp(&m.normals[u], &b.normals[w], sizeof(glm::vec3)) == 0, "round trip normal");
        if (!m.texcoords.empty() && texcoord_kept)
            require(std::memcmp(&m.texcoords[u], &b.texcoords[w], sizeof(glm::vec2)) == 0, "round trip texcoord");
        if (!m.colors.empty()) require(std::memcmp(&m.colors[u], &b.colors[w], sizeof(glm::vec4)) == 0, "round trip color");
    };
    for (std::size_t k = 0; k < m.indices.size(); ++k) same_corner(m.indices[k], b.indices[k], true, true);
    for (std::size_t k = 0; k < m.line_indices.size(); ++k) same_corner(m.line_indices[k], b.line_indices[k], lossless, true);
    for (std::size_t k = 0; k < m.point_indices.size(); ++k) same_corner(m.point_indices[k], b.point_indices[k], lossless, lossless);
}

inline void check_mtl(std::string_view text) {
    const MtlResult r = parse_mtl(text, "fuzz.mtl", {});
    check_diagnostics(r.diagnostics);
    if (core::has_errors(r.diagnostics)) require(r.materials.empty(), "a failed parse returned materials");
}

}  // namespace mmm::loaders::fuzz

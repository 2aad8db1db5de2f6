#pragma once
// Internal: the parallel half of multi-threaded OBJ parsing.
//
// The text is cut at line boundaries into contiguous chunks. Each chunk is scanned on its own
// thread: numbers of `v` / `vt` / `vn` lines go into local arrays, `f` corners become raw
// integers, and the few order-dependent statements (g, o, s, usemtl, mtllib) are only located.
// Everything that depends on what came before (negative indices against the counts so far,
// range checks, the unified vertex numbering, groups, materials, diagnostics) is then done by
// one sequential replay of the chunks in file order, by the same code as the one-thread parser.
//
// The scan accepts only the plain, error-free forms. Anything else (a line continuation, a
// statement it does not know, a malformed or unusual number of values, index 0, ...) marks the
// chunk as not handled, and the whole file is parsed by the one-thread parser instead. That is
// what keeps the result, diagnostics included, bit-identical for every thread count.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "mmm/loaders/obj.hpp"
#include "text_scan.hpp"

namespace mmm::loaders::detail {

/// The statement stream of a chunk, a flat list of int32:
///   op_positions k / op_texcoords k / op_normals k: k consecutive lines of that kind
///   op_face line column n, then n times (v, vt, vn): raw indices as written, 0 when absent
///   op_statement line offset: a g / o / s / usemtl / mtllib line, replayed from the text
/// `line` counts from 1 at the chunk's first line, `offset` is the line's byte offset in it.
enum ChunkOp : std::int32_t { op_positions = 1, op_texcoords, op_normals, op_face, op_statement };

struct ObjChunk {
    std::string_view text;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> texcoords;
    std::vector<glm::vec3> normals;
    std::vector<std::int32_t> ops;
    std::size_t faces = 0;
    int lines = 0;     ///< physical lines in the chunk
    bool ok = true;    ///< false: the chunk holds something only the one-thread parser handles
};

/// Splits `text` into at most `count` chunks, each ending after a '\n' (the last one at the end).
inline std::vector<std::string_view> split_at_lines(std::string_view text, std::size_t count) {
    std::vector<std::string_view> chunks;
    std::size_t begin = 0;
    for (std::size_t i = 1; i <= count && begin < text.size(); ++i) {
        std::size_t end = text.size();
        if (i < count) {
            const std::size_t target = std::max(begin, text.size() / count * i);
            const std::size_t newline = text.find('\n', target);
            end = newline == std::string_view::npos ? text.size() : newline + 1;
        }
        chunks.push_back(text.substr(begin, end - begin));
        begin = end;
    }
    return chunks;
}

/// Scans one chunk (see the file comment). Sets `chunk.ok = false` and stops at the first line
/// it does not handle.
void scan_chunk(ObjChunk& chunk);

/// What parse_obj did, for tests: whether the chunked path produced the result.
struct ParseStats {
    bool chunked = false;
};

/// parse_obj with the size below which one thread is used made explicit (parse_obj uses 1 MiB),
/// so tests can run small texts through the chunked path.
ObjResult parse_obj_chunked(std::string_view text, const std::string& file_name, const std::filesystem::path& base_dir,
                            const ObjOptions& options, std::size_t min_chunked_bytes, ParseStats* stats = nullptr);

}  // namespace mmm::loaders::detail

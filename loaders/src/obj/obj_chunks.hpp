#pragma once
// Internal: the pieces of the parallel OBJ parse (see ObjParser::run_chunked for the whole).
//
// The text is cut into chunks at line ends that end a logical line (never inside a `\`
// continuation). Worker threads read the plain lines of each chunk (`v`, `vt`, `vn` with plain
// numbers, `f` with well-formed, in-range corners, comments, blank lines) into a ChunkOutput, and
// record every other line as an *escape*: its place, to be parsed by the one thread that applies
// the chunks in file order with the parser's own sequential state (indices, groups, materials,
// smoothing, diagnostics). A face's indices depend on how many v / vt / vn came before it, so a
// worker resolves them against a *guess* of the counts before its chunk (the text check's line
// counts); the applying thread compares the guess with the real counts before the chunk and after
// each escape, and where they differ (a file whose statement counts the line starts misjudge) it
// parses the rest of the chunk itself, line by line, as the one-thread parse does. So the result,
// the diagnostics and their order never depend on the threads or the chunk size.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "io/text_check.hpp"
#include "mmm/core/input_file.hpp"
#include "obj/obj_plain.hpp"

namespace mmm::loaders::detail {

/// Bytes [begin, end) of the text: whole logical lines.
struct TextChunk {
    std::size_t begin = 0, end = 0;
    std::size_t size() const { return end - begin; }
};

/// Cuts `text` into chunks of about `target` bytes, each ending just after a '\n' whose physical
/// line does not end in a backslash (so a continued line never spans two chunks, and a UTF-8
/// sequence never does either): the last such '\n' within `target` bytes, else the first one
/// in the `target` bytes after them (at least 64 KiB), else the chunk runs to the end of the
/// text. So a text without line ends (a binary file) is never searched far ahead of its check.
std::vector<TextChunk> split_chunks(std::string_view text, std::size_t target);

/// split_chunks for `text`, the text of `file`, whose bytes it reads a small block at a time
/// (InputFile::copy_text): the same chunks, and none of a mapped file's pages is touched. Cutting
/// a big file into windows in place would fault a page in at every cut, and handing it back
/// after the check flushes the TLB of every CPU the process runs on.
std::vector<TextChunk> split_file_text(std::string_view text, std::size_t target, const core::InputFile& file);

/// find_invalid_text over `text` on up to `threads` threads (the calling one included), which
/// also cuts it into `chunks` of about `chunk_bytes` (split_chunks, window by window) with the
/// statement counts of each. Windows of the text are taken in file order and none is started
/// after one before it failed, so the answer is the offset of the text's first bad byte, or
/// npos, as one pass finds it. With `pages`, each window's whole pages are handed back once
/// checked.
std::size_t check_text_in_chunks(std::string_view text, std::size_t chunk_bytes, int threads,
                                 std::vector<TextChunk>& chunks, std::vector<StatementCounts>& counts,
                                 core::InputFile* pages);

/// A plain face a worker read: its physical line (counted from the chunk's first, 0) and how
/// many corners it has (ChunkOutput::corners, in order).
struct ChunkFace {
    std::uint32_t line = 0;
    std::uint32_t corners = 0;
};

/// A line the worker left to the applying thread, and what the chunk held before it.
struct ChunkEscape {
    std::size_t offset = 0;   ///< of its first byte, in the chunk (a chunk may be most of a huge file)
    std::uint32_t line = 0;   ///< its first physical line, counted from the chunk's first (0)
    std::size_t positions = 0, texcoords = 0, normals = 0, faces = 0;  ///< plain ones before it
    ListCounts after;  ///< the chunk's own v / vt / vn statements up to and including it
};

/// What a worker read from one chunk. The lines are counted from the chunk's first (0).
struct ChunkOutput {
    /// The chunk's bytes as the worker read them: a copy of the file's bytes in the slot's
    /// buffer (see read_chunks_in_order) or the text itself. The escapes' offsets are into this.
    std::string_view text;
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> position_lines;
    std::vector<glm::vec2> texcoords;
    std::vector<std::uint32_t> texcoord_lines;  ///< only when lines are kept
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> normal_lines;    ///< only when lines are kept
    std::vector<CornerRef> corners;             ///< resolved against the guessed counts
    std::vector<ChunkFace> faces;
    std::vector<ChunkEscape> escapes;
    std::uint32_t line_count = 0;  ///< physical lines in the chunk
};

/// Reads chunk `text` whose lists are guessed to start at `base`: plain lines into `out`, every
/// other line as an escape (its extent found as LineCursor finds it). `keep_lines` also keeps the
/// lines of the vt and vn statements.
void read_chunk(std::string_view text, const ListCounts& base, bool keep_lines, ChunkOutput& out);

/// Chunks up to this size are copied out of a mapped file before they are read (see below); a
/// chunk is about ParseTuning::chunk_bytes, up to twice that.
constexpr std::size_t k_max_copied_chunk = std::size_t{512} << 10;

/// Reads `chunks` with read_chunk on up to `threads` threads (the calling one included) and
/// calls `apply(i, output)` for chunk 0, 1, 2, ... in order, on the calling thread; `apply`
/// returning false stops the reading. A few chunks are read ahead of the one being applied, no
/// more, so the outputs in memory stay a few chunks' worth. With `file` (the file that holds
/// `text`), each chunk of at most k_max_copied_chunk bytes is first copied into its slot's
/// buffer (InputFile::copy_text), so the mapping's pages are not faulted in again after the
/// check handed them back; output.text says where the chunk's bytes were read. An exception
/// from a worker or from `apply` is rethrown here once every thread has stopped.
void read_chunks_in_order(std::string_view text, const std::vector<TextChunk>& chunks,
                          const std::vector<ListCounts>& bases, bool keep_lines, int threads, const core::InputFile* file,
                          const std::function<bool(std::size_t, const ChunkOutput&)>& apply);

/// `threads` resolved: 0 is every core the system reports (at least 1).
int thread_count(int threads);

}  // namespace mmm::loaders::detail

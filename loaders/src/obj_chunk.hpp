#pragma once
// Internal: the parallel half of multi-threaded OBJ parsing.
//
// The text is cut at line boundaries into contiguous chunks, and each chunk is scanned on its
// own thread for its `v` / `vt` / `vn` lines, whose numbers (the costly part of parsing: a third
// of the time) go into local arrays. Then the one-thread parser makes its usual pass over the
// whole text with those lists already filled: a v / vt / vn line only counts, everything else
// (faces and their checks, the unified vertex numbering, groups, materials, diagnostics) is the
// same code in the same order, so errors in faces or statements are reported exactly as with
// one thread.
//
// The scan accepts only v / vt / vn lines of the plain, error-free form (v x y z, vt u [v [w]],
// vn x y z, finite numbers) and no line continuation anywhere. Anything else marks the chunk as
// not handled, and the whole file is parsed by the one-thread parser instead. That is what
// keeps the result, diagnostics included, bit-identical for every thread count.
#include <algorithm>
#include <atomic>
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

struct ObjChunk {
    std::string_view text;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> texcoords;
    std::vector<glm::vec3> normals;
    int lines = 0;          ///< physical lines
    bool ok = true;         ///< false: the chunk holds a line only the one-thread parser handles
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

/// The chunks of a text, scanned by whichever thread claims them first, in order. The parsing
/// thread takes them in file order with get(), which scans unclaimed chunks itself instead of
/// waiting, so the sequential pass over chunk k overlaps the scanning of the chunks after it.
class ChunkQueue {
public:
    ChunkQueue(std::string_view text, std::size_t count) : done_(split_at_lines(text, count).size()) {
        for (std::string_view piece : split_at_lines(text, count)) {
            chunks_.emplace_back();
            chunks_.back().text = piece;
        }
    }
    std::size_t size() const { return chunks_.size(); }

    /// A worker: scans unclaimed chunks until none is left or stop() was called.
    void work() {
        while (!stopped_.load(std::memory_order_relaxed) && claim_and_scan()) {
        }
    }
    /// Chunk `i`, scanned.
    const ObjChunk& get(std::size_t i) {
        while (!done_[i].load(std::memory_order_acquire)) {
            if (!claim_and_scan()) done_[i].wait(false, std::memory_order_acquire);
        }
        return chunks_[i];
    }
    void stop() { stopped_.store(true, std::memory_order_relaxed); }

private:
    bool claim_and_scan() {
        const std::size_t i = next_.fetch_add(1, std::memory_order_relaxed);
        if (i >= chunks_.size()) return false;
        scan_chunk(chunks_[i]);
        done_[i].store(true, std::memory_order_release);
        done_[i].notify_all();
        return true;
    }
    std::vector<ObjChunk> chunks_;
    std::vector<std::atomic<bool>> done_;
    std::atomic<std::size_t> next_{0};
    std::atomic<bool> stopped_{false};
};

/// What parse_obj did, for tests: whether the chunked path produced the result.
struct ParseStats {
    bool chunked = false;
    std::size_t arena_bytes = 0;  ///< the scratch arena's size (scratch_arena.hpp), 0 when none
};

/// parse_obj with the size below which one thread is used made explicit (parse_obj uses 1 MiB),
/// so tests can run small texts through the chunked path.
ObjResult parse_obj_chunked(std::string_view text, const std::string& file_name, const std::filesystem::path& base_dir,
                            const ObjOptions& options, std::size_t min_chunked_bytes, ParseStats* stats = nullptr);

}  // namespace mmm::loaders::detail

// The parallel OBJ parse's chunks: cutting, checking and reading them (obj_chunks.hpp).
#include "obj/obj_chunks.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <string.h>  // memrchr (GNU)
#include <system_error>
#include <thread>

#include "io/line_cursor.hpp"
#include "io/scratch_arena.hpp"

namespace mmm::loaders::detail {

namespace {

/// Runs `work` on the calling thread and on up to `threads - 1` more, and joins them. Where no
/// more threads can be started, the started ones (at least the calling one) do the work. `work`
/// must not throw (it keeps its exceptions).
template <class Work>
void run_on_threads(int threads, Work& work) {
    // std::thread, joined below: libc++ has std::jthread only from version 18.
    std::vector<std::thread> helpers;
    for (int t = 1; t < threads; ++t) {
        try {
            helpers.emplace_back([&work] { work(); });
        } catch (const std::system_error&) {
            break;
        } catch (const std::bad_alloc&) {
            break;
        }
    }
    work();
    for (std::thread& helper : helpers) helper.join();
}

/// A buffer of whole 2 MiB pages aligned to them and marked for huge pages, so that its first
/// writes cost a fault per 2 MiB, not per 4 KiB (on the virtual machines mmm is measured on a
/// small page's first touch costs more than copying its bytes; scratch_arena.hpp). Not zeroed:
/// every byte read from it is written first. Empty (data() null) when the memory is not there.
/// Mapped on its own, not taken from malloc: freeing a big malloc block raises malloc's mmap
/// threshold to its size, and the mesh's arrays after it would then come from the heap, at no
/// 2 MiB boundary (see huge_page_block_bytes).
class HugeBuffer {
public:
    explicit HugeBuffer(std::size_t bytes) {
        constexpr std::size_t k_huge_page = core::k_huge_page_bytes;
        if (bytes == 0) return;
        size_ = (bytes + k_huge_page - 1) & ~(k_huge_page - 1);
        data_ = static_cast<char*>(map_aligned(size_, k_huge_page));
        if (data_ != nullptr) advise_huge_pages(data_, size_);
    }
    HugeBuffer(const HugeBuffer&) = delete;
    HugeBuffer& operator=(const HugeBuffer&) = delete;
    ~HugeBuffer() { unmap_aligned(data_, size_); }
    char* data() const { return data_; }

private:
    char* data_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace

int thread_count(int threads) {
    if (threads > 0) return threads;
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

namespace {

// The cut between chunks, read through `bytes(from, to)`: a pointer to the text's bytes
// [from, to), which span at most `block` + 2 bytes. The search goes `block` bytes at a time, with
// the two bytes before each block that tell whether a '\n' at its start ends a continued line
// (a backslash, maybe a '\r', then the '\n').

constexpr std::size_t k_no_cut = static_cast<std::size_t>(-1);

/// True when the '\n' at `newline` ends a logical line: not after a backslash (before an
/// optional '\r'). `b` holds the text from position `from`, at most newline - 2, or 0.
bool ends_logical_line(const char* b, std::size_t from, std::size_t newline) {
    std::size_t i = newline;
    if (i > 0 && b[i - 1 - from] == '\r') --i;
    return !(i > 0 && b[i - 1 - from] == '\\');
}

/// Just after the last '\n' in [lo_end, hi) that ends a logical line, or k_no_cut.
template <class Bytes>
std::size_t last_cut(std::size_t lo_end, std::size_t hi, std::size_t block, Bytes& bytes) {
    while (hi > lo_end) {
        const std::size_t lo = hi - std::min(block, hi - lo_end);
        const std::size_t from = lo >= 2 ? lo - 2 : 0;
        const char* b = bytes(from, hi);
        for (std::size_t n = hi - lo; n > 0;) {
            const void* found = ::memrchr(b + (lo - from), '\n', n);
            if (found == nullptr) break;
            const std::size_t newline = from + static_cast<std::size_t>(static_cast<const char*>(found) - b);
            if (ends_logical_line(b, from, newline)) return newline + 1;
            n = newline - lo;
        }
        hi = lo;
    }
    return k_no_cut;
}

/// Just after the first '\n' in [lo, hi_end) that ends a logical line, or k_no_cut.
template <class Bytes>
std::size_t first_cut(std::size_t lo, std::size_t hi_end, std::size_t block, Bytes& bytes) {
    while (lo < hi_end) {
        const std::size_t hi = lo + std::min(block, hi_end - lo);
        const std::size_t from = lo >= 2 ? lo - 2 : 0;
        const char* b = bytes(from, hi);
        for (std::size_t at = lo; at < hi;) {
            const void* found = std::memchr(b + (at - from), '\n', hi - at);
            if (found == nullptr) break;
            const std::size_t newline = from + static_cast<std::size_t>(static_cast<const char*>(found) - b);
            if (ends_logical_line(b, from, newline)) return newline + 1;
            at = newline + 1;
        }
        lo = hi;
    }
    return k_no_cut;
}

/// Where the chunk that starts at `begin` of a text of `size` bytes ends, by split_chunks' rule.
template <class Bytes>
std::size_t chunk_end(std::size_t size, std::size_t begin, std::size_t target, std::size_t block, Bytes& bytes) {
    constexpr std::size_t k_min_reach = std::size_t{64} << 10;
    if (size - begin <= target) return size;
    if (const std::size_t cut = last_cut(begin, begin + target, block, bytes); cut != k_no_cut) return cut;
    const std::size_t reach = std::min(size, begin + target + std::max(target, k_min_reach));
    if (const std::size_t cut = first_cut(begin + target, reach, block, bytes); cut != k_no_cut) return cut;
    return size;
}

/// split_chunks' cuts found through `bytes` (see chunk_end).
template <class Bytes>
std::vector<TextChunk> split_with(std::size_t size, std::size_t target, std::size_t block, Bytes bytes) {
    std::vector<TextChunk> chunks;
    target = std::max<std::size_t>(target, 1);
    for (std::size_t begin = 0; begin < size;) {
        const std::size_t end = chunk_end(size, begin, target, block, bytes);
        chunks.push_back(TextChunk{begin, end});
        begin = end;
    }
    return chunks;
}

}  // namespace

std::vector<TextChunk> split_chunks(std::string_view text, std::size_t target) {
    return split_with(text.size(), target, text.size(),
                      [&](std::size_t from, std::size_t) { return text.data() + from; });
}

std::vector<TextChunk> split_file_text(std::string_view text, std::size_t target, const core::InputFile& file) {
    constexpr std::size_t k_block = 4096;
    char buffer[k_block + 2];
    return split_with(text.size(), target, k_block, [&](std::size_t from, std::size_t to) {
        file.copy_text(text.data() + from, to - from, buffer);
        return static_cast<const char*>(buffer);
    });
}

std::size_t check_text_in_chunks(std::string_view text, std::size_t chunk_bytes, int threads,
                                 std::vector<TextChunk>& chunks, std::vector<StatementCounts>& counts,
                                 core::InputFile* pages) {
    // The text is checked a window at a time: the window (of a mapped file: a copy of it) is cut
    // into chunks and each chunk checked while its bytes are fresh in the cache, and then
    // whatever of the window's pages were mapped go back in one system call (each one in a
    // process of several threads makes every CPU running it flush its TLB). Cutting the whole
    // text first would map a fault-around block at every cut, tens of megabytes for a large
    // file, all at once. The window is small so that the copies are: a scene loads two files
    // side by side, each checking on its own threads.
    constexpr std::size_t k_window_bytes = std::size_t{1} << 20;
    // A window is at most twice its target (split_chunks), unless it has no line end to stop at.
    constexpr std::size_t k_max_copied_window = 2 * k_window_bytes;
    const std::size_t window_bytes = std::max(k_window_bytes, chunk_bytes);
    const std::vector<TextChunk> windows =
        pages != nullptr ? split_file_text(text, window_bytes, *pages) : split_chunks(text, window_bytes);
    struct Checked {
        std::vector<TextChunk> chunks;
        std::vector<StatementCounts> counts;
        std::size_t bad = std::string_view::npos;  // in the text
    };
    std::vector<Checked> checked(windows.size());
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> first_bad{windows.size()};  // the first window found to hold a bad byte
    auto work = [&] {
        // Each thread checks a copy of its window in a buffer it reuses (InputFile::copy_text),
        // so the mapping's pages are not faulted in for the check, then again for the read.
        std::unique_ptr<HugeBuffer> buffer;
        for (std::size_t w = next++; w < windows.size() && w < first_bad.load(); w = next++) {
            const TextChunk& window = windows[w];
            Checked& out = checked[w];
            std::string_view bytes = text.substr(window.begin, window.size());
            if (pages != nullptr && window.size() <= k_max_copied_window) {
                if (buffer == nullptr) buffer = std::make_unique<HugeBuffer>(k_max_copied_window);
                if (buffer->data() != nullptr) {
                    pages->copy_text(bytes.data(), bytes.size(), buffer->data());
                    bytes = std::string_view(buffer->data(), bytes.size());
                }
            }
            out.chunks = split_chunks(bytes, chunk_bytes);
            out.counts.assign(out.chunks.size(), StatementCounts{});
            for (std::size_t i = 0; i < out.chunks.size(); ++i) {
                TextChunk& c = out.chunks[i];
                const std::size_t bad = find_invalid_text(bytes.substr(c.begin, c.size()), &out.counts[i]);
                c.begin += window.begin, c.end += window.begin;
                if (bad == std::string_view::npos) continue;
                out.bad = c.begin + bad;
                std::size_t seen = first_bad.load();
                while (w < seen && !first_bad.compare_exchange_weak(seen, w)) {
                }
                break;
            }
            if (pages != nullptr) pages->release_between(text.data() + window.begin, text.data() + window.end);
        }
    };
    run_on_threads(std::min<int>(threads, static_cast<int>(windows.size())), work);
    chunks.clear();
    counts.clear();
    for (Checked& c : checked) {  // windows never started have no chunks
        chunks.insert(chunks.end(), c.chunks.begin(), c.chunks.end());
        counts.insert(counts.end(), c.counts.begin(), c.counts.end());
    }
    // Every window before the first bad one was handed out before it, hence checked.
    const std::size_t w = first_bad.load();
    return w < windows.size() ? checked[w].bad : std::string_view::npos;
}

void read_chunk(std::string_view text, const ListCounts& base, bool keep_lines, ChunkOutput& out) {
    out.positions.clear();
    out.position_lines.clear();
    out.texcoords.clear();
    out.texcoord_lines.clear();
    out.normals.clear();
    out.normal_lines.clear();
    out.corners.clear();
    out.faces.clear();
    out.escapes.clear();
    // Room for as many plain lines as the chunk can hold (the shortest is 8 bytes, "f 1 2 3\n"),
    // taken once per slot: growing by doubling would leave the freed smaller buffers in the
    // thread's heap, resident, while the reservation costs address space only until written.
    const std::size_t most = text.size() / 8 + 16;
    out.positions.reserve(most);
    out.position_lines.reserve(most);
    out.texcoords.reserve(most);
    out.normals.reserve(most);
    out.corners.reserve(3 * most);
    out.faces.reserve(most);
    if (keep_lines) {
        out.texcoord_lines.reserve(most);
        out.normal_lines.reserve(most);
    }
    const char* const begin = text.data();
    const char* const end = begin + text.size();
    const char* p = begin;
    std::uint32_t line = 0;
    ListCounts local;  // the chunk's own statements so far, escapes included
    LineCursor cursor(text);
    const auto next_line = [&](const char* stop) {  // stop is at the '\n' or the end
        p = stop == end ? end : stop + 1;
        ++line;
    };
    while (p != end) {
        // The same decisions as ObjParser::plain_line; anything it would decline is an escape.
        if (*p == '#') {
            const void* newline = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
            next_line(newline != nullptr ? static_cast<const char*>(newline) : end);
            continue;
        }
        if (*p == '\n') {
            next_line(p);
            continue;
        }
        if (end - p >= 3) {
            if (p[0] == 'v' && is_blank(p[1])) {
                const char* q = p + 2;
                float x[3];
                if (plain_floats(q, end, x, 3) == 3) {
                    out.positions.emplace_back(x[0], x[1], x[2]);
                    out.position_lines.push_back(line);
                    ++local.v;
                    next_line(q);
                    continue;
                }
            } else if (p[0] == 'f' && is_blank(p[1])) {
                const std::size_t first = out.corners.size();
                const ListCounts counts{base.v + local.v, base.vt + local.vt, base.vn + local.vn};
                const char* stop = read_plain_face(p + 2, end, counts, out.corners, [](const CornerRef&) {});
                if (stop != nullptr && (stop == end || *stop != '#')) {
                    out.faces.push_back(ChunkFace{line, static_cast<std::uint32_t>(out.corners.size() - first)});
                    next_line(stop);
                    continue;
                }
                out.corners.resize(first);
            } else if (p[0] == 'v' && p[1] == 't' && is_blank(p[2])) {
                const char* q = p + 3;
                float x[3] = {0.0f, 0.0f, 0.0f};
                if (plain_floats(q, end, x, 3) >= 1) {
                    out.texcoords.emplace_back(x[0], x[1]);
                    if (keep_lines) out.texcoord_lines.push_back(line);
                    ++local.vt;
                    next_line(q);
                    continue;
                }
            } else if (p[0] == 'v' && p[1] == 'n' && is_blank(p[2])) {
                const char* q = p + 3;
                float x[3];
                if (plain_floats(q, end, x, 3) == 3) {
                    out.normals.emplace_back(x[0], x[1], x[2]);
                    if (keep_lines) out.normal_lines.push_back(line);
                    ++local.vn;
                    next_line(q);
                    continue;
                }
            }
        }
        // An escape: the logical line as the general path will see it, and whether its keyword
        // adds to a list (every v, vt and vn statement does, even a wrong one).
        ChunkEscape escape;
        escape.offset = static_cast<std::size_t>(p - begin);
        escape.line = line;
        escape.positions = out.positions.size();
        escape.texcoords = out.texcoords.size();
        escape.normals = out.normals.size();
        escape.faces = out.faces.size();
        cursor.restart(std::string_view(p, static_cast<std::size_t>(end - p)), static_cast<int>(line));
        std::string_view logical;
        cursor.next(logical);
        FieldCursor fields(logical);
        std::string_view keyword;
        if (fields.next(keyword)) {
            if (keyword == "v") ++local.v;
            else if (keyword == "vt") ++local.vt;
            else if (keyword == "vn") ++local.vn;
        }
        escape.after = local;
        out.escapes.push_back(escape);
        p = cursor.rest_begin();
        line = static_cast<std::uint32_t>(cursor.next_line_number());
    }
    out.line_count = line;
}

void read_chunks_in_order(std::string_view text, const std::vector<TextChunk>& chunks,
                          const std::vector<ListCounts>& bases, bool keep_lines, int threads, const core::InputFile* file,
                          const std::function<bool(std::size_t, const ChunkOutput&)>& apply) {
    const std::size_t n = chunks.size();
    // Chunk i is read into slot i % slot_count, once chunk i - slot_count has been applied.
    // Enough for every thread to read one chunk while the applier works on another, plus two,
    // so that the workers read on while a chunk is slow to apply (the first touches of the big
    // arrays' pages are, on some virtual machines), and no more: the outputs waiting are memory
    // at the parse's peak (about 1 MiB a slot).
    const std::size_t slot_count = std::min<std::size_t>(n, static_cast<std::size_t>(threads) + 3);
    struct Slot {
        ChunkOutput output;
        std::size_t chunk = 0;
        bool ready = false;
    };
    std::vector<Slot> slots(slot_count);
    // The copies of the chunks (of a mapped file): k_max_copied_chunk bytes per slot.
    const HugeBuffer copies(file != nullptr ? slot_count * k_max_copied_chunk : 0);
    std::mutex mutex;
    std::condition_variable changed;
    std::size_t next_read = 0;  // the next chunk no thread has taken
    std::size_t applied = 0;    // chunks applied so far
    bool stop = false;
    std::exception_ptr failure;

    const auto read = [&](std::size_t i) {
        Slot& slot = slots[i % slot_count];
        const TextChunk& c = chunks[i];
        ChunkOutput& out = slot.output;
        out.text = text.substr(c.begin, c.size());
        if (file != nullptr && copies.data() != nullptr && c.size() <= k_max_copied_chunk) {
            char* copy = copies.data() + (i % slot_count) * k_max_copied_chunk;
            file->copy_text(out.text.data(), c.size(), copy);
            out.text = std::string_view(copy, c.size());
        }
        read_chunk(out.text, bases[i], keep_lines, out);
        const std::lock_guard<std::mutex> lock(mutex);
        slot.chunk = i;
        slot.ready = true;
        changed.notify_all();
    };
    const auto fail = [&](std::exception_ptr e) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = e;
        stop = true;
        changed.notify_all();
    };
    auto helper = [&] {
        for (;;) {
            std::size_t i = 0;
            {
                std::unique_lock<std::mutex> lock(mutex);
                changed.wait(lock, [&] { return stop || next_read == n || next_read < applied + slot_count; });
                if (stop || next_read == n) return;
                i = next_read++;
            }
            try {
                read(i);
            } catch (...) {
                return fail(std::current_exception());
            }
        }
    };
    // The calling thread applies the chunks in order and reads the next free one whenever the
    // chunk it waits for is not ready yet.
    auto applier = [&] {
        try {
            for (std::size_t c = 0; c < n; ++c) {
                Slot& slot = slots[c % slot_count];
                for (;;) {
                    std::unique_lock<std::mutex> lock(mutex);
                    if (stop) return;
                    if (slot.ready && slot.chunk == c) break;
                    if (next_read < n && next_read < applied + slot_count) {
                        const std::size_t i = next_read++;
                        lock.unlock();
                        read(i);
                        continue;
                    }
                    changed.wait(lock);
                }
                const bool go_on = apply(c, slot.output);
                const std::lock_guard<std::mutex> lock(mutex);
                slot.ready = false;
                applied = c + 1;
                if (!go_on) stop = true;
                changed.notify_all();
                if (stop) return;
            }
        } catch (...) {
            fail(std::current_exception());
        }
    };
    std::vector<std::thread> helpers;
    for (int t = 1; t < threads && static_cast<std::size_t>(t) < n; ++t) {
        try {
            helpers.emplace_back(helper);
        } catch (const std::system_error&) {
            break;
        } catch (const std::bad_alloc&) {
            break;
        }
    }
    applier();
    {
        const std::lock_guard<std::mutex> lock(mutex);
        stop = true;
        changed.notify_all();
    }
    for (std::thread& t : helpers) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace mmm::loaders::detail

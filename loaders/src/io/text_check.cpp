// Text validation for the OBJ and MTL parsers: NUL and invalid UTF-8, 16 or 32 bytes at a time.
#include "io/text_check.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <string.h>  // memrchr (GNU)

#include "mmm/core/text_position.hpp"

namespace mmm::loaders::detail {

namespace {

/// Counts the statement a line starting at `q` begins (v, vt, vn or f), judged by its first two
/// bytes as ObjParser's reserve guess needs (a guess: never trusted as a bound). Both bytes must
/// be readable. Branch-free: line kinds alternate unpredictably in real files.
inline void count_line_start(const unsigned char* q, StatementCounts& counts) {
    const unsigned c0 = q[0], c1 = q[1];
    const bool v = c0 == 'v';
    counts.f += c0 == 'f';
    counts.v += v & ((c1 == ' ') | (c1 == '\t'));
    counts.vt += v & (c1 == 't');
    counts.vn += v & (c1 == 'n');
}

/// count_line_start for a line that may start at or just before the end of the text.
void count_line_start(const unsigned char* s, std::size_t n, std::size_t offset, StatementCounts& counts) {
    if (offset >= n) return;
    const unsigned char two[2] = {s[offset], offset + 1 < n ? s[offset + 1] : static_cast<unsigned char>(0)};
    count_line_start(two, counts);
}

/// The length of the valid UTF-8 sequence whose lead byte is at `i` (not ASCII), or 0.
std::size_t utf8_sequence_length(const unsigned char* s, std::size_t n, std::size_t i) {
    const unsigned c = s[i];
    // The lead byte gives the length, its payload bits and the smallest code point that needs
    // that length (anything smaller is an overlong encoding).
    std::size_t length = 0;
    std::uint32_t code = 0, smallest = 0;
    if ((c & 0xE0u) == 0xC0u) {
        length = 2, code = c & 0x1Fu, smallest = 0x80;
    } else if ((c & 0xF0u) == 0xE0u) {
        length = 3, code = c & 0x0Fu, smallest = 0x800;
    } else if ((c & 0xF8u) == 0xF0u) {
        length = 4, code = c & 0x07u, smallest = 0x10000;
    } else {
        return 0;
    }
    if (n - i < length) return 0;
    for (std::size_t k = 1; k < length; ++k) {
        const unsigned b = s[i + k];
        if ((b & 0xC0u) != 0x80u) return 0;
        code = (code << 6) | (b & 0x3Fu);
    }
    if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
    return length;
}

}  // namespace

namespace {

// Sixteen bytes as one vector (a GCC/Clang vector extension: SSE2 on x86-64, NEON on AArch64).
// A comparison gives 0xFF in the lanes where it holds and 0 elsewhere.
using Bytes16 = unsigned char __attribute__((vector_size(16)));

Bytes16 load16(const unsigned char* p) {
    Bytes16 x;
    std::memcpy(&x, p, sizeof x);
    return x;
}

bool any_lane(Bytes16 x) {
    std::uint64_t half[2];
    std::memcpy(half, &x, sizeof half);
    return (half[0] | half[1]) != 0;
}

std::size_t lane_sum(Bytes16 x) {
    std::size_t sum = 0;
    for (int k = 0; k < 16; ++k) sum += x[k];
    return sum;
}

/// Per-lane statement counters of the vector loop: each block adds 0 or 1 to a lane, so they
/// are added to the totals (and cleared) at least every 255 blocks, before a lane can wrap.
struct LaneCounts {
    Bytes16 v{}, vt{}, vn{}, f{};
    int blocks = 0;
    void flush(StatementCounts& c) {
        c.v += lane_sum(v), c.vt += lane_sum(vt), c.vn += lane_sum(vn), c.f += lane_sum(f);
        *this = LaneCounts{};
    }
};

/// The block of 16 bytes at `q` when it is all ASCII without NUL: counts the lines that start
/// in it (after each '\n', judged by the two bytes after it, which must be readable) and
/// returns true. False, counting nothing, for any other block.
bool count_ascii_block(const unsigned char* q, LaneCounts& lanes) {
    const Bytes16 w = load16(q);
    if (any_lane((w >= 0x80) | (w == 0))) return false;
    const Bytes16 first = load16(q + 1), second = load16(q + 2);  // the bytes after each lane
    const Bytes16 newline = w == '\n';
    const Bytes16 v = newline & (first == 'v');
    // Comparison results are all-ones lanes: subtracting one adds 1 where it holds.
    lanes.f -= newline & (first == 'f');
    lanes.v -= v & ((second == ' ') | (second == '\t'));
    lanes.vt -= v & (second == 't');
    lanes.vn -= v & (second == 'n');
    return true;
}

#if defined(__x86_64__) && defined(__GNUC__)
#define MMM_TEXT_SCAN_AVX2 1
/// count_ascii_block on 32 bytes at a time with AVX2, for as many blocks from `i` on as are all
/// ASCII without NUL and have their two following bytes before `n`: adds their line counts to
/// `c` and returns where it stopped. The counts are those of the 16-byte loop (the same
/// comparisons lane by lane), only fewer instructions per byte.
__attribute__((target("avx2"))) std::size_t count_ascii_run_avx2(const unsigned char* s, std::size_t i, std::size_t n,
                                                                 StatementCounts& c) {
    using Bytes32 = unsigned char __attribute__((vector_size(32)));
    Bytes32 v{}, vt{}, vn{}, f{};
    int blocks = 0;
    const auto flush = [&] {
        for (int k = 0; k < 32; ++k) c.v += v[k], c.vt += vt[k], c.vn += vn[k], c.f += f[k];
        v = vt = vn = f = Bytes32{};
        blocks = 0;
    };
    while (i + 34 <= n) {
        Bytes32 w, first, second;
        std::memcpy(&w, s + i, 32);
        const Bytes32 bad = (w >= 0x80) | (w == 0);
        std::uint64_t half[4];
        std::memcpy(half, &bad, sizeof half);
        if ((half[0] | half[1] | half[2] | half[3]) != 0) break;
        std::memcpy(&first, s + i + 1, 32);
        std::memcpy(&second, s + i + 2, 32);
        const Bytes32 newline = w == '\n';
        const Bytes32 is_v = newline & (first == 'v');
        f -= newline & (first == 'f');
        v -= is_v & ((second == ' ') | (second == '\t'));
        vt -= is_v & (second == 't');
        vn -= is_v & (second == 'n');
        i += 32;
        if (++blocks == 255) flush();
    }
    flush();
    return i;
}

/// AVX2 is used where the CPU has it, unless MMM_MAX_ISA caps below it: "avx2" and "avx512f"
/// allow it, any other value caps at baseline (the morph kernels' rule).
bool has_avx2() {
    static const bool has = [] {
        const char* cap = std::getenv("MMM_MAX_ISA");
        const bool allowed = cap == nullptr || std::strcmp(cap, "avx2") == 0 || std::strcmp(cap, "avx512f") == 0;
        return allowed && __builtin_cpu_supports("avx2");
    }();
    return has;
}
#endif

}  // namespace

std::size_t find_invalid_text(std::string_view text, StatementCounts* counts) {
    return find_invalid_text(text, counts, TextScanPath::widest);
}

std::size_t find_invalid_text(std::string_view text, StatementCounts* counts, TextScanPath path) {
    const auto* s = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t n = text.size();
    // Counted in locals (the byte pointer may alias anything, so counting through `counts`
    // would store and reload the counts at every line) and added at the end.
    StatementCounts c;
    LaneCounts lanes;
    const auto done = [&](std::size_t result) {
        lanes.flush(c);
        if (counts != nullptr) {
            counts->v += c.v, counts->vt += c.vt, counts->vn += c.vn, counts->f += c.f;
        }
        return result;
    };
    count_line_start(s, n, 0, c);
    std::size_t i = 0;
#ifndef MMM_TEXT_SCAN_AVX2
    (void)path;
#else
    const bool avx2 = path == TextScanPath::widest && has_avx2();
    std::size_t avx2_from = 0;  // after a block it declined, the loop below takes the next 32 bytes
#endif
    while (i < n) {
#ifdef MMM_TEXT_SCAN_AVX2
        if (avx2 && i >= avx2_from && i + 34 <= n) {
            const std::size_t stop = count_ascii_run_avx2(s, i, n, c);
            if (stop != i) {
                i = stop;
                continue;
            }
            avx2_from = i + 32;
        }
#endif
        // The common case, sixteen ASCII bytes at once (and the two after them, for the counts).
        if (i + 18 <= n && count_ascii_block(s + i, lanes)) {
            if (++lanes.blocks == 255) lanes.flush(c);
            i += 16;
            continue;
        }
        const unsigned byte = s[i];
        if (byte == 0) return done(i);
        if (byte < 0x80) {
            if (byte == '\n') count_line_start(s, n, i + 1, c);
            ++i;
            continue;
        }
        const std::size_t length = utf8_sequence_length(s, n, i);
        if (length == 0) return done(i);
        i += length;
    }
    return done(std::string_view::npos);
}

Location locate_offset(std::string_view text, std::size_t offset) {
    const core::TextPosition at = core::position_in_text(text, offset);
    return Location{at.line, at.column};
}

namespace {

/// How much of the text stays mapped after the check for the parse that reads it next. Only the
/// first window: keeping a big file's pages mapped through the parse would make them the peak of
/// the whole load (the pages of a 100 MB file outweigh every table of its parse), while mapping
/// them again from the page cache costs one minor fault per fault-around block (64 KiB), a few
/// per cent of the parse (tools/bench/loader-memory-results.md).
constexpr std::size_t k_keep_mapped = std::size_t{4} << 20;

/// find_invalid_text over `text` in windows of at most `window` bytes that end just after their
/// last '\n' (a line, hence a UTF-8 sequence, never spans two windows, and each window begins a
/// line, so the counts are those of one pass). The pages of each checked window past the first
/// k_keep_mapped bytes are handed back. A window without a '\n' (a line longer than the window)
/// is checked with the rest of the text in one go, which still stops at its first bad byte:
/// finding the window's end never reads ahead of the check.
std::size_t find_invalid_text_windowed(std::string_view text, StatementCounts* counts, core::InputFile& pages) {
    constexpr std::size_t window = std::size_t{4} << 20;
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t end = text.size();
        if (text.size() - begin > window) {
            const void* newline = ::memrchr(text.data() + begin, '\n', window);
            if (newline != nullptr) end = static_cast<std::size_t>(static_cast<const char*>(newline) - text.data()) + 1;
        }
        const std::size_t bad = find_invalid_text(text.substr(begin, end - begin), counts);
        if (bad != std::string_view::npos) return begin + bad;
        if (end > k_keep_mapped)
            pages.release_between(text.data() + std::max(begin, k_keep_mapped), text.data() + end);
        begin = end;
    }
    return std::string_view::npos;
}

}  // namespace

bool check_text_start(std::string_view& text, DiagSink& sink) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    if (text.size() >= 2 && ((byte(0) == 0xFE && byte(1) == 0xFF) || (byte(0) == 0xFF && byte(1) == 0xFE))) {
        sink.error(core::DiagCode::not_text, 1, 1, "UTF-16 text (byte-order mark); save the file as UTF-8");
        return false;
    }
    if (text.size() >= 3 && byte(0) == 0xEF && byte(1) == 0xBB && byte(2) == 0xBF) text.remove_prefix(3);
    return true;
}

void report_not_text(std::string_view text, std::size_t bad, DiagSink& sink) {
    const Location at = locate_offset(text, bad);
    sink.error(core::DiagCode::not_text, at.line, at.column,
               text[bad] == '\0' ? "NUL byte: this is not a text file (binary or UTF-16?)"
                                 : "invalid UTF-8 byte sequence");
}

bool check_text(std::string_view& text, DiagSink& sink, StatementCounts* counts, core::InputFile* pages) {
    return check_text_start(text, sink) && check_text_rest(text, sink, counts, pages);
}

bool check_text_rest(std::string_view text, DiagSink& sink, StatementCounts* counts, core::InputFile* pages) {
    const std::size_t bad = pages != nullptr ? find_invalid_text_windowed(text, counts, *pages)
                                             : find_invalid_text(text, counts);
    if (bad == std::string_view::npos) return true;
    report_not_text(text, bad, sink);
    return false;
}

}  // namespace mmm::loaders::detail

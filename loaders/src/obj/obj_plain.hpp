#pragma once
// Internal: the in-place reading of plain OBJ lines (`v`, `vt`, `vn` with plain numbers, `f` with
// well-formed, in-range corners), shared by the one-thread parse and the chunk workers of the
// parallel parse (obj_chunks.hpp). Each function only ever *declines* (returns nullptr / -1 /
// false) and never reports: a declined line goes to the general path, which says what is wrong.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/float_parse.hpp"
#include "mmm/core/byte_order.hpp"

namespace mmm::loaders::detail {

constexpr std::int32_t k_absent = -1;

/// One face corner as raw 0-based indices into the v / vt / vn lists.
struct CornerRef {
    std::int32_t v = k_absent, vt = k_absent, vn = k_absent;
};

/// How many v, vt and vn statements came before a line: what its face indices resolve against.
struct ListCounts {
    std::size_t v = 0, vt = 0, vn = 0;
    bool operator==(const ListCounts&) const = default;
};

/// Up to `most` plain numbers (parse_float_fast) from `p` to the line end, which `p` is left at
/// (its '\n' or the end of the text). -1 when the rest of the line is anything else: another
/// field, a comment, a backslash, more numbers, a number the fast path declines.
inline int plain_floats(const char*& p, const char* end, float* out, int most) {
    for (int n = 0;; ++n) {
        while (p != end && is_blank(*p)) ++p;
        if (p == end || *p == '\n') return n;
        if (n == most || !parse_float_fast(p, end, p, out[n])) return -1;
    }
}

/// Reads 1 to 7 decimal digits at `p`, followed by a non-digit, with one 8-byte load (the
/// caller guarantees 8 readable bytes): SWAR, eight bytes as the lanes of one 64-bit word.
/// False (p unchanged) when there is no digit or 8 digits or more.
[[gnu::always_inline]] inline bool short_digits(const char*& p, std::int64_t& value) {
    // The lanes below count from the first byte as the lowest: little-endian on any CPU.
    const std::uint64_t word = core::load_le<std::uint64_t>(p);
    // Byte b - '0' is 0..9 for a digit; a byte is not a digit when b - '0' wraps (b < '0')
    // or b + 0x46 reaches 0x80 (b > '9'). Borrows and carries only run towards the bytes
    // after the first non-digit, which are discarded.
    const std::uint64_t lanes = word - 0x3030303030303030ull;
    const std::uint64_t non_digit = (lanes | (word + 0x4646464646464646ull)) & 0x8080808080808080ull;
    if (non_digit == 0) return false;  // 8 digits or more: the caller's loop
    const int n = std::countr_zero(non_digit) >> 3;  // leading digits
    if (n == 0) return false;
    // Move the n digits to the top lanes (the empty lanes below become leading zeros), then
    // combine neighbours: pairs (x10), quads (x100), the eight (x10000).
    std::uint64_t x = lanes << (8 * (8 - n));
    x = (x * 10 + (x >> 8)) & 0x00FF00FF00FF00FFull;
    x = (x * 100 + (x >> 16)) & 0x0000FFFF0000FFFFull;
    x = (x * 10000 + (x >> 32)) & 0x00000000FFFFFFFFull;
    value = static_cast<std::int64_t>(x);
    p += n;
    return true;
}

/// One index of a corner in place: [-]digits, at most 10 digits, resolved against `count` (the
/// elements defined so far) and in range. False for anything else (the careful path then says
/// what is wrong).
[[gnu::always_inline]] inline bool index_fast(const char*& p, const char* end, std::size_t count, std::int32_t& out) {
    const bool negative = p != end && *p == '-';
    if (negative) ++p;
    const char* digits = p;
    std::int64_t value = 0;
    if (end - p >= 8 && short_digits(p, value)) {  // at most 7 digits, then a non-digit
        const std::int64_t resolved = negative ? static_cast<std::int64_t>(count) - value : value - 1;
        if (value == 0 || resolved < 0 || resolved >= static_cast<std::int64_t>(count)) return false;
        out = static_cast<std::int32_t>(resolved);
        return true;
    }
    const char* limit = end - p > 10 ? p + 10 : end;  // 10 digits cannot overflow int64
    for (; p != limit; ++p) {
        const unsigned digit = static_cast<unsigned char>(*p) - unsigned{'0'};
        if (digit > 9) break;
        value = value * 10 + digit;
    }
    if (p == digits || (p != end && static_cast<unsigned>(*p - '0') <= 9)) return false;
    const std::int64_t resolved = negative ? static_cast<std::int64_t>(count) - value : value - 1;
    if (value == 0 || resolved < 0 || resolved >= static_cast<std::int64_t>(count)) return false;
    out = static_cast<std::int32_t>(resolved);
    return true;
}

/// The corners of a face in one pass over its text (after the keyword), appended to `corners`,
/// when every corner is a well-formed v, v/t, v//n or v/t/n with valid indices and there are at
/// least 3: returns where the face ends (`end`, a '\n' or a '#'). nullptr for anything else,
/// with `corners` as it was. `seen(corner)` is called for each corner as it is read (a prefetch).
template <class Seen>
[[gnu::always_inline]] inline const char* read_plain_face(const char* p, const char* end, const ListCounts& counts,
                                                          std::vector<CornerRef>& corners, Seen seen) {
    const std::size_t first = corners.size();
    for (;;) {
        while (p != end && is_blank(*p)) ++p;
        if (p == end || *p == '\n' || *p == '#') break;
        CornerRef corner;
        bool ok = index_fast(p, end, counts.v, corner.v);
        if (ok && p != end && *p == '/') {
            ++p;
            if (p != end && *p == '/') {
                ok = index_fast(++p, end, counts.vn, corner.vn);  // v//n
            } else {
                ok = index_fast(p, end, counts.vt, corner.vt);    // v/t
                if (ok && p != end && *p == '/') ok = index_fast(++p, end, counts.vn, corner.vn);  // v/t/n
            }
        }
        if (!ok || (p != end && !is_blank(*p) && *p != '\n')) {
            corners.resize(first);
            return nullptr;
        }
        seen(corner);
        corners.push_back(corner);
    }
    if (corners.size() - first >= 3) return p;
    corners.resize(first);
    return nullptr;
}

}  // namespace mmm::loaders::detail

#pragma once
// Internal: the text machinery shared by the OBJ and MTL parsers. Lines, fields, numbers and a
// diagnostic sink that knows the file name. Nothing here allocates in proportion to a number
// read from the file.
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mmm/loaders/diagnostics.hpp"

namespace mmm::loaders::detail {

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// Where a byte of the current logical line came from in the file.
struct Location {
    int line = 0;
    int column = 0;
};

/// Collects diagnostics for one file. After `k_max_errors` errors the parser stops: a file of
/// garbage must not produce a diagnostic per line.
class DiagSink {
public:
    static constexpr int k_max_errors = 50;

    DiagSink(std::vector<Diagnostic>& out, std::string file) : out_(out), file_(std::move(file)) {}

    void error(DiagCode code, int line, int column, std::string message) {
        ++errors_;
        add(Severity::error, code, line, column, std::move(message));
    }
    void warning(DiagCode code, int line, int column, std::string message) {
        add(Severity::warning, code, line, column, std::move(message));
    }
    void error(DiagCode code, Location at, std::string message) { error(code, at.line, at.column, std::move(message)); }
    void warning(DiagCode code, Location at, std::string message) { warning(code, at.line, at.column, std::move(message)); }
    bool failed() const { return errors_ > 0; }
    bool must_stop() const { return errors_ >= k_max_errors; }
    const std::string& file() const { return file_; }

private:
    void add(Severity severity, DiagCode code, int line, int column, std::string message) {
        out_.push_back(Diagnostic{severity, code, SourceLoc{file_, line, column}, std::move(message)});
    }
    std::vector<Diagnostic>& out_;
    std::string file_;
    int errors_ = 0;
};

/// A warning that is reported once per file with the number of occurrences, located at the
/// first one (e.g. "12 faces with more than 3 vertices were triangulated, first at line 7").
struct OnceWarning {
    std::size_t count = 0;
    int line = 0;
    int column = 0;
    void note(Location at) {
        if (count++ == 0) {
            line = at.line;
            column = at.column;
        }
    }
};

/// Splits text into logical lines. Handles LF and CRLF endings, a final line without a newline
/// and `\` line continuation (the backslash becomes a space, so tokens never merge across the
/// break; comment lines are never continued). Columns are 1-based bytes of the physical line.
class LineCursor {
public:
    explicit LineCursor(std::string_view text) : rest_(text) {}
    /// A cursor over text that starts at physical line `first_line` of its file.
    LineCursor(std::string_view text, int first_line) : rest_(text), next_line_(first_line) {}

    /// The next logical line without its terminator, or false at the end of the text.
    bool next(std::string_view& line);

    /// The file position of `p`, which must point into (or one past) the last line returned.
    Location locate(const char* p) const;

    /// The physical line number of the first line of the last logical line.
    int line_number() const { return line_number_; }

    /// Where the cursor stands: the text not yet returned, and the number of its first line.
    const char* rest_begin() const { return rest_.data(); }
    int next_line_number() const { return next_line_; }

    /// Moves the cursor to `text`, whose first line is physical line `first_line` (keeps the
    /// join buffers, so restarting costs no allocation).
    void restart(std::string_view text, int first_line) {
        rest_ = text;
        next_line_ = first_line;
        joined_active_ = false;
    }

private:
    struct Segment {
        std::size_t offset;  // in joined_
        int line;
    };
    std::string_view rest_;
    int next_line_ = 1;
    int line_number_ = 0;
    const char* line_begin_ = nullptr;
    bool joined_active_ = false;
    std::string joined_;
    std::vector<Segment> segments_;
};

/// Clinger's fast path, done in float: parses `[-]digits[.digits][(e|E)[+-]digits]` at `p` when
/// the decimal significand (all digits, leading zeros ignored) is below 2^24 and the decimal
/// exponent e (after moving the point behind the last digit) satisfies |e| <= 10. Then
/// float(significand) is exact, 10^|e| is exact in float (5^10 < 2^24), and one IEEE float
/// multiply or divide gives the correctly rounded result, the very float std::from_chars returns.
/// (Going through double and then float would round twice and could differ.) The number must end
/// at a blank or `end`. Returns false, touching nothing, for anything else (a leading '+', more
/// digits, larger exponents, nan, malformed text): the caller then takes the general path.
inline bool parse_float_fast(const char* p, const char* end, const char*& stop, float& out) {
    constexpr std::uint32_t k_exact_limit = std::uint32_t{1} << 24;
    static constexpr float k_pow10[11] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
    const bool negative = p != end && *p == '-';
    p += negative ? 1 : 0;
    std::uint32_t significand = 0;
    int exponent = 0;
    const char* digits = p;
    for (; p != end && static_cast<unsigned>(*p - '0') <= 9; ++p) {
        significand = significand * 10 + static_cast<std::uint32_t>(*p - '0');
        if (significand >= k_exact_limit) return false;
    }
    bool any_digit = p != digits;
    if (p != end && *p == '.') {
        const char* fraction = ++p;
        for (; p != end && static_cast<unsigned>(*p - '0') <= 9; ++p) {
            significand = significand * 10 + static_cast<std::uint32_t>(*p - '0');
            if (significand >= k_exact_limit) return false;
            --exponent;
        }
        any_digit = any_digit || p != fraction;
    }
    if (!any_digit) return false;
    if (p != end && (*p == 'e' || *p == 'E')) {
        ++p;
        const bool exponent_negative = p != end && *p == '-';
        if (p != end && (*p == '-' || *p == '+')) ++p;
        const char* exponent_digits = p;
        int written = 0;
        for (; p != end && static_cast<unsigned>(*p - '0') <= 9; ++p) {
            written = written * 10 + (*p - '0');
            if (written > 100) return false;
        }
        if (p == exponent_digits) return false;
        exponent += exponent_negative ? -written : written;
    }
    if ((p != end && !is_blank(*p) && *p != '\n') || exponent < -10 || exponent > 10) return false;
    float value = static_cast<float>(significand);  // exact: below 2^24
    value = exponent < 0 ? value / k_pow10[-exponent] : value * k_pow10[exponent];
    out = negative ? -value : value;
    stop = p;
    return true;
}

enum class NumberStatus { ok, malformed, non_finite };

/// Splits a line into whitespace-separated fields. A `#` at the start of a field begins a comment
/// that runs to the end of the line.
class FieldCursor {
public:
    explicit FieldCursor(std::string_view line) : p_(line.data()), end_(line.data() + line.size()) {}

    /// The next field, or false when the line (before any comment) is exhausted.
    bool next(std::string_view& field) {
        skip_blanks();
        if (p_ == end_ || *p_ == '#') return false;
        const char* begin = p_;
        while (p_ != end_ && !is_blank(*p_)) ++p_;
        field = std::string_view(begin, static_cast<std::size_t>(p_ - begin));
        return true;
    }
    /// The next field parsed as a float. Returns false at the end of the line. `field` is set
    /// to the field either way, so callers can report it.
    bool next_float(std::string_view& field, float& value, NumberStatus& status) {
        skip_blanks();
        if (p_ == end_ || *p_ == '#') return false;
        // Fastest path: a short decimal, one correctly rounded float operation.
        if (const char* stop = nullptr; parse_float_fast(p_, end_, stop, value)) {
            field = std::string_view(p_, static_cast<std::size_t>(stop - p_));
            p_ = stop;
            status = NumberStatus::ok;
            return true;
        }
        return next_float_general(field, value, status);
    }

    /// Everything left before a comment, with surrounding blanks trimmed (names with spaces).
    std::string_view rest();
    bool at_end() {
        skip_blanks();
        return p_ == end_ || *p_ == '#';
    }
    const char* position() const { return p_; }
    const char* line_end() const { return end_; }

private:
    bool next_float_general(std::string_view& field, float& value, NumberStatus& status);
    void skip_blanks() {
        while (p_ != end_ && is_blank(*p_)) ++p_;
    }
    const char* p_;
    const char* end_;
};

/// Parses a whole field as a float, correctly rounded (std::from_chars, which libstdc++ 12
/// implements exactly). Accepts a leading '+', ".5", "1e-010", "-0". Values too small for a
/// float round to a signed zero, as correct rounding requires; too large is non_finite, as are
/// nan and inf.
NumberStatus parse_float(std::string_view field, float& out);

enum class IndexStatus { ok, malformed, too_large };

/// Parses `[+-]digits` as an OBJ index. Anything beyond +-2^31-1 is too_large; the value is
/// never used to size anything.
inline IndexStatus parse_index(std::string_view field, std::int64_t& out) {
    const char* p = field.data();
    const char* end = p + field.size();
    bool negative = false;
    if (p != end && (*p == '-' || *p == '+')) negative = *p++ == '-';
    if (p == end) return IndexStatus::malformed;
    std::int64_t value = 0;
    for (; p != end; ++p) {
        const unsigned digit = static_cast<unsigned char>(*p) - unsigned{'0'};
        if (digit > 9) return IndexStatus::malformed;
        if (value <= std::int64_t{0x7fffffff}) value = value * 10 + digit;  // saturates past 2^31
    }
    if (value > std::int64_t{0x7fffffff}) return IndexStatus::too_large;
    out = negative ? -value : value;
    return IndexStatus::ok;
}

/// Counts of the statements in a file, judged by the first two bytes of each line, used only to
/// reserve memory (never trusted: the arrays still grow if the guess is short).
struct StatementCounts {
    std::size_t v = 0, vt = 0, vn = 0, f = 0;
};

/// Byte offset of the first NUL or invalid UTF-8 sequence, or npos when the text is clean. In the
/// same pass, adds the lines that start with v, vt, vn and f to `counts` (when given).
std::size_t find_invalid_text(std::string_view text, StatementCounts* counts = nullptr);

/// The 1-based line and byte column of `offset` in `text` (slow; for error reports only).
Location locate_offset(std::string_view text, std::size_t offset);

/// Checks the start of a file: strips a UTF-8 byte-order mark, rejects UTF-16 and anything that
/// is not UTF-8 text. Returns false (after reporting not_text) when the text cannot be parsed.
/// `counts`, when given, gets the statement counts of find_invalid_text.
bool check_text(std::string_view& text, DiagSink& sink, StatementCounts* counts = nullptr);

/// "field" → "'field'" shortened to a readable length for messages.
std::string quote(std::string_view field);

/// Keyword comparison that ignores ASCII case (MTL keywords are written both ways: map_Kd,
/// map_kd, map_Bump).
bool equals_ignore_case(std::string_view a, std::string_view b);

}  // namespace mmm::loaders::detail

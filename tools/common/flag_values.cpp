// Flag values (flag_values.hpp).
#include "flag_values.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <system_error>

#include "mmm/loaders/float_chars.hpp"
#include "mmm/scene/spec.hpp"

namespace mmm::cli {

namespace {

/// One float at `p`, as from_chars reads it, except that a number too small for a float (a
/// denormal such as 1e-40 or 1e-320, which from_chars reports as out of range) is still a
/// number: it becomes the float nearest to it (a denormal or 0). `too_big` is set for a number
/// beyond the float range.
std::from_chars_result read_float(const char* p, const char* end, float& value, bool& too_big) {
    std::from_chars_result r = loaders::float_from_chars(p, end, value);
    if (r.ec != std::errc::result_out_of_range) return r;
    double wide = 0.0;
    std::from_chars_result w = loaders::float_from_chars(p, end, wide);
    if (w.ec == std::errc::result_out_of_range) {  // beyond double too: an exponent far out one way
        const std::string_view digits(p, static_cast<std::size_t>(w.ptr - p));
        const std::size_t e = digits.find_first_of("eE");
        const bool tiny = e != std::string_view::npos && e + 1 < digits.size() && digits[e + 1] == '-';
        if (!tiny) {
            too_big = true;
            return r;
        }
        value = digits.front() == '-' ? -0.0f : 0.0f;
        return {w.ptr, std::errc()};
    }
    if (w.ec != std::errc() || std::fabs(wide) > static_cast<double>(std::numeric_limits<float>::max())) {
        too_big = w.ec == std::errc();
        return r;
    }
    value = static_cast<float>(wide);
    return {w.ptr, std::errc()};
}

}  // namespace

bool parse_floats(std::string_view text, std::size_t n, float* out, std::string& error) {
    std::size_t count = 0;
    const char* p = text.data();
    const char* end = text.data() + text.size();
    bool too_big = false;
    for (;;) {
        float value = 0.0f;
        const auto [next, ec] = read_float(p, end, value, too_big);
        if (ec != std::errc() || !std::isfinite(value) || count == n) break;
        out[count++] = value;
        p = next;
        if (p == end) {
            if (count == n) return true;
            break;
        }
        if (*p != ',') break;
        ++p;
    }
    if (too_big) {
        error = "a number beyond the float range (about 3.4e38), got '" + std::string(text) + "'";
        return false;
    }
    error = n == 1 ? "expected a number, got '" + std::string(text) + "'"
                   : "expected " + std::to_string(n) + " comma-separated numbers, got '" + std::string(text) + "'";
    return false;
}

bool parse_size(std::string_view text, int& width, int& height, std::string& error) {
    const std::size_t x = text.find('x');
    int w = 0, h = 0;
    const char* end = text.data() + text.size();
    bool ok = x != std::string_view::npos;
    if (ok) {
        const auto rw = std::from_chars(text.data(), text.data() + x, w);
        const auto rh = std::from_chars(text.data() + x + 1, end, h);
        ok = rw.ec == std::errc() && rw.ptr == text.data() + x && rh.ec == std::errc() && rh.ptr == end;
    }
    if (!ok || w < 1 || h < 1 || w > 16384 || h > 16384) {
        error = "expected WIDTHxHEIGHT with each 1 to 16384, got '" + std::string(text) + "'";
        return false;
    }
    static_assert(std::int64_t{16384} * 16384 <= scene::k_max_pixels, "every size the sides allow can be drawn");
    width = w;
    height = h;
    return true;
}

float float_flag(const char* flag, const std::string& text, float lo, float hi) {
    float v = 0.0f;
    std::string error;
    if (!parse_floats(text, 1, &v, error)) throw UsageError{std::string(flag) + ": " + error};
    if (!(v >= lo && v <= hi)) {
        char range[96];
        std::snprintf(range, sizeof range, "must be between %g and %g", static_cast<double>(lo), static_cast<double>(hi));
        throw UsageError{std::string(flag) + ": " + range + ", got '" + text + "'"};
    }
    return v;
}

int int_flag(const char* flag, const std::string& text, int lo, int hi) {
    int v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) {
        throw UsageError{std::string(flag) + ": expected a whole number from " + std::to_string(lo) + " to " +
                         std::to_string(hi) + ", got '" + text + "'"};
    }
    return v;
}

glm::vec3 vec3_flag(const char* flag, const std::string& text) {
    glm::vec3 v(0.0f);
    std::string error;
    if (!parse_floats(text, 3, &v.x, error)) throw UsageError{std::string(flag) + ": " + error};
    return v;
}

}  // namespace mmm::cli

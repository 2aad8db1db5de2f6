// Image comparison: idiff's statistics, SSIM, and the amplified difference picture.
//
// The per-value rules follow OpenImageIO's ImageBufAlgo::compare (used by idiff), so that
// `mmm diff` and `idiff` agree on counts and on the maximum:
//  - the error of one channel value is |a - b| computed in float, then widened to double;
//  - a pixel counts once in over_fail (over_warn) if *any* of its channels exceeds the threshold;
//  - the maximum is replaced only by a strictly larger error, so its location is the first one
//    in scan order (row by row, then x, then channel);
//  - comparisons are written `!(e <= threshold)` so that a NaN counts as over every threshold.
#include "mmm/imagediff/imagediff.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

namespace mmm::imagediff {
namespace {

constexpr int k_channels = 4;

std::size_t pixel_index(const core::Image& image, int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x);
}

float channel_value(const core::Image& image, std::size_t pixel, int channel) {
    return image.rgba[pixel * k_channels + static_cast<std::size_t>(channel)];
}

/// A mask pixel means "ignore" when any colour channel is nonzero (alpha is 1 in files without
/// alpha, so it cannot carry the information).
bool is_masked(const core::Image* mask, std::size_t pixel) {
    if (mask == nullptr) return false;
    for (int c = 0; c < 3; ++c) {
        if (channel_value(*mask, pixel, c) != 0.0f) return true;
    }
    return false;
}

/// The error of one value exactly as ImageBufAlgo::compare computes it: a float subtraction.
double value_error(float a, float b) { return static_cast<double>(std::fabs(a - b)); }

/// idiff stores its thresholds as float; rounding ours the same way keeps a difference that
/// equals the threshold (say 1/255 given as 0.00392157) on the same side of it.
double as_idiff_threshold(double threshold) { return static_cast<double>(static_cast<float>(threshold)); }

/// Running sums of one comparison; kept apart so compare_images reads as the steps it takes.
struct Accumulator {
    double sum = 0.0;
    double sum_of_squares = 0.0;
    double peak = 1.0;  ///< PSNR's peak: 1, or the largest |value| when an HDR image exceeds it
};

/// The loader gives every image an alpha channel (1 when the file has none), but idiff averages
/// over the channels the files have. Alpha takes part only when some alpha value is not 1, so
/// that the mean and RMS of RGB files match idiff's (counts and maximum match either way).
int compared_channels(const core::Image& a, const core::Image& b) {
    for (std::size_t i = 3; i < a.rgba.size(); i += k_channels) {
        if (a.rgba[i] != 1.0f || b.rgba[i] != 1.0f) return 4;
    }
    return 3;
}

void compare_pixel(const core::Image& a, const core::Image& b, int x, int y, int channels, double fail,
                   double warn, Accumulator& acc, DiffStats& stats) {
    const std::size_t pixel = pixel_index(a, x, y);
    bool failed = false;
    bool warned = false;
    for (int c = 0; c < channels; ++c) {
        const float va = channel_value(a, pixel, c);
        const float vb = channel_value(b, pixel, c);
        const double error = value_error(va, vb);
        acc.sum += error;
        acc.sum_of_squares += error * error;
        acc.peak = std::max({acc.peak, static_cast<double>(std::fabs(va)), static_cast<double>(std::fabs(vb))});
        if (!(error <= stats.max_diff)) {
            stats.max_diff = error;
            stats.max_x = x;
            stats.max_y = y;
            stats.max_channel = c;
            stats.max_a = va;
            stats.max_b = vb;
        }
        failed = failed || !(error <= fail);
        warned = warned || !(error <= warn);
    }
    if (failed) ++stats.over_fail;
    if (warned) ++stats.over_warn;
}

/// idiff's decision (idiff.cpp in OpenImageIO 2.4): the percent limits are of the pixels
/// compared, and "more than" is strict, so --fail-percent 0 tolerates no pixel at all.
DiffVerdict decide(const DiffStats& stats, const DiffOptions& options) {
    const double pixels = static_cast<double>(stats.pixels);
    if (static_cast<double>(stats.over_fail) > options.fail_percent / 100.0 * pixels ||
        !(stats.max_diff <= options.hard_fail)) {
        return DiffVerdict::fail;
    }
    if (static_cast<double>(stats.over_warn) > options.warn_percent / 100.0 * pixels ||
        !(stats.max_diff <= options.hard_warn)) {
        return DiffVerdict::warn;
    }
    return DiffVerdict::pass;
}

// ---- SSIM --------------------------------------------------------------------------------

constexpr int k_ssim_window = 8;
constexpr int k_ssim_step = 4;

/// Rec. 709 luma weights on the stored values; SSIM is defined on one channel, and luminance
/// is where the eye sees structure.
std::vector<double> luminance(const core::Image& image) {
    const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = image.rgba[i * k_channels + 0];
        const double g = image.rgba[i * k_channels + 1];
        const double b = image.rgba[i * k_channels + 2];
        y[i] = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    }
    return y;
}

/// Window origins along one axis: every k_ssim_step pixels, plus one flush with the far edge
/// so that the last columns (rows) are covered too. One window of the whole size if shorter.
std::vector<int> window_origins(int size) {
    std::vector<int> origins;
    if (size <= k_ssim_window) return {0};
    for (int o = 0; o + k_ssim_window <= size; o += k_ssim_step) origins.push_back(o);
    if (origins.back() + k_ssim_window != size) origins.push_back(size - k_ssim_window);
    return origins;
}

struct Window {
    int x0, y0, w, h;
};

bool window_touches_mask(const core::Image* mask, const core::Image& image, const Window& win) {
    if (mask == nullptr) return false;
    for (int y = win.y0; y < win.y0 + win.h; ++y) {
        for (int x = win.x0; x < win.x0 + win.w; ++x) {
            if (is_masked(mask, pixel_index(image, x, y))) return true;
        }
    }
    return false;
}

/// SSIM of one window, Wang et al. 2004 eq. 13:
///   ((2 μa μb + C1)(2 σab + C2)) / ((μa² + μb² + C1)(σa² + σb² + C2))
/// with population (1/N) moments and uniform weights.
double window_ssim(const std::vector<double>& ya, const std::vector<double>& yb, int width, const Window& win) {
    constexpr double c1 = 0.01 * 0.01;
    constexpr double c2 = 0.03 * 0.03;
    double sa = 0.0, sb = 0.0, saa = 0.0, sbb = 0.0, sab = 0.0;
    for (int y = win.y0; y < win.y0 + win.h; ++y) {
        for (int x = win.x0; x < win.x0 + win.w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
            sa += ya[i];
            sb += yb[i];
            saa += ya[i] * ya[i];
            sbb += yb[i] * yb[i];
            sab += ya[i] * yb[i];
        }
    }
    const double n = static_cast<double>(win.w) * static_cast<double>(win.h);
    const double mean_a = sa / n;
    const double mean_b = sb / n;
    const double var_a = saa / n - mean_a * mean_a;
    const double var_b = sbb / n - mean_b * mean_b;
    const double cov = sab / n - mean_a * mean_b;
    return ((2.0 * mean_a * mean_b + c1) * (2.0 * cov + c2)) /
           ((mean_a * mean_a + mean_b * mean_b + c1) * (var_a + var_b + c2));
}

// ---- Difference picture --------------------------------------------------------------------

using Rgb = std::array<float, 3>;

/// Heat ramp for s in 0..1: dark blue (the smallest visible error), red, yellow, white.
Rgb heat(double s) {
    constexpr std::array<Rgb, 4> stops = {{{0.15f, 0.15f, 0.8f}, {1.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 1.0f}}};
    const double t = std::clamp(s, 0.0, 1.0) * static_cast<double>(stops.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
    const float f = static_cast<float>(t - static_cast<double>(i));
    Rgb out{};
    for (std::size_t c = 0; c < 3; ++c) out[c] = stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f;
    return out;
}

void put_pixel(core::Image& image, int x, int y, const Rgb& rgb) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    const std::size_t i = pixel_index(image, x, y) * k_channels;
    image.rgba[i + 0] = rgb[0];
    image.rgba[i + 1] = rgb[1];
    image.rgba[i + 2] = rgb[2];
    image.rgba[i + 3] = 1.0f;
}

/// A 3x5 pixel font for the characters a number needs; each glyph is 5 rows of 3 bits,
/// most significant bit on the left.
struct Glyph {
    char c;
    std::array<std::uint8_t, 5> rows;
};
constexpr std::array<Glyph, 15> k_font = {{
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
    {'e', {7, 4, 7, 4, 7}}, {'+', {0, 2, 7, 2, 0}}, {'/', {1, 1, 2, 4, 4}},
}};

/// Draws `text` with its top-left corner at (x, y), each font pixel `scale` pixels wide.
/// Returns the width drawn. Characters outside the font leave a blank.
int draw_text(core::Image& image, int x, int y, const std::string& text, int scale, const Rgb& colour) {
    int pen = x;
    for (const char ch : text) {
        for (const Glyph& g : k_font) {
            if (g.c != ch) continue;
            for (int row = 0; row < 5; ++row) {
                for (int col = 0; col < 3; ++col) {
                    if (((g.rows[static_cast<std::size_t>(row)] >> (2 - col)) & 1) == 0) continue;
                    for (int dy = 0; dy < scale; ++dy)
                        for (int dx = 0; dx < scale; ++dx) put_pixel(image, pen + col * scale + dx, y + row * scale + dy, colour);
                }
            }
        }
        pen += 4 * scale;
    }
    return pen - x;
}

int text_width(const std::string& text, int scale) { return static_cast<int>(text.size()) * 4 * scale; }

/// The legend strip below the picture: the ramp as a bar, "0" under its left end and the
/// full-scale value under its right end.
void draw_legend(core::Image& image, int top, double full_scale) {
    const int scale = image.width >= 128 ? 2 : 1;
    constexpr int bar_height = 6;
    const Rgb white = {1.0f, 1.0f, 1.0f};
    for (int x = 0; x < image.width; ++x) {
        const double s = image.width > 1 ? static_cast<double>(x) / static_cast<double>(image.width - 1) : 1.0;
        for (int y = top + 2; y < top + 2 + bar_height; ++y) put_pixel(image, x, y, heat(s));
    }
    const int text_top = top + 2 + bar_height + 2;
    draw_text(image, 1, text_top, "0", scale, white);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", full_scale);
    const std::string label = buffer;
    draw_text(image, image.width - text_width(label, scale), text_top, label, scale, white);
}

int legend_height(int width) { return 2 + 6 + 2 + 5 * (width >= 128 ? 2 : 1) + 2; }

double largest_channel_error(const core::Image& a, const core::Image& b, std::size_t pixel) {
    double e = 0.0;
    for (int c = 0; c < k_channels; ++c) e = std::max(e, value_error(channel_value(a, pixel, c), channel_value(b, pixel, c)));
    return e;
}

}  // namespace

const char* verdict_name(DiffVerdict verdict) {
    switch (verdict) {
        case DiffVerdict::pass: return "pass";
        case DiffVerdict::warn: return "warn";
        case DiffVerdict::fail: return "fail";
    }
    return "fail";
}

double DiffStats::over_fail_percent() const {
    return pixels == 0 ? 0.0 : 100.0 * static_cast<double>(over_fail) / static_cast<double>(pixels);
}

double DiffStats::over_warn_percent() const {
    return pixels == 0 ? 0.0 : 100.0 * static_cast<double>(over_warn) / static_cast<double>(pixels);
}

DiffStats compare_images(const core::Image& a, const core::Image& b, const DiffOptions& options,
                         const core::Image* mask) {
    assert(a.width == b.width && a.height == b.height);
    assert(mask == nullptr || (mask->width == a.width && mask->height == a.height));
    DiffStats stats;
    stats.width = a.width;
    stats.height = a.height;
    const double fail = as_idiff_threshold(options.fail);
    const double warn = as_idiff_threshold(options.warn);
    const int channels = compared_channels(a, b);
    Accumulator acc;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            if (is_masked(mask, pixel_index(a, x, y))) {
                ++stats.masked;
                continue;
            }
            ++stats.pixels;
            compare_pixel(a, b, x, y, channels, fail, warn, acc, stats);
        }
    }
    const double values = static_cast<double>(stats.pixels) * channels;
    if (values > 0.0) {
        stats.mean = acc.sum / values;
        stats.rms = std::sqrt(acc.sum_of_squares / values);
    }
    // PSNR = 20 log10(peak / RMS) (idiff's definition). log10 is libm's, which is fine here: it
    // only prints a number in a report, it never feeds a pixel.
    stats.psnr = stats.rms > 0.0 ? 20.0 * std::log10(acc.peak / stats.rms) : std::numeric_limits<double>::infinity();
    stats.ssim = ssim_luminance(a, b, mask);
    stats.verdict = decide(stats, options);
    return stats;
}

double ssim_luminance(const core::Image& a, const core::Image& b, const core::Image* mask) {
    if (a.width <= 0 || a.height <= 0) return 1.0;
    const std::vector<double> ya = luminance(a);
    const std::vector<double> yb = luminance(b);
    const std::vector<int> xs = window_origins(a.width);
    const std::vector<int> ys = window_origins(a.height);
    const int w = std::min(a.width, k_ssim_window);
    const int h = std::min(a.height, k_ssim_window);
    double sum = 0.0;
    std::size_t windows = 0;
    for (const int y0 : ys) {
        for (const int x0 : xs) {
            const Window win{x0, y0, w, h};
            if (window_touches_mask(mask, a, win)) continue;
            sum += window_ssim(ya, yb, a.width, win);
            ++windows;
        }
    }
    return windows == 0 ? 1.0 : sum / static_cast<double>(windows);
}

core::Image difference_image(const core::Image& a, const core::Image& b, const DiffImageOptions& options,
                                const core::Image* mask) {
    assert(a.width == b.width && a.height == b.height);
    const std::size_t n = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    double full_scale = options.full_scale;
    if (full_scale <= 0.0) {
        for (std::size_t i = 0; i < n; ++i)
            if (!is_masked(mask, i)) full_scale = std::max(full_scale, largest_channel_error(a, b, i));
    }
    core::Image out;
    out.width = a.width;
    out.height = a.height + (options.legend ? legend_height(a.width) : 0);
    out.rgba.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * k_channels, 0.0f);
    for (std::size_t i = 3; i < out.rgba.size(); i += k_channels) out.rgba[i] = 1.0f;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const std::size_t i = pixel_index(a, x, y);
            if (is_masked(mask, i)) {
                put_pixel(out, x, y, {0.5f, 0.5f, 0.5f});
                continue;
            }
            const double e = largest_channel_error(a, b, i);
            if (e > 0.0 || std::isnan(e)) put_pixel(out, x, y, heat(std::isnan(e) ? 1.0 : e / full_scale));
        }
    }
    if (options.legend) draw_legend(out, a.height, full_scale);
    return out;
}

std::string size_mismatch(const core::Image& a, const std::string& a_name, const core::Image& b,
                          const std::string& b_name) {
    if (a.width == b.width && a.height == b.height) return "";
    return a_name + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) + ", " + b_name + " is " +
           std::to_string(b.width) + "x" + std::to_string(b.height);
}

std::string format_number(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string stats_to_json(const DiffStats& stats) {
    // JSON has no infinity or NaN: identical images have an infinite PSNR, written as null.
    const auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::ordered_json j;
    j["width"] = stats.width;
    j["height"] = stats.height;
    j["pixels"] = stats.pixels;
    j["masked"] = stats.masked;
    j["over_fail"] = stats.over_fail;
    j["over_fail_percent"] = stats.over_fail_percent();
    j["over_warn"] = stats.over_warn;
    j["over_warn_percent"] = stats.over_warn_percent();
    j["max_diff"] = finite_or_null(stats.max_diff);
    j["max_at"] = {stats.max_x, stats.max_y, stats.max_channel};
    j["max_values"] = {finite_or_null(stats.max_a), finite_or_null(stats.max_b)};
    j["mean"] = finite_or_null(stats.mean);
    j["rms"] = finite_or_null(stats.rms);
    j["psnr"] = finite_or_null(stats.psnr);
    j["ssim"] = finite_or_null(stats.ssim);
    j["result"] = verdict_name(stats.verdict);
    return j.dump();
}

namespace {

/// A JSON number, or `fallback` for null (what stats_to_json writes for an infinite value).
template <typename T>
bool read_number(const nlohmann::json& j, const char* key, T& out, T fallback) {
    if (!j.contains(key)) return false;
    const nlohmann::json& v = j[key];
    if (v.is_null()) out = fallback;
    else if (v.is_number()) out = v.get<T>();
    else return false;
    return true;
}

}  // namespace

std::optional<DiffStats> stats_from_json(std::string_view text) {
    const nlohmann::json j = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    if (!j.is_object()) return std::nullopt;
    DiffStats s;
    const double inf = std::numeric_limits<double>::infinity();
    bool ok = read_number(j, "width", s.width, 0) && read_number(j, "height", s.height, 0) &&
              read_number(j, "pixels", s.pixels, std::uint64_t{0}) && read_number(j, "over_fail", s.over_fail, std::uint64_t{0}) &&
              read_number(j, "max_diff", s.max_diff, inf) && read_number(j, "mean", s.mean, inf) &&
              read_number(j, "rms", s.rms, inf) && read_number(j, "psnr", s.psnr, inf) && read_number(j, "ssim", s.ssim, 1.0);
    read_number(j, "masked", s.masked, std::uint64_t{0});
    read_number(j, "over_warn", s.over_warn, std::uint64_t{0});
    const nlohmann::json& at = j.value("max_at", nlohmann::json());
    ok = ok && at.is_array() && at.size() == 3 && at[0].is_number_integer() && at[1].is_number_integer() &&
         at[2].is_number_integer();
    if (!ok || s.width < 0 || s.height < 0) return std::nullopt;
    s.max_x = at[0].get<int>();
    s.max_y = at[1].get<int>();
    s.max_channel = at[2].get<int>() & 3;
    if (s.max_x < 0 || s.max_y < 0 || (s.width > 0 && s.max_x >= s.width) || (s.height > 0 && s.max_y >= s.height))
        return std::nullopt;
    const nlohmann::json& values = j.value("max_values", nlohmann::json());
    if (values.is_array() && values.size() == 2 && values[0].is_number() && values[1].is_number()) {
        s.max_a = values[0].get<float>();
        s.max_b = values[1].get<float>();
    }
    const std::string result = j.value("result", "");
    if (result == "pass") s.verdict = DiffVerdict::pass;
    else if (result == "warn") s.verdict = DiffVerdict::warn;
    else if (result == "fail") s.verdict = DiffVerdict::fail;
    else return std::nullopt;
    return s;
}

}  // namespace mmm::imagediff

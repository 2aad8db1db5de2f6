#pragma once
// mmm::imagediff — the image comparison `mmm diff` and `mmm golden` use, for any program:
// idiff-compatible per-channel statistics, SSIM, and a visible difference image. No file I/O,
// no printing.
//
// Values are compared as OpenImageIO's idiff compares them: as floats (8-bit files give v/255),
// channel by channel, the error of one value being |a - b| computed in float. Images come from
// imageio::read_image, so they are always RGBA (alpha 1 where the file has none).
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "mmm/core/image.hpp"

namespace mmm::imagediff {

/// Thresholds, with idiff's defaults and meanings (idiff -fail, -warn, -failpercent, ...).
struct DiffOptions {
    double fail = 1e-6;          ///< a pixel "fails" when some channel differs by more than this
    double warn = 1e-6;          ///< a pixel "warns" when some channel differs by more than this
    double fail_percent = 0.0;   ///< percent of compared pixels allowed to fail (0..100)
    double warn_percent = 0.0;   ///< percent of compared pixels allowed to warn
    double hard_fail = std::numeric_limits<double>::infinity();  ///< any single error above: fail
    double hard_warn = std::numeric_limits<double>::infinity();  ///< any single error above: warn
};

enum class DiffVerdict { pass, warn, fail };

/// "pass", "warn" or "fail".
const char* verdict_name(DiffVerdict verdict);

struct DiffStats {
    int width = 0;
    int height = 0;
    std::uint64_t pixels = 0;     ///< pixels compared (all of them minus the masked ones)
    std::uint64_t masked = 0;     ///< pixels the mask told us to ignore
    std::uint64_t over_fail = 0;  ///< pixels with some channel differing by more than `fail`
    std::uint64_t over_warn = 0;  ///< pixels with some channel differing by more than `warn`
    double max_diff = 0.0;        ///< the largest |a - b| of any channel of any compared pixel
    int max_x = 0, max_y = 0, max_channel = 0;  ///< where: the first such value in scan order
    float max_a = 0.0f, max_b = 0.0f;           ///< the two values there
    /// Mean |a - b| over every channel of every compared pixel. The channels are R, G, B, plus
    /// A when some alpha value of either image is not 1 (so RGB files give idiff's numbers).
    double mean = 0.0;
    double rms = 0.0;             ///< sqrt(mean (a - b)^2), same population
    double psnr = std::numeric_limits<double>::infinity();  ///< dB, 20 log10(peak / rms)
    double ssim = 1.0;            ///< mean SSIM of luminance, see ssim_luminance
    DiffVerdict verdict = DiffVerdict::pass;
    double over_fail_percent() const;
    double over_warn_percent() const;
};

/// Compares `a` and `b`, which must have the same size (the caller checks and reports).
/// `mask`, when not null and of the same size, marks pixels to ignore: a pixel is ignored when
/// any of the mask's R, G, B values is nonzero (alpha is not looked at, because files without
/// alpha read as alpha = 1). A mask of another size is a precondition violation.
///
/// The verdict follows idiff: fail when over_fail > fail_percent% of the compared pixels or
/// max_diff > hard_fail; else warn when over_warn > warn_percent% or max_diff > hard_warn.
[[nodiscard]] DiffStats compare_images(const core::Image& a, const core::Image& b,
                                       const DiffOptions& options = {},
                                       const core::Image* mask = nullptr);

/// Structural similarity (Wang, Bovik, Sheikh, Simoncelli, "Image quality assessment: from
/// error visibility to structural similarity", IEEE TIP 2004, eq. 13) of the luminance
/// Y = 0.2126 R + 0.7152 G + 0.0722 B (Rec. 709 weights applied to the stored values).
/// Windows are 8x8 pixels with uniform weights, placed every 4 pixels in x and y (overlapping by
/// half), C1 = (0.01)^2 and C2 = (0.03)^2 for a dynamic range of 1. The result is the mean over
/// all windows: 1 for identical images, near 0 when the structure is unrelated, negative when
/// anti-correlated. It is a perceptual hint, never a pass/fail criterion. Windows touching a
/// masked pixel are skipped; an image smaller than 8x8 is one window of its whole size; if every
/// window is masked the result is 1 (nothing was compared).
[[nodiscard]] double ssim_luminance(const core::Image& a, const core::Image& b,
                                    const core::Image* mask = nullptr);

/// How `difference_image` maps errors to colours.
struct DiffImageOptions {
    /// The error shown at full brightness. 0 = the largest error found (so any difference is
    /// visible, however small).
    double full_scale = 0.0;
    bool legend = true;  ///< append a colour-bar strip with the scale written in pixel digits
};

/// A picture of where and how much `a` and `b` differ: black where equal, and for every other
/// pixel its largest channel error e mapped through a heat ramp (dark blue, red, yellow, white)
/// at e / full_scale, so even a 1/255 error is plainly visible. Masked pixels are mid grey.
/// With `legend`, a strip below the image shows the ramp and the value at each end ("0" and
/// the full scale) drawn with a built-in 3x5 pixel font. Same size precondition as
/// compare_images.
[[nodiscard]] core::Image difference_image(const core::Image& a, const core::Image& b,
                                              const DiffImageOptions& options = {},
                                              const core::Image* mask = nullptr);

/// The stats as one JSON object with the keys pixels, masked, over_fail, over_fail_percent,
/// over_warn, max_diff, max_at ([x, y, channel]), max_values ([expected, actual] there), mean,
/// rms, psnr (null when infinite), ssim, result ("pass"/"warn"/"fail"), width, height.
[[nodiscard]] std::string stats_to_json(const DiffStats& stats);

/// The stats back from stats_to_json's object (as `mmm golden merge` reads a summary.json):
/// nothing when a key it needs is missing or of the wrong type, max_at lies outside the image,
/// or result is not a verdict. max_values may be missing (older writers): the values are 0.
[[nodiscard]] std::optional<DiffStats> stats_from_json(std::string_view text);

/// "" when `a` and `b` have the same size, else "a.png is 64x64, b.png is 32x32".
[[nodiscard]] std::string size_mismatch(const core::Image& a, const std::string& a_name,
                                        const core::Image& b, const std::string& b_name);

/// Shortest text that reads back as the same double ("0.00392157", "1e-06").
[[nodiscard]] std::string format_number(double value);

}  // namespace mmm::imagediff

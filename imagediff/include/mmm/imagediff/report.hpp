#pragma once
// The HTML report of failed image comparisons, written by `mmm golden check|compare|merge`,
// served by `mmm golden review` and written by the pytest plugin. The page is titled by what
// made it; the counts and an index of the failures come first; then for each failure its
// numbers, the tolerances it was held to with their reason, the command that accepts the new
// image, the expected, actual and difference images side by side, a swipe and a flip control,
// and a magnified crop around the worst pixel. One self-contained page (inline CSS and script,
// no network), images referenced by relative paths next to it.
#include <filesystem>
#include <string>
#include <vector>

#include "mmm/imagediff/imagediff.hpp"

namespace mmm::imagediff {

/// One scene in the report. Image paths are relative to the report's folder.
struct ReportEntry {
    std::string scene;
    std::string description;     ///< the scene's "description", may be empty
    std::string expected_image;  ///< empty when the reference is missing or unreadable
    std::string actual_image;    ///< empty when the scene could not be rendered
    std::string diff_image;      ///< empty unless both of the above exist and have the same size
    std::string reference_name;  ///< "expected.png" or "expected.exr"
    bool compared = false;       ///< `stats` holds a comparison
    DiffStats stats;
    std::string problem;         ///< why the scene failed when it was not a pixel difference
    std::string tolerance;       ///< the rule it was held to, e.g. "exact" or "fail 0.004, failpercent 0.1"
    std::string why;             ///< the reason the tolerances file gives for that rule; may be empty
    std::string accept_command;  ///< the shell command that makes the actual image the reference; may be empty
};

/// What the page says about the run that made it.
struct ReportPage {
    std::string made_by = "mmm golden check";  ///< the program that made the page: its title starts with it
    std::string what = "scenes";               ///< what was checked: "scenes", "images", "comparisons"
    std::string rule;                          ///< one sentence on how images are compared (may be empty)
    std::string actual_label = "actual";       ///< the caption of the image under test, e.g. "actual (this build)"
    int skipped = 0;                           ///< how many were not compared (tolerances said skip)
    /// Non-empty only on the page `mmm golden review` serves at /TOKEN/: each failure gets
    /// Accept and Reject buttons that POST `scene=NAME` to the relative URLs accept and reject,
    /// and the page a Done button that POSTs to done (so every request carries the token).
    std::string review_token;
};

/// The pixels a zoom shows around the worst pixel: a square of `k_zoom_pixels` on a side,
/// each enlarged `k_zoom_scale` times without smoothing (nearest neighbour).
inline constexpr int k_zoom_pixels = 15;
inline constexpr int k_zoom_scale = 12;

/// A scene that matched, shown in the contact sheet at the end of the page.
struct PassedEntry {
    std::string scene;
    std::string description;
    std::string image;  ///< relative to the report's folder
};

/// The page for `failures` out of `total` scenes checked, followed by a contact sheet of
/// `passed` (empty unless `mmm golden check --report-all`).
///
/// When loaded, an inline script checks that every <img> decoded (naturalWidth > 0) and writes
/// the outcome into the page: the element with id "image-check" gets the attributes
/// data-loaded and data-total and a sentence saying how many loaded, so both a reader and a
/// headless browser (`chromium --dump-dom`) can tell whether the report is complete.
[[nodiscard]] std::string report_html(const ReportPage& page, const std::vector<ReportEntry>& failures, int total,
                                      const std::vector<PassedEntry>& passed = {});
/// The same with ReportPage's defaults (a page made by `mmm golden check`).
[[nodiscard]] std::string report_html(const std::vector<ReportEntry>& failures, int total,
                                      const std::vector<PassedEntry>& passed = {});

/// The top-left corner of the zoom's square around (x, y) in a width x height image: centred
/// on the pixel, moved inwards at the borders (an image smaller than the square starts at 0).
struct ZoomOrigin {
    int x = 0;
    int y = 0;
};
[[nodiscard]] ZoomOrigin zoom_origin(int x, int y, int width, int height);

/// Escapes & < > " ' for HTML text and attribute values.
[[nodiscard]] std::string html_escape(const std::string& text);

}  // namespace mmm::imagediff

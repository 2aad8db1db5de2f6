#pragma once
// The HTML report `mmm golden check` writes when scenes fail: for each failing scene the
// expected, actual and difference images side by side, a swipe and a flip control between
// expected and actual, and the numbers. One self-contained page (inline CSS and script, no
// network), images referenced by relative paths next to it.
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
};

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
[[nodiscard]] std::string report_html(const std::vector<ReportEntry>& failures, int total,
                                      const std::vector<PassedEntry>& passed = {});

/// Escapes & < > " ' for HTML text and attribute values.
[[nodiscard]] std::string html_escape(const std::string& text);

}  // namespace mmm::imagediff

#pragma once
// The tolerances of a folder of reference images: `tolerances.json` beside them, read by
// `mmm golden check` (in the folder given by --golden-dir) and `mmm golden compare` (in
// EXPECTED_DIR). golden/README.md ("Your own suites") describes the format:
//
//   {"default": {"fail": 0.004, "failpercent": 0.1},
//    "images": {"sub/name.png": {"fail": 0.02, "why": "dithered sky"},
//               "broken.png": {"skip": "known bad, see the notes"}}}
//
// Keys of "images" are the reference images' paths relative to the folder, with '/'. A field
// an image does not give comes from "default", and one "default" does not give from the
// command's base (exact for `check`, idiff's defaults for `compare`).
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mmm/imagediff/imagediff.hpp"

namespace mmm::cli {

struct ImageTolerance {
    imagediff::DiffOptions options;
    bool skip = false;
    std::string skip_reason;  ///< the "skip" text: why the image is not compared
    std::string why;          ///< the "why" text: the reason for these thresholds (empty: none given)
};

/// The rule in one line, for the report: "exact (any differing value fails)", or
/// "fail 0.004, failpercent 0.1" (", hardfail X" when it is finite), or "skipped: REASON".
std::string describe_tolerance(const ImageTolerance& tolerance);

struct Tolerances {
    ImageTolerance defaults;
    std::map<std::string, ImageTolerance> images;
    /// The tolerance of the reference at `relative_path` (its own entry, else the default).
    const ImageTolerance& of(const std::string& relative_path) const;
};

struct TolerancesResult {
    Tolerances tolerances;
    /// "FILE:LINE:COL: error: MESSAGE [invalid-tolerances]" lines; empty when the file was read.
    std::vector<std::string> errors;
    bool ok() const { return errors.empty(); }
};

inline constexpr const char* k_tolerances_file = "tolerances.json";

/// Parses the text of a tolerances file. `known_images` are every reference of the suite (not
/// only those selected), so an "images" key naming none of them is reported as a typo.
TolerancesResult parse_tolerances(std::string_view text, const std::string& file_name,
                                  const imagediff::DiffOptions& base, const std::vector<std::string>& known_images);

/// Reads `dir`/tolerances.json; when there is none, every image gets `base`.
TolerancesResult read_tolerances(const std::filesystem::path& dir, const imagediff::DiffOptions& base,
                                 const std::vector<std::string>& known_images);

}  // namespace mmm::cli

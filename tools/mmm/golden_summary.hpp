#pragma once
// summary.json: every comparison of one `mmm golden check|compare` run, written into its report
// folder whenever the report is written or --junit is given (a CI shard: passing or not), so
// `mmm golden merge` can join the shards of a suite.
// The shape is the pytest plugin's (python/mmm/pytest_plugin.py), so merge reads both:
//
//   {"written_by": "mmm golden check", "suite": "mmm golden check", "shard": "2/3" | null,
//    "comparisons": [{"name": "tri", "test": "tri/expected.png", "status": "failed",
//                     "reference": "golden/tri/expected.png", "problem": "..." | null,
//                     "problem_in_report": false, "images": {"actual": "tri/..._actual.png", ...},
//                     "numbers": {stats_to_json} | null, "tolerance": "exact (...)", "why": "",
//                     "accept": "mmm golden update tri"}, ...],
//    "written": ["tri/expected_png_actual.png", ...]}
//
// status is "passed", "failed" or "skipped"; images are relative to the report folder.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mmm/imagediff/imagediff.hpp"
#include "mmm/imagediff/report.hpp"

namespace mmm::cli::golden {

inline constexpr const char* k_summary_file = "summary.json";

struct SummaryComparison {
    std::string name;       ///< the scene (check) or the image's path (compare); the pytest check's name
    std::string test;       ///< what was compared: "scene/expected.png"; the pytest test's id
    std::string status;     ///< "passed", "failed", "skipped"
    std::string reference;  ///< the reference file's path
    std::string problem;    ///< failed: what went wrong (empty for a plain pixel difference)
    std::map<std::string, std::string> images;  ///< "actual", "expected", "diff" -> path in the report folder
    std::optional<imagediff::DiffStats> numbers;
    std::string tolerance, why, accept;
};

/// One comparison from a report entry of a failure (its images, numbers and problem).
SummaryComparison failed_comparison(const imagediff::ReportEntry& entry, const std::string& test,
                                    const std::string& reference);

/// The report entry of a failed comparison (for merge's page and review's).
imagediff::ReportEntry report_entry(const SummaryComparison& comparison);

/// The document (pretty-printed, UTF-8; JSON has no infinity: an infinite PSNR is null).
std::string summary_json(const std::string& written_by, const std::string& shard,
                         const std::vector<SummaryComparison>& comparisons);

/// Writes REPORT_DIR/summary.json atomically (creating the folder); false after printing why not.
bool write_summary(const std::filesystem::path& report_dir, const std::string& written_by, const std::string& shard,
                   const std::vector<SummaryComparison>& comparisons);

}  // namespace mmm::cli::golden

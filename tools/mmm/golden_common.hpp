#pragma once
// What `mmm golden check` (golden.cpp) and `mmm golden compare` (golden_compare.cpp) share:
// the failure summaries, the HTML report page and the --shard/--junit plumbing.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "golden_junit.hpp"
#include "golden_shard.hpp"
#include "mmm/imagediff/imagediff.hpp"
#include "mmm/imagediff/report.hpp"

namespace mmm::cli::golden {

/// `mmm golden compare EXPECTED_DIR ACTUAL_DIR`.
struct CompareArgs {
    std::filesystem::path expected_dir;
    std::filesystem::path actual_dir;
    std::filesystem::path report_dir = "golden-report";
    std::filesystem::path junit;  ///< empty: none
    std::optional<Shard> shard;
    std::optional<int> png_compression;
};
int run_compare(const CompareArgs& args);

/// Thresholds 0: any value that differs at all counts.
imagediff::DiffOptions exact();
/// True for exact()'s failing rule (what mmm's own goldens use): the exact summary applies.
bool is_exact(const imagediff::DiffOptions& options);
/// "3 pixels differ (0.0046%), max 0.0039 (1/255) at (4, 10, R)".
std::string exact_summary(const imagediff::DiffStats& stats);
/// "12 pixels (0.0183%) over fail 0.004 (allowed 0%), max 0.0392 (10/255) at (3, 4, R)",
/// plus ", over hardfail X" when the maximum broke it.
std::string tolerance_summary(const imagediff::DiffStats& stats, const imagediff::DiffOptions& options);

/// Writes REPORT_DIR/index.html (printing "golden: report: ABSOLUTE_PATH", or the error to
/// stderr). Returns the error, empty on success.
std::string write_report_page(const std::filesystem::path& report_dir, const imagediff::ReportPage& page,
                              const std::vector<imagediff::ReportEntry>& failures, int total,
                              const std::vector<imagediff::PassedEntry>& passed);

/// "K/N", or "" without a shard.
std::string shard_text(const std::optional<Shard>& shard);

/// Applies --shard to `names` and prints "golden: shard K/N: M of T WHAT" (nothing without one),
/// and a [shard-empty] warning on stderr when the shard holds none of them.
std::vector<std::string> apply_shard(const std::vector<std::string>& names, const std::optional<Shard>& shard,
                                     const char* what);

/// Why `junit` cannot be written (checked before the work), printed as "mmm golden: error: ...";
/// false then. True when it is empty or writable. A JUnit file directly inside `report_dir`
/// (a shard's results folder, for `mmm golden merge`) gets that folder made first.
bool junit_target_ok(const std::filesystem::path& junit, const std::filesystem::path& report_dir);
/// Writes the JUnit file when one was asked for; false after printing why it failed.
bool write_junit_file(const std::filesystem::path& junit, const std::string& suite, const std::vector<JunitCase>& cases);

}  // namespace mmm::cli::golden

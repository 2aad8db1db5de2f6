#pragma once
// Reading a results folder's summary.json (golden_summary.hpp's shape, or the pytest plugin's):
// what `mmm golden merge` joins and `mmm golden review` serves.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "golden_summary.hpp"

namespace mmm::cli::golden {

struct ResultsSummary {
    std::filesystem::path path;  ///< DIR/summary.json
    std::string written_by;
    std::vector<SummaryComparison> comparisons;  ///< images checked: relative, inside DIR, present
    /// How many distinct names (scenes) the comparisons cover.
    int names() const {
        std::set<std::string> distinct;
        for (const SummaryComparison& c : comparisons) distinct.insert(c.name);
        return static_cast<int>(distinct.size());
    }
};

/// DIR/summary.json, checked as merge checks it; nothing after printing the error
/// ("FILE:LINE:COL: error: ... [invalid-results]", or [file-unreadable]).
std::optional<ResultsSummary> read_results_summary(const std::filesystem::path& dir);

}  // namespace mmm::cli::golden

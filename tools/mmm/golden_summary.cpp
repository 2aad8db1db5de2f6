// See golden_summary.hpp.
#include "golden_summary.hpp"

#include <set>
#include <system_error>

#include <nlohmann/json.hpp>

#include "messages.hpp"
#include "mmm/core/output.hpp"

namespace mmm::cli::golden {

namespace fs = std::filesystem;
using ordered_json = nlohmann::ordered_json;

SummaryComparison failed_comparison(const imagediff::ReportEntry& e, const std::string& test, const std::string& reference) {
    SummaryComparison c;
    c.name = e.scene;
    c.test = test;
    c.status = "failed";
    c.reference = reference;
    c.problem = e.problem;
    if (!e.actual_image.empty()) c.images["actual"] = e.actual_image;
    if (!e.expected_image.empty()) c.images["expected"] = e.expected_image;
    if (!e.diff_image.empty()) c.images["diff"] = e.diff_image;
    if (e.compared) c.numbers = e.stats;
    c.tolerance = e.tolerance;
    c.why = e.why;
    c.accept = e.accept_command;
    return c;
}

imagediff::ReportEntry report_entry(const SummaryComparison& c) {
    imagediff::ReportEntry e;
    e.scene = c.name;
    e.description = c.test == c.name ? "" : c.test;
    e.reference_name = c.reference.empty() ? fs::path(c.test).filename().string() : fs::path(c.reference).filename().string();
    e.actual_image = c.images.count("actual") ? c.images.at("actual") : "";
    e.expected_image = c.images.count("expected") ? c.images.at("expected") : "";
    e.diff_image = c.images.count("diff") ? c.images.at("diff") : "";
    e.compared = c.numbers.has_value();
    if (c.numbers) e.stats = *c.numbers;
    e.problem = c.problem;
    e.tolerance = c.tolerance;
    e.why = c.why;
    e.accept_command = c.accept;
    return e;
}

namespace {

ordered_json or_null(const std::string& text) { return text.empty() ? ordered_json(nullptr) : ordered_json(text); }

ordered_json comparison_json(const SummaryComparison& c) {
    ordered_json j;
    j["name"] = c.name;
    j["test"] = c.test;
    j["status"] = c.status;
    j["reference"] = or_null(c.reference);
    j["problem"] = or_null(c.problem);
    j["problem_in_report"] = !c.problem.empty();
    j["images"] = ordered_json::object();
    for (const auto& [kind, path] : c.images) j["images"][kind] = path;
    j["numbers"] = c.numbers ? ordered_json::parse(imagediff::stats_to_json(*c.numbers)) : ordered_json(nullptr);
    j["tolerance"] = c.tolerance;
    j["why"] = c.why;
    j["accept"] = c.accept;
    return j;
}

}  // namespace

std::string summary_json(const std::string& written_by, const std::string& shard,
                         const std::vector<SummaryComparison>& comparisons) {
    ordered_json j;
    j["written_by"] = written_by;
    j["suite"] = written_by;
    j["shard"] = or_null(shard);
    j["comparisons"] = ordered_json::array();
    std::set<std::string> written;
    for (const SummaryComparison& c : comparisons) {
        j["comparisons"].push_back(comparison_json(c));
        for (const auto& [kind, path] : c.images) written.insert(path);
    }
    j["written"] = written;
    // Names come from folder names and files: bytes that are not UTF-8 become U+FFFD.
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

bool write_summary(const fs::path& report_dir, const std::string& written_by, const std::string& shard,
                   const std::vector<SummaryComparison>& comparisons) {
    std::error_code ec;
    fs::create_directories(report_dir, ec);
    const fs::path path = report_dir / k_summary_file;
    const std::string error = core::write_file_atomically(path, summary_json(written_by, shard, comparisons));
    if (error.empty()) return true;
    print_error(path.string(), core::DiagCode::output_unwritable, error);
    return false;
}

}  // namespace mmm::cli::golden

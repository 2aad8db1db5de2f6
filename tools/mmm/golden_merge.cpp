// `mmm golden merge DIR... [-o OUT]`: the results folders of N shards (`mmm golden check|compare
// --shard K/N --report-dir DIR --junit DIR/junit.xml`, or N pytest jobs with the plugin's
// results folder and `--junitxml`) joined into one report page, one summary.json and one JUnit
// file. Every input is read and checked before anything is written, so inconsistent inputs
// (a comparison in two folders, a missing summary, JUnit file or image, malformed JSON or XML)
// exit 2 leaving OUT as it was; an empty folder is a [shard-empty] warning.
#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "golden_common.hpp"
#include "golden_results.hpp"
#include "golden_summary.hpp"
#include "messages.hpp"
#include "mmm/core/file_io.hpp"
#include "mmm/core/output.hpp"
#include "mmm/core/text_position.hpp"

namespace mmm::cli {
namespace {

namespace fs = std::filesystem;
using golden::SummaryComparison;
using json = nlohmann::json;

constexpr std::uint64_t k_max_input_bytes = 256ull << 20;  // a summary or JUnit file; far above any real one

struct Failure {};  // thrown after a Problem was printed: the merge stops, nothing is written

[[noreturn]] void fail(const fs::path& file, core::TextPosition at, core::DiagCode code, const std::string& message) {
    core::Diagnostic d;
    d.code = code;
    d.where = {file.string(), at.line, at.line > 0 ? at.column : 0};
    d.message = message;
    std::fprintf(stderr, "%s\n", core::format_diagnostic(d).c_str());
    throw Failure{};
}

std::string read_input(const fs::path& path) {
    std::string bytes, message;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        fail(path, {}, core::DiagCode::file_unreadable,
             "not found: each results folder needs the summary.json and the JUnit file (*.xml) that mmm golden "
             "check|compare (--report-dir DIR --junit DIR/junit.xml) or the pytest plugin (--mmm-results-always "
             "--junitxml) write");
    }
    if (core::read_whole_file(path, k_max_input_bytes, bytes, message) != core::ReadStatus::ok)
        fail(path, {}, core::DiagCode::file_unreadable, message);
    return bytes;
}

/// One results folder as read.
struct ResultsFolder {
    fs::path dir;
    fs::path summary_path;
    std::string summary_text;
    std::string written_by;
    std::vector<SummaryComparison> comparisons;
    std::vector<JunitSuite> suites;
    std::vector<fs::path> junit_files;
};

/// Where `needle` first occurs in `text` (the place of a comparison in its summary.json:
/// nlohmann's tree keeps no positions), else no place.
core::TextPosition position_of(const std::string& text, const std::string& needle) {
    const std::size_t at = text.find(needle);
    return at == std::string::npos ? core::TextPosition{} : core::position_in_text(text, at);
}

std::string string_field(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

/// A path from a summary's "images": relative, inside the folder, a file that is there.
std::string checked_image(const ResultsFolder& folder, const json& value, core::TextPosition at) {
    if (!value.is_string()) fail(folder.summary_path, at, core::DiagCode::invalid_results, "an image path must be a string");
    const std::string rel = value.get<std::string>();
    const fs::path path(rel);
    const bool escapes = std::any_of(path.begin(), path.end(), [](const fs::path& part) { return part == ".."; });
    if (rel.empty() || path.is_absolute() || escapes)
        fail(folder.summary_path, at, core::DiagCode::invalid_results,
             "image path '" + rel + "' must stay inside the results folder");
    std::error_code ec;
    if (!fs::is_regular_file(folder.dir / path, ec))
        fail(folder.summary_path, at, core::DiagCode::file_unreadable,
             "lists " + rel + ", which is not in " + folder.dir.string());
    return rel;
}

SummaryComparison read_comparison(const ResultsFolder& folder, const json& c) {
    const core::TextPosition at = c.is_object() && c.contains("name") && c["name"].is_string()
                                      ? position_of(folder.summary_text, "\"name\": " + json(c["name"]).dump())
                                      : core::TextPosition{};
    if (!c.is_object() || !c.contains("name") || !c["name"].is_string() || !c.contains("status") ||
        !c["status"].is_string())
        fail(folder.summary_path, at, core::DiagCode::invalid_results,
             "each of \"comparisons\" must be an object with the strings \"name\" and \"status\"");
    SummaryComparison out;
    out.name = c["name"];
    out.test = string_field(c, "test");
    out.status = c["status"];
    out.reference = string_field(c, "reference");
    if (c.value("problem_in_report", false) || out.status == "skipped") out.problem = string_field(c, "problem");
    out.tolerance = string_field(c, "tolerance");
    out.why = string_field(c, "why");
    out.accept = string_field(c, "accept");
    if (c.contains("images")) {
        if (!c["images"].is_object()) fail(folder.summary_path, at, core::DiagCode::invalid_results, "\"images\" must be an object");
        for (const auto& [kind, value] : c["images"].items()) out.images[kind] = checked_image(folder, value, at);
    }
    if (c.contains("numbers") && !c["numbers"].is_null()) {
        out.numbers = imagediff::stats_from_json(c["numbers"].dump());
        if (!out.numbers)
            fail(folder.summary_path, at, core::DiagCode::invalid_results,
                 "\"numbers\" is not the object mmm.diff writes (width, height, pixels, max_at, ...)");
    }
    return out;
}

void read_summary(ResultsFolder& folder) {
    folder.summary_path = folder.dir / golden::k_summary_file;
    folder.summary_text = read_input(folder.summary_path);
    const std::string& text = folder.summary_text;
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        fail(folder.summary_path, core::position_in_text(text, e.byte > 0 ? e.byte - 1 : 0),
             core::DiagCode::invalid_results, "invalid JSON: " + what);
    } catch (const json::exception& e) {
        fail(folder.summary_path, {}, core::DiagCode::invalid_results, std::string("invalid JSON: ") + e.what());
    }
    if (!root.is_object() || !root.contains("comparisons") || !root["comparisons"].is_array() ||
        string_field(root, "written_by").empty())
        fail(folder.summary_path, {1, 1}, core::DiagCode::invalid_results,
             "not a results summary: an object with \"written_by\" and a \"comparisons\" array is expected");
    folder.written_by = root["written_by"];
    for (const json& c : root["comparisons"]) folder.comparisons.push_back(read_comparison(folder, c));
}

core::TextPosition node_position(const std::string& text, const pugi::xml_node& node) {
    const std::ptrdiff_t offset = node.offset_debug();
    return offset < 0 ? core::TextPosition{} : core::position_in_text(text, static_cast<std::size_t>(offset));
}

JunitCase read_case(const pugi::xml_node& node) {
    JunitCase c{node.attribute("name").value(), JunitCase::Outcome::passed, "", "", node.attribute("classname").value()};
    // pytest writes <error> for a test that broke outside its assertions: a failure here too.
    for (const char* failed : {"failure", "error"}) {
        if (const pugi::xml_node f = node.child(failed)) {
            c.outcome = JunitCase::Outcome::failed;
            c.message = f.attribute("message").value();
            c.details = f.child_value();
            return c;
        }
    }
    if (const pugi::xml_node s = node.child("skipped")) {
        c.outcome = JunitCase::Outcome::skipped;
        c.message = s.attribute("message").value();
    }
    return c;
}

void read_junit(ResultsFolder& folder, const fs::path& path) {
    const std::string text = read_input(path);
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed)
        fail(path, core::position_in_text(text, static_cast<std::size_t>(std::max<std::ptrdiff_t>(parsed.offset, 0))),
             core::DiagCode::invalid_results, std::string("invalid XML: ") + parsed.description());
    const pugi::xml_node root = doc.document_element();
    std::vector<pugi::xml_node> suites;
    if (std::string(root.name()) == "testsuite") suites.push_back(root);
    else if (std::string(root.name()) == "testsuites")
        for (const pugi::xml_node s : root.children("testsuite")) suites.push_back(s);
    else
        fail(path, node_position(text, root), core::DiagCode::invalid_results,
             "not a JUnit file: the root element is <" + std::string(root.name()) + ">, not <testsuite> or <testsuites>");
    for (const pugi::xml_node& s : suites) {
        JunitSuite suite{s.attribute("name").value(), {}};
        for (const pugi::xml_node c : s.children("testcase")) {
            if (c.attribute("name").empty())
                fail(path, node_position(text, c), core::DiagCode::invalid_results, "a <testcase> without a name");
            suite.cases.push_back(read_case(c));
        }
        folder.suites.push_back(std::move(suite));
    }
}

ResultsFolder read_folder(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        fail(dir, {}, fs::exists(dir, ec) ? core::DiagCode::wrong_format : core::DiagCode::file_unreadable,
             fs::exists(dir, ec) ? "is not a folder (merge takes the results folders of the shards)" : "not found");
    ResultsFolder folder;
    folder.dir = dir;
    read_summary(folder);
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
        if (e.path().extension() == ".xml" && e.is_regular_file(ec)) folder.junit_files.push_back(e.path());
    std::sort(folder.junit_files.begin(), folder.junit_files.end());
    if (folder.junit_files.empty())
        fail(dir, {}, core::DiagCode::file_unreadable,
             "no JUnit file (*.xml) in it: run the shard with --junit DIR/junit.xml (pytest: --junitxml)");
    for (const fs::path& junit : folder.junit_files) read_junit(folder, junit);
    return folder;
}

/// The same comparison, JUnit case or image file in two folders is an error, at its second place.
void check_no_overlap(const std::vector<ResultsFolder>& folders) {
    std::map<std::string, fs::path> comparisons, cases, images;
    for (const ResultsFolder& f : folders) {
        for (const SummaryComparison& c : f.comparisons) {
            const std::string key = c.name + "\n" + c.test;
            if (const auto [it, fresh] = comparisons.emplace(key, f.summary_path); !fresh)
                fail(f.summary_path, position_of(f.summary_text, "\"name\": " + json(c.name).dump()),
                     core::DiagCode::results_conflict,
                     (c.test.empty() ? c.name : c.test) + " is also in " + it->second.string() +
                         ": each scene belongs to one shard (the same --shard N for every job?)");
            for (const auto& [kind, rel] : c.images)
                if (const auto [it, fresh] = images.emplace(rel, f.summary_path); !fresh)
                    fail(f.summary_path, position_of(f.summary_text, json(rel).dump()), core::DiagCode::results_conflict,
                         "image " + rel + " is also in " + it->second.string());
        }
        for (const JunitSuite& s : f.suites)
            for (const JunitCase& c : s.cases)
                if (const auto [it, fresh] = cases.emplace(s.name + "\n" + c.classname + "\n" + c.name, f.dir); !fresh)
                    fail(f.junit_files.front(), {}, core::DiagCode::results_conflict,
                         "test case " + c.name + " of suite '" + s.name + "' is also in " + it->second.string());
    }
}

void warn_if_empty(const ResultsFolder& f) {
    std::size_t cases = 0;
    for (const JunitSuite& s : f.suites) cases += s.cases.size();
    if (!f.comparisons.empty() && cases != 0) return;
    std::fflush(stdout);
    print_warning(f.dir.string(), core::DiagCode::shard_empty,
                  "no comparison in it (" + std::to_string(f.comparisons.size()) + " in summary.json, " +
                      std::to_string(cases) + " JUnit test cases): a shard that checked nothing");
}

std::vector<JunitSuite> merged_suites(const std::vector<ResultsFolder>& folders) {
    std::map<std::string, std::vector<JunitCase>> by_name;
    for (const ResultsFolder& f : folders) {
        for (const JunitSuite& s : f.suites) {
            std::vector<JunitCase>& cases = by_name[s.name];
            for (JunitCase c : s.cases) {
                if (c.classname == s.name) c.classname.clear();  // written as the suite's name again
                cases.push_back(std::move(c));
            }
        }
    }
    std::vector<JunitSuite> suites;
    for (auto& [name, cases] : by_name) {
        // One order whatever the shards: an unsharded run lists its scenes sorted by name.
        std::stable_sort(cases.begin(), cases.end(), [](const JunitCase& a, const JunitCase& b) {
            return a.classname != b.classname ? a.classname < b.classname : a.name < b.name;
        });
        suites.push_back({name, std::move(cases)});
    }
    return suites;
}

struct MergeArgs {
    std::vector<fs::path> dirs;
    fs::path out = "golden-merged";
};

/// The page: one entry per failed comparison; counted by name (a scene with a PNG and an EXR
/// reference is one scene, as check counts it).
std::string merged_page(const std::vector<ResultsFolder>& folders,
                        const std::vector<SummaryComparison>& all, std::size_t& failed_names) {
    std::set<std::string> writers;
    for (const ResultsFolder& f : folders) writers.insert(f.written_by);
    imagediff::ReportPage page;
    page.made_by = "mmm golden merge";
    page.what = writers == std::set<std::string>{"mmm golden check"}     ? "scenes"
                : writers == std::set<std::string>{"mmm golden compare"} ? "images"
                                                                          : "comparisons";
    std::string from;
    for (const std::string& w : writers) from += (from.empty() ? "" : ", ") + w;
    page.rule = "Merged from " + std::to_string(folders.size()) + " results folders written by " + from +
                "; each failure keeps the tolerance it was held to and the command that accepts it.";
    page.actual_label = "actual";
    std::set<std::string> names, failed, not_skipped;
    std::vector<imagediff::ReportEntry> failures;
    std::vector<imagediff::PassedEntry> passed;
    for (const SummaryComparison& c : all) {
        names.insert(c.name);
        if (c.status != "skipped") not_skipped.insert(c.name);
        if (c.status == "failed") {
            failed.insert(c.name);
            failures.push_back(golden::report_entry(c));
        } else if (c.status == "passed" && c.images.count("actual")) {
            passed.push_back({c.name, c.test, c.images.at("actual")});
        }
    }
    page.skipped = static_cast<int>(names.size() - not_skipped.size());
    failed_names = failed.size();
    return imagediff::report_html(page, failures, static_cast<int>(names.size()), passed);
}

/// Copies the images the summaries list into OUT at the same relative paths.
bool copy_images(const MergeArgs& args, const std::vector<ResultsFolder>& folders) {
    for (const ResultsFolder& f : folders) {
        for (const SummaryComparison& c : f.comparisons) {
            for (const auto& [kind, rel] : c.images) {
                std::string bytes, message;
                if (core::read_whole_file(f.dir / rel, k_max_input_bytes, bytes, message) != core::ReadStatus::ok) {
                    print_error((f.dir / rel).string(), core::DiagCode::file_unreadable, message);
                    return false;
                }
                const fs::path target = args.out / rel;
                std::error_code ec;
                fs::create_directories(target.parent_path(), ec);
                if (const std::string error = core::write_file_atomically(target, bytes); !error.empty()) {
                    print_error(target.string(), core::DiagCode::output_unwritable, error);
                    return false;
                }
            }
        }
    }
    return true;
}

bool write_output(const fs::path& path, const std::string& text) {
    const std::string error = core::write_file_atomically(path, text);
    if (!error.empty()) print_error(path.string(), core::DiagCode::output_unwritable, error);
    return error.empty();
}

int run_merge(const MergeArgs& args) {
    std::vector<ResultsFolder> folders;
    std::set<fs::path> seen;
    try {
        for (const fs::path& dir : args.dirs) {
            std::error_code ec;
            const fs::path canonical = fs::weakly_canonical(dir, ec);
            if (!seen.insert(canonical).second)
                fail(dir, {}, core::DiagCode::results_conflict, "given twice: each results folder is merged once");
            if (canonical == fs::weakly_canonical(args.out, ec))
                fail(dir, {}, core::DiagCode::usage, "is also the output folder (-o): merge into a new one");
            folders.push_back(read_folder(dir));
        }
        check_no_overlap(folders);
    } catch (const Failure&) {
        return k_exit_usage;
    }
    for (const ResultsFolder& f : folders) warn_if_empty(f);
    std::vector<SummaryComparison> all;
    for (const ResultsFolder& f : folders) all.insert(all.end(), f.comparisons.begin(), f.comparisons.end());
    std::stable_sort(all.begin(), all.end(), [](const SummaryComparison& a, const SummaryComparison& b) {
        return a.name != b.name ? a.name < b.name : a.test < b.test;
    });
    std::size_t failed = 0;
    const std::string page = merged_page(folders, all, failed);
    std::error_code ec;
    fs::create_directories(args.out, ec);
    if (!copy_images(args, folders) || !write_output(args.out / "index.html", page) ||
        !write_output(args.out / "junit.xml", junit_suites_xml(merged_suites(folders))) ||
        !golden::write_summary(args.out, "mmm golden merge", "", all))
        return k_exit_failed;
    std::set<std::string> names;
    for (const SummaryComparison& c : all) names.insert(c.name);
    std::printf("golden: merged %zu results folders: %zu of %zu failed, %zu comparisons\n", folders.size(), failed,
                names.size(), all.size());
    std::printf("golden: report: %s\n", fs::absolute(args.out / "index.html").c_str());
    return failed == 0 ? k_exit_ok : k_exit_failed;
}

}  // namespace

namespace golden {

std::optional<ResultsSummary> read_results_summary(const fs::path& dir) {
    ResultsFolder folder;
    folder.dir = dir;
    try {
        read_summary(folder);
    } catch (const Failure&) {
        return std::nullopt;
    }
    return ResultsSummary{folder.summary_path, folder.written_by, std::move(folder.comparisons)};
}

}  // namespace golden

int cmd_golden_merge(int argc, char** argv) {
    CLI::App app{"Join the results folders of N shards (mmm golden check|compare --shard K/N --report-dir DIR\n"
                 "--junit DIR/junit.xml, or pytest jobs with the mmm plugin's results folder and --junitxml) into\n"
                 "one report page, one summary.json and one junit.xml in OUT.\n"
                 "Exit 0 all passed, 1 some failed, 2 inconsistent or unreadable inputs (nothing written).",
                 "mmm golden merge"};
    MergeArgs args;
    app.add_option("DIR", args.dirs, "the results folders (each with summary.json and a JUnit *.xml)")->required();
    app.add_option("-o,--output", args.out, "the folder to write the merged report into")->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        print_error("mmm golden merge", core::DiagCode::usage, e.what());
        return k_exit_usage;
    }
    return run_merge(args);
}

}  // namespace mmm::cli

// `mmm golden review [DIR]`: the failures of a check shown in a browser, each with Accept (the
// reference is rewritten exactly as `mmm golden update NAME` does) and Reject (left as it is).
// Without DIR the check is run first into a fresh folder; with DIR, its summary.json (written by
// `mmm golden check --report-dir DIR`) says what failed. The page is the check's report.
//
// The server (cpp-httplib, see review_server.*) is deliberately small: it binds 127.0.0.1 only,
// on a port the system picks, and answers only URLs under a random token
// (http://127.0.0.1:PORT/TOKEN/), so another user or a web page cannot reach it. It serves the
// page and the images the summary lists, nothing else; Accept and Reject are POSTs naming a
// scene, which must be one of the failures and a scene folder of --golden-dir, so no request
// can name a path. One request at a time; it ends on the page's Done button or Ctrl-C.
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "golden_results.hpp"
#include "messages.hpp"
#include "mmm/core/file_io.hpp"
#include "review_server.hpp"

namespace mmm::cli {
namespace {

namespace fs = std::filesystem;

struct ReviewArgs {
    fs::path results_dir;          ///< empty: run the check first
    fs::path golden_dir = "golden";
    int threads = 0;
};

/// Runs `mmm golden check` into `report_dir` (in this process, so the same build decides).
int run_check_into(const ReviewArgs& args, const fs::path& report_dir) {
    std::vector<std::string> words{"golden", "check", "--golden-dir", args.golden_dir.string(), "--report-dir",
                                   report_dir.string(), "--threads", std::to_string(args.threads)};
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    return cmd_golden(static_cast<int>(argv.size()), argv.data());
}

/// `mmm golden update --golden-dir G NAME`, in this process: the same refusal under CI, the
/// same atomic write, the same output.
int update_scene(const ReviewArgs& args, const std::string& scene) {
    std::vector<std::string> words{"golden", "update", "--golden-dir", args.golden_dir.string(), "--threads",
                                   std::to_string(args.threads), scene};
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    std::fflush(stdout);
    const int code = cmd_golden(static_cast<int>(argv.size()), argv.data());
    std::fflush(stdout);
    return code;
}

/// The scene folders of the golden folder: the only names Accept may act on.
std::set<std::string> scene_folders(const fs::path& golden_dir) {
    std::set<std::string> names;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(golden_dir, ec))
        if (e.is_directory(ec) && fs::is_regular_file(e.path() / "scene.json", ec)) names.insert(e.path().filename().string());
    return names;
}

int run_review(const ReviewArgs& args) {
    fs::path dir = args.results_dir;
    if (dir.empty()) {
        std::error_code ec;
        dir = fs::temp_directory_path(ec) / ("mmm-review-" + review::random_token().substr(0, 12));
        const int code = run_check_into(args, dir);
        if (code == k_exit_ok) {
            std::printf("golden review: every scene passes: nothing to review\n");
            return k_exit_ok;
        }
        if (code != k_exit_failed) return code;
    }
    const std::optional<golden::ResultsSummary> summary = golden::read_results_summary(dir);
    if (!summary) return k_exit_usage;
    const std::set<std::string> scenes = scene_folders(args.golden_dir);
    review::Review content;
    content.results_dir = dir;
    for (const golden::SummaryComparison& c : summary->comparisons) {
        if (c.status != "failed") continue;
        if (scenes.count(c.name) == 0) {
            print_error(args.golden_dir.string(), core::DiagCode::scene_unknown,
                        "no scene '" + c.name + "' in it, which " + summary->path.string() +
                            " says failed (review the folder the check ran on: --golden-dir)");
            return k_exit_usage;
        }
        content.failures.push_back(c);
    }
    content.total = summary->names();
    if (content.failures.empty()) {
        std::printf("golden review: %s has no failures: nothing to review\n", dir.c_str());
        return k_exit_ok;
    }
    content.accept = [&](const std::string& scene) { return update_scene(args, scene) == k_exit_ok; };
    return review::serve(content) ? k_exit_ok : k_exit_failed;
}

}  // namespace

int cmd_golden_review(int argc, char** argv) {
    CLI::App app{"Serve the failures of a golden check on 127.0.0.1 (a random port and a secret token in the\n"
                 "URL, printed) with Accept and Reject per scene: Accept rewrites that scene's references as\n"
                 "`mmm golden update NAME` does, Reject leaves them. Ends on the page's Done button or Ctrl-C.",
                 "mmm golden review"};
    ReviewArgs args;
    app.add_option("DIR", args.results_dir,
                   "a results folder of `mmm golden check --report-dir DIR` (default: run the check now)");
    app.add_option("--golden-dir", args.golden_dir, "the golden folder the check ran on")->capture_default_str();
    app.add_option("--threads", args.threads, "render threads of the check and of Accept, 0 = all cores");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        print_error("mmm golden review", core::DiagCode::usage, e.what());
        return k_exit_usage;
    }
    return run_review(args);
}

}  // namespace mmm::cli

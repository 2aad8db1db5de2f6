// `mmm golden compare EXPECTED_DIR ACTUAL_DIR`: another renderer's images against references.
// Every image under EXPECTED_DIR is compared with the file at the same relative path under
// ACTUAL_DIR by mmm::imagediff (what `mmm diff` uses), with the thresholds of
// EXPECTED_DIR/tolerances.json (idiff's defaults where it says nothing). A missing, unreadable
// or differently sized actual image fails that image; images only in ACTUAL_DIR are listed and
// do not fail. Problems with the command itself (a folder that is not there, no images, a bad
// tolerances.json, a --junit that cannot be written) exit 2 before anything is compared.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "golden_common.hpp"
#include "golden_summary.hpp"
#include "golden_tolerances.hpp"
#include "messages.hpp"
#include "mmm/imageio/imageio.hpp"

namespace mmm::cli::golden {
namespace {

namespace fs = std::filesystem;
using imagediff::DiffStats, imagediff::DiffVerdict, imagediff::ReportEntry;

/// The extensions taken as images (lower case); other files (tolerances.json, notes) are not.
bool is_image_file(const fs::path& path) {
    static const std::set<std::string> extensions{".png", ".exr", ".pic", ".jpg", ".jpeg", ".tga", ".bmp", ".tif",
                                                  ".tiff", ".hdr", ".gif", ".ppm", ".pgm", ".pnm", ".webp"};
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extensions.count(ext) != 0;
}

/// The images under `dir` (recursively, following no symlinked folders), as paths relative
/// to it with '/', sorted by byte value. The folder `skip` (the report's, which may lie inside
/// when a suite is compared from its own folder) is not entered.
std::vector<std::string> find_images(const fs::path& dir, const fs::path& skip) {
    std::vector<std::string> names;
    std::error_code ec;
    const fs::path skipped = fs::weakly_canonical(skip, ec);
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (it->is_directory(ec) && fs::weakly_canonical(it->path(), ec) == skipped) {
            it.disable_recursion_pending();
            continue;
        }
        if (it->is_regular_file(ec) && is_image_file(it->path()))
            names.push_back(it->path().lexically_relative(dir).generic_string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

bool is_folder(const fs::path& dir, const char* what) {
    std::error_code ec;
    if (fs::is_directory(dir, ec)) return true;
    cli::print_error(dir.string(), fs::exists(dir, ec) ? core::DiagCode::wrong_format : core::DiagCode::file_unreadable,
                     fs::exists(dir, ec) ? std::string(what) + " is not a folder" : "not found");
    return false;
}

/// The first diagnostic of a failed read, on one line.
std::string read_problem(const imageio::ImageResult& r) {
    return r.diagnostics.empty() ? "cannot be read" : core::format_diagnostic(r.diagnostics.front());
}

struct Outcome {
    enum class Result { pass, warn, fail, skip } result = Result::pass;
    std::string message;  ///< what was printed after the verdict
    ReportEntry entry;    ///< for the report, when failed
};

/// Writes expected, actual and difference PNGs of a failed image into the report folder.
void write_report_images(const CompareArgs& args, const std::string& name, const core::Image* expected,
                         const core::Image* actual, ReportEntry& entry) {
    fs::path folder_name = name;
    folder_name.replace_extension("");
    const std::string folder = folder_name.generic_string() + "_" + fs::path(name).extension().string().substr(1);
    std::error_code ec;
    fs::create_directories(args.report_dir / folder, ec);
    const auto write = [&](const char* file, const core::Image& image) -> std::string {
        imageio::WriteImageOptions options;
        options.png_compression = args.png_compression.value_or(-1);
        const fs::path path = args.report_dir / folder / file;
        const std::string error = imageio::write_image(path, image, options);
        if (!error.empty()) cli::print_error(path.string(), core::DiagCode::output_unwritable, error);
        return error.empty() ? folder + "/" + file : "";
    };
    if (expected != nullptr) entry.expected_image = write("expected.png", *expected);
    if (actual != nullptr) entry.actual_image = write("actual.png", *actual);
    if (expected != nullptr && actual != nullptr && imagediff::size_mismatch(*expected, "", *actual, "").empty())
        entry.diff_image = write("diff.png", imagediff::difference_image(*expected, *actual));
}

/// `text` quoted for a POSIX shell when it holds anything but safe characters.
std::string shell_quoted(const std::string& text) {
    const bool safe = !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) {
        return std::isalnum(c) || std::strchr("/._-+=:,@%", c) != nullptr;
    });
    if (safe) return text;
    std::string out = "'";
    for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

/// The command that makes the actual image the reference: a copy (these references are
/// another renderer's images, not mmm's renders).
std::string accept_command(const CompareArgs& args, const std::string& name) {
    return "cp " + shell_quoted((args.actual_dir / name).string()) + " " + shell_quoted((args.expected_dir / name).string());
}

Outcome compare_one(const CompareArgs& args, const std::string& name, const ImageTolerance& tolerance) {
    Outcome out;
    out.entry.scene = name;
    out.entry.reference_name = fs::path(name).filename().string();
    out.entry.tolerance = describe_tolerance(tolerance);
    out.entry.why = tolerance.why;
    out.entry.accept_command = accept_command(args, name);
    if (tolerance.skip) {
        out.result = Outcome::Result::skip;
        out.message = tolerance.skip_reason;
        return out;
    }
    const auto fail = [&](std::string message, const core::Image* expected, const core::Image* actual) {
        out.result = Outcome::Result::fail;
        out.message = message;
        out.entry.problem = std::move(message);
        write_report_images(args, name, expected, actual, out.entry);
        return out;
    };
    const fs::path actual_path = args.actual_dir / name;
    imageio::ImageResult expected = imageio::read_image(args.expected_dir / name);
    if (!expected.ok()) return fail("expected image unreadable: " + read_problem(expected), nullptr, nullptr);
    std::error_code ec;
    if (!fs::exists(actual_path, ec))
        return fail("missing: " + actual_path.string() + " not found", &expected.image, nullptr);
    imageio::ImageResult actual = imageio::read_image(actual_path);
    if (!actual.ok()) return fail("actual image unreadable: " + read_problem(actual), &expected.image, nullptr);
    if (const std::string m = imagediff::size_mismatch(expected.image, "expected", actual.image, "actual"); !m.empty())
        return fail("size: " + m, &expected.image, &actual.image);
    const DiffStats stats = imagediff::compare_images(expected.image, actual.image, tolerance.options);
    if (stats.verdict == DiffVerdict::fail) {
        fail(tolerance_summary(stats, tolerance.options), &expected.image, &actual.image);
        out.entry.compared = true;
        out.entry.stats = stats;
        out.entry.problem.clear();
        return out;
    }
    if (stats.verdict == DiffVerdict::warn) {
        out.result = Outcome::Result::warn;
        char text[160];
        std::snprintf(text, sizeof text, "%llu pixels over warn %s, max %.6g", static_cast<unsigned long long>(stats.over_warn),
                      imagediff::format_number(tolerance.options.warn).c_str(), stats.max_diff);
        out.message = text;
    }
    return out;
}

void print_outcome(const std::string& name, const Outcome& o) {
    static const char* const verdicts[] = {"ok", "WARN", "FAIL", "SKIP"};
    const char* verdict = verdicts[static_cast<int>(o.result)];
    if (o.message.empty()) std::printf("golden: %-28s %s\n", name.c_str(), verdict);
    else std::printf("golden: %-28s %s %s\n", name.c_str(), verdict, o.message.c_str());
}

SummaryComparison summary_comparison(const CompareArgs& args, const std::string& name, const Outcome& o) {
    if (o.result == Outcome::Result::fail) return failed_comparison(o.entry, name, (args.expected_dir / name).string());
    SummaryComparison c;
    c.name = name;
    c.test = name;
    c.status = o.result == Outcome::Result::skip ? "skipped" : "passed";
    c.reference = (args.expected_dir / name).string();
    c.problem = o.result == Outcome::Result::skip ? o.message : "";
    c.tolerance = o.entry.tolerance;
    c.why = o.entry.why;
    c.accept = o.entry.accept_command;
    return c;
}

JunitCase junit_case(const std::string& name, const Outcome& o) {
    switch (o.result) {
    case Outcome::Result::fail: return {name, JunitCase::Outcome::failed, o.message, o.message + "\n", ""};
    case Outcome::Result::skip: return {name, JunitCase::Outcome::skipped, o.message, "", ""};
    default: return {name, JunitCase::Outcome::passed, "", "", ""};
    }
}

/// The images of ACTUAL_DIR that EXPECTED_DIR does not have, in the shard.
void list_extra_images(const CompareArgs& args, const std::vector<std::string>& expected) {
    const std::set<std::string> known(expected.begin(), expected.end());
    for (const std::string& name : find_images(args.actual_dir, args.report_dir)) {
        if (known.count(name) != 0 || (args.shard && shard_of(name, args.shard->count) != args.shard->index)) continue;
        std::printf("golden: %-28s extra: only in %s, not compared\n", name.c_str(), args.actual_dir.c_str());
    }
}

}  // namespace

int run_compare(const CompareArgs& args) {
    if (!is_folder(args.expected_dir, "EXPECTED_DIR") || !is_folder(args.actual_dir, "ACTUAL_DIR")) return k_exit_usage;
    const std::vector<std::string> all = find_images(args.expected_dir, args.report_dir);
    if (all.empty()) {
        cli::print_error(args.expected_dir.string(), core::DiagCode::image_missing, "no images (PNG, EXR, ...) in it");
        return k_exit_usage;
    }
    const TolerancesResult tolerances = read_tolerances(args.expected_dir, imagediff::DiffOptions{}, all);
    for (const std::string& e : tolerances.errors) std::fprintf(stderr, "%s\n", e.c_str());
    if (!tolerances.ok() || !junit_target_ok(args.junit, args.report_dir)) return k_exit_usage;
    const std::vector<std::string> names = apply_shard(all, args.shard, "images");
    std::vector<ReportEntry> failures;
    std::vector<JunitCase> cases;
    std::vector<SummaryComparison> comparisons;
    std::size_t missing = 0, skipped = 0;
    for (const std::string& name : names) {
        const Outcome o = compare_one(args, name, tolerances.tolerances.of(name));
        print_outcome(name, o);
        cases.push_back(junit_case(name, o));
        comparisons.push_back(summary_comparison(args, name, o));
        skipped += o.result == Outcome::Result::skip ? 1 : 0;
        if (o.result != Outcome::Result::fail) continue;
        failures.push_back(o.entry);
        missing += o.message.rfind("missing: ", 0) == 0 ? 1 : 0;
    }
    list_extra_images(args, all);
    std::string tail = missing == 0 ? "" : " (" + std::to_string(missing) + " missing)";
    if (skipped > 0) tail += ", " + std::to_string(skipped) + " skipped";
    if (failures.empty()) std::printf("golden: all %zu images pass%s\n", names.size() - skipped, tail.c_str());
    else std::printf("golden: %zu of %zu images failed%s\n", failures.size(), names.size(), tail.c_str());
    if (!failures.empty()) {
        imagediff::ReportPage page;
        page.made_by = "mmm golden compare";
        page.what = "images";
        page.rule = "Each image of " + args.expected_dir.string() + " was compared with the one at the same path in " +
                    args.actual_dir.string() + " by mmm diff's rules, with the tolerances shown under each; the "
                    "command under each failure accepts the actual image as the reference.";
        page.actual_label = "actual (" + args.actual_dir.string() + ")";
        page.skipped = static_cast<int>(skipped);
        write_report_page(args.report_dir, page, failures, static_cast<int>(names.size()), {});
    }
    if (!write_junit_file(args.junit, "mmm golden compare", cases)) return k_exit_failed;
    if ((!failures.empty() || !args.junit.empty()) &&
        !write_summary(args.report_dir, "mmm golden compare", shard_text(args.shard), comparisons))
        return k_exit_failed;
    return failures.empty() ? k_exit_ok : k_exit_failed;
}

}  // namespace mmm::cli::golden

// `mmm golden check|update|list [SCENE...]`: renders the scenes of a golden folder (golden/, or
// a user's own with --golden-dir) and compares them with their references, exactly unless the
// folder's tolerances.json says otherwise; `compare` (golden_compare.cpp) compares images
// another renderer made. See golden/README.md for the layout and the rules.
//
// Exactly means decoded pixels, not file bytes: expected.png is compared as the 8-bit values
// the renderer's framebuffer rounds to (Framebuffer::to_rgba8, GL's round(clamp(v) * 255)), and
// expected.exr (kept for scenes whose "output" path ends in .exr) as the float32 colours
// themselves. A single differing value fails the scene.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "golden_common.hpp"
#include "golden_summary.hpp"
#include "golden_tolerances.hpp"
#include "messages.hpp"
#include "mmm/imagediff/imagediff.hpp"
#include "mmm/imagediff/report.hpp"
#include "mmm/imageio/imageio.hpp"
#include "mmm/scene/scene.hpp"
#include "render_flags.hpp"

namespace mmm::cli {

using imagediff::compare_images, imagediff::difference_image, imagediff::report_html, imagediff::size_mismatch;
using imagediff::DiffOptions, imagediff::DiffStats, imagediff::PassedEntry, imagediff::ReportEntry;

namespace fs = std::filesystem;

namespace golden {

DiffOptions exact() {
    DiffOptions o;
    o.fail = 0.0;
    o.warn = 0.0;
    return o;
}

bool is_exact(const DiffOptions& o) {
    return o.fail == 0.0 && o.fail_percent == 0.0 && o.hard_fail == std::numeric_limits<double>::infinity();
}

namespace {
const char* channel_letter(int channel) {
    static const char* const channels[] = {"R", "G", "B", "A"};
    return channels[channel & 3];
}
}  // namespace

std::string exact_summary(const DiffStats& s) {
    char text[256];
    std::snprintf(text, sizeof text, "%llu pixels differ (%.3g%%), max %.6g (%.4g/255) at (%d, %d, %s)",
                  static_cast<unsigned long long>(s.over_fail), s.over_fail_percent(), s.max_diff, s.max_diff * 255.0,
                  s.max_x, s.max_y, channel_letter(s.max_channel));
    return text;
}

std::string tolerance_summary(const DiffStats& s, const DiffOptions& o) {
    char text[320];
    std::snprintf(text, sizeof text, "%llu pixels (%.3g%%) over fail %s (allowed %s%%), max %.6g (%.4g/255) at (%d, %d, %s)",
                  static_cast<unsigned long long>(s.over_fail), s.over_fail_percent(),
                  imagediff::format_number(o.fail).c_str(), imagediff::format_number(o.fail_percent).c_str(), s.max_diff,
                  s.max_diff * 255.0, s.max_x, s.max_y, channel_letter(s.max_channel));
    std::string out = text;
    if (s.max_diff > o.hard_fail) out += ", over hardfail " + imagediff::format_number(o.hard_fail);
    return out;
}

std::string write_report_page(const fs::path& report_dir, const imagediff::ReportPage& content,
                              const std::vector<ReportEntry>& failures, int total, const std::vector<PassedEntry>& passed) {
    const fs::path page = report_dir / "index.html";
    std::error_code ec;
    fs::create_directories(report_dir, ec);
    const std::string error = core::write_file_atomically(page, report_html(content, failures, total, passed));
    if (error.empty()) std::printf("golden: report: %s\n", fs::absolute(page).c_str());
    else cli::print_error(page.string(), core::DiagCode::output_unwritable, "cannot write the report: " + error);
    return error;
}

std::string shard_text(const std::optional<Shard>& shard) {
    if (!shard) return "";
    return std::to_string(shard->index) + "/" + std::to_string(shard->count);
}

std::vector<std::string> apply_shard(const std::vector<std::string>& names, const std::optional<Shard>& shard,
                                     const char* what) {
    if (!shard) return names;
    std::vector<std::string> part = names_in_shard(names, *shard);
    std::printf("golden: shard %s: %zu of %zu %s\n", shard_text(shard).c_str(), part.size(), names.size(), what);
    if (part.empty()) {
        // The hash spreads names unevenly: with few of them some shards get none. That passes,
        // so say it, or a CI matrix could run nothing and look green.
        std::fflush(stdout);
        print_warning("mmm golden", core::DiagCode::shard_empty,
                      "shard " + shard_text(shard) + " has none of the " + std::to_string(names.size()) + " " + what +
                          ": it checks nothing (use fewer shards)");
    }
    return part;
}

bool junit_target_ok(const fs::path& junit, const fs::path& report_dir) {
    if (junit.empty()) return true;
    std::error_code ec;
    // The results folder a shard hands to merge holds its JUnit file too: that folder is made.
    if (junit.parent_path().lexically_normal() == report_dir.lexically_normal()) fs::create_directories(report_dir, ec);
    const std::string problem = core::check_output_target(junit);
    if (problem.empty()) return true;
    cli::print_error(junit.string(), core::DiagCode::output_unwritable, problem);
    return false;
}

bool write_junit_file(const fs::path& junit, const std::string& suite, const std::vector<JunitCase>& cases) {
    if (junit.empty()) return true;
    const std::string error = write_junit(junit, suite, cases);
    if (error.empty()) return true;
    cli::print_error(junit.string(), core::DiagCode::output_unwritable, error);
    return false;
}

}  // namespace golden

namespace {

using golden::exact, golden::exact_summary, golden::is_exact, golden::tolerance_summary;

struct GoldenArgs {
    std::vector<std::string> scenes;
    fs::path golden_dir = "golden";
    fs::path report_dir = "golden-report";
    int threads = 0;
    std::optional<int> png_compression;  ///< not given: the fast default for reports, 9 for references
    bool all = false;
    bool report_all = false;  ///< check: write the report with a contact sheet even if all pass
    bool force = false;       ///< update: replace read-only reference files
    std::string shard_text;   ///< --shard K/N as given
    std::optional<Shard> shard;
    fs::path junit;           ///< check: --junit FILE
    Tolerances tolerances;    ///< check: the folder's tolerances.json (exact when there is none)
    bool tolerances_file = false;
};

/// One reference image of a scene and the render it is compared with.
struct Reference {
    std::string file_name;         ///< "expected.png" or "expected.exr"
    core::Image actual;         ///< the render, as the reference file would decode it
    core::PixelType pixel_type;
};

struct RenderedScene {
    std::string name;
    std::string description;
    raster::Framebuffer framebuffer;
    std::vector<Reference> references;
    std::string problem;  ///< non-empty: the scene could not be rendered; the diagnostics
};

fs::path scene_dir(const GoldenArgs& args, const std::string& name) { return args.golden_dir / name; }

/// Every folder of `golden_dir` holding a scene.json, sorted by name (assets/ has none).
std::vector<std::string> discover_scenes(const fs::path& golden_dir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(golden_dir, ec)) {
        if (entry.is_directory(ec) && fs::is_regular_file(entry.path() / "scene.json", ec))
            names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

/// The optional "description" of a scene file; the scene loader accepts but does not keep it.
std::string read_description(const fs::path& scene_json) {
    std::ifstream in(scene_json);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_object() && j.contains("description") && j["description"].is_string()) return j["description"];
    return "";
}

/// What the PNG will decode to: the 8-bit values GL rounds to, as v / 255.
core::Image decoded_8bit(const raster::Framebuffer& fb) {
    const std::vector<std::uint8_t> bytes = fb.to_rgba8();
    core::Image image{fb.width, fb.height, std::vector<float>(bytes.size())};
    for (std::size_t i = 0; i < bytes.size(); ++i) image.rgba[i] = static_cast<float>(bytes[i]) / 255.0f;
    return image;
}

/// What the float32 EXR will decode to: the framebuffer's colours themselves.
core::Image decoded_float(const raster::Framebuffer& fb) {
    core::Image image{fb.width, fb.height, {}};
    image.rgba.reserve(fb.color.size() * 4);
    for (const glm::vec4& c : fb.color) image.rgba.insert(image.rgba.end(), {c.r, c.g, c.b, c.a});
    return image;
}

std::string diagnostics_text(const std::vector<core::Diagnostic>& diagnostics) {
    std::string text;
    for (const core::Diagnostic& d : diagnostics) text += core::format_diagnostic(d) + "\n";
    return text;
}

RenderedScene render_golden_scene(const GoldenArgs& args, const std::string& name) {
    RenderedScene out;
    out.name = name;
    const fs::path json_path = scene_dir(args, name) / "scene.json";
    out.description = read_description(json_path);
    const scene::SceneSpecResult loaded = scene::load_scene_json(json_path);
    if (!loaded.ok()) {
        out.problem = diagnostics_text(loaded.diagnostics);
        return out;
    }
    const scene::PreparedScene prepared = scene::prepare_scene(loaded.spec);
    if (!prepared.ok()) {
        out.problem = diagnostics_text(prepared.diagnostics);
        return out;
    }
    // The cheapest planes that give the references' bytes: 8-bit RGBA for a PNG (4 bytes a pixel,
    // rounded tile by tile as to_rgba8 rounds), float colour and depth for an EXR.
    const bool exr = loaded.spec.output.path.extension() == ".exr";
    out.framebuffer.keep = exr ? raster::Planes{} : raster::Planes{true, false, false};
    raster::DrawOptions options;
    options.threads = args.threads;
    (void)raster::render(prepared.mesh(), prepared.scene, options, out.framebuffer);
    out.references.push_back({"expected.png", decoded_8bit(out.framebuffer), core::PixelType::uint8});
    if (exr)
        out.references.push_back({"expected.exr", decoded_float(out.framebuffer), core::PixelType::float32});
    return out;
}


/// The command that writes scene `name`'s references, with the folder when it is not the default
/// (so the hint can be pasted as it is).
std::string update_command(const GoldenArgs& args, const std::string& name) {
    std::string command = "mmm golden update ";
    if (args.golden_dir != fs::path("golden")) command += "--golden-dir " + args.golden_dir.string() + " ";
    return command + name;
}

/// The reference image at `path`; missing, `problem` says so and names `update`, the command
/// that would write it.
std::optional<core::Image> read_reference(const fs::path& path, const std::string& update, std::string& problem) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        problem = path.string() + " is missing (" + update + ")";
        return std::nullopt;
    }
    imageio::ImageResult r = imageio::read_image(path);
    if (!r.ok()) {
        problem = diagnostics_text(r.diagnostics);
        return std::nullopt;
    }
    return std::move(r.image);
}

// ---- check ---------------------------------------------------------------------------------

/// Writes the images of one failing reference into report_dir/<scene>/ and fills `entry`.
/// EXR references are shown as 8-bit PNGs (browsers do not decode EXR); the numbers are the
/// float comparison's.
void write_report_images(const GoldenArgs& args, const RenderedScene& scene, const Reference& ref,
                         const core::Image* expected, ReportEntry& entry) {
    const std::string stem = fs::path(ref.file_name).stem().string() + "_" + fs::path(ref.file_name).extension().string().substr(1);
    const fs::path folder = args.report_dir / scene.name;
    std::error_code ec;
    fs::create_directories(folder, ec);
    const auto write = [&](const std::string& file, const core::Image& image) -> std::string {
        imageio::WriteImageOptions options;
        options.png_compression = args.png_compression.value_or(-1);
        const std::string error = imageio::write_image(folder / file, image, options);
        if (!error.empty()) print_error((folder / file).string(), core::DiagCode::output_unwritable, error);
        return error.empty() ? scene.name + "/" + file : "";
    };
    entry.actual_image = write(stem + "_actual.png", ref.actual);
    if (expected == nullptr) return;
    entry.expected_image = write(stem + "_expected.png", *expected);
    if (size_mismatch(*expected, "", ref.actual, "").empty())
        entry.diff_image = write(stem + "_diff.png", difference_image(*expected, ref.actual));
}

/// The tolerance of one reference of a scene, by its path relative to the golden folder.
const ImageTolerance& tolerance_of(const GoldenArgs& args, const std::string& scene, const std::string& reference) {
    return args.tolerances.of(scene + "/" + reference);
}

/// The reason when tolerances.json skips every reference of the scene (it is then not
/// rendered), else empty.
std::string skip_reason(const GoldenArgs& args, const std::string& name) {
    const ImageTolerance& png = tolerance_of(args, name, "expected.png");
    const ImageTolerance& exr = tolerance_of(args, name, "expected.exr");
    std::error_code ec;
    const bool has_exr = fs::exists(scene_dir(args, name) / "expected.exr", ec);
    return png.skip && (!has_exr || exr.skip) ? png.skip_reason : "";
}

/// The outcome of one scene for --junit: failed with the lines check printed ("REFERENCE:
/// WHAT"), the first as the message, or passed.
JunitCase junit_case(const std::string& name, const std::vector<std::string>& failure_lines) {
    JunitCase c{name, JunitCase::Outcome::passed, "", "", ""};
    for (const std::string& line : failure_lines) {
        if (c.message.empty()) c.message = line;
        c.details += line + "\n";
        c.outcome = JunitCase::Outcome::failed;
    }
    return c;
}

/// Compares every reference of one scene; returns the report entries of those that failed and
/// adds to `lines` what it printed about each ("REFERENCE: WHAT").
std::vector<ReportEntry> check_scene(const GoldenArgs& args, const RenderedScene& scene, std::vector<std::string>& lines) {
    std::vector<ReportEntry> failures;
    const auto fail = [&](const std::string& reference, const std::string& problem) {
        std::printf("golden: %-28s FAIL %s: %s\n", scene.name.c_str(), reference.c_str(), problem.c_str());
        std::string line = reference + ": " + problem;
        while (!line.empty() && line.back() == '\n') line.pop_back();  // diagnostics end with one
        lines.push_back(line);
        ReportEntry e;
        e.scene = scene.name;
        e.description = scene.description;
        e.reference_name = reference;
        e.problem = problem;
        if (reference != "scene.json") {
            const ImageTolerance& tolerance = tolerance_of(args, scene.name, reference);
            e.tolerance = describe_tolerance(tolerance);
            e.why = tolerance.why;
        }
        e.accept_command = update_command(args, scene.name);
        failures.push_back(e);
        return &failures.back();
    };
    if (!scene.problem.empty()) {
        fail("scene.json", scene.problem);
        return failures;
    }
    for (const Reference& ref : scene.references) {
        const ImageTolerance& tolerance = tolerance_of(args, scene.name, ref.file_name);
        if (tolerance.skip) continue;
        std::string problem;
        const std::optional<core::Image> expected = read_reference(scene_dir(args, scene.name) / ref.file_name,
                                                                   update_command(args, scene.name), problem);
        if (!expected) {
            write_report_images(args, scene, ref, nullptr, *fail(ref.file_name, problem));
            continue;
        }
        if (const std::string m = size_mismatch(*expected, ref.file_name, ref.actual, "the render"); !m.empty()) {
            write_report_images(args, scene, ref, &*expected, *fail(ref.file_name, m));
            continue;
        }
        const DiffStats stats = compare_images(*expected, ref.actual, tolerance.options);
        if (stats.verdict != imagediff::DiffVerdict::fail) continue;
        ReportEntry* e = fail(ref.file_name, is_exact(tolerance.options) ? exact_summary(stats)
                                                                        : tolerance_summary(stats, tolerance.options));
        e->compared = true;
        e->stats = stats;
        e->problem.clear();
        write_report_images(args, scene, ref, &*expected, *e);
    }
    if (failures.empty()) std::printf("golden: %-28s ok\n", scene.name.c_str());
    return failures;
}

/// The contact-sheet entry of a scene that matched: its render, written into the report folder.
PassedEntry passed_entry(const GoldenArgs& args, const RenderedScene& scene) {
    const fs::path folder = args.report_dir / scene.name;
    std::error_code ec;
    fs::create_directories(folder, ec);
    PassedEntry entry{scene.name, scene.description, ""};
    imageio::WriteImageOptions options;
    options.png_compression = args.png_compression.value_or(-1);
    if (imageio::write_image(folder / "render.png", scene.references.front().actual, options).empty())
        entry.image = scene.name + "/render.png";
    return entry;
}

std::string write_report(const GoldenArgs& args, const std::vector<ReportEntry>& failures, int total,
                         std::size_t skipped, const std::vector<PassedEntry>& passed) {
    imagediff::ReportPage page;
    page.made_by = "mmm golden check";
    page.rule = "Each scene of " + args.golden_dir.string() + " was rendered by this build and compared with its " +
                "references " + (args.tolerances_file ? "within the tolerances of its tolerances.json" : "exactly") +
                "; the command under each failure makes this build's render the reference.";
    page.actual_label = "actual (this build's render)";
    page.skipped = static_cast<int>(skipped);
    return golden::write_report_page(args.report_dir, page, failures, total, passed);
}

/// The summary.json lines of one scene: a failure per report entry, a pass per other reference.
void add_comparisons(const GoldenArgs& args, const RenderedScene& scene, const std::vector<ReportEntry>& failures,
                     std::vector<golden::SummaryComparison>& out) {
    for (const ReportEntry& e : failures)
        out.push_back(golden::failed_comparison(e, scene.name + "/" + e.reference_name,
                                                  (scene_dir(args, scene.name) / e.reference_name).string()));
    for (const Reference& ref : scene.references) {
        const ImageTolerance& tolerance = tolerance_of(args, scene.name, ref.file_name);
        const bool failed = std::any_of(failures.begin(), failures.end(),
                                        [&](const ReportEntry& e) { return e.reference_name == ref.file_name; });
        if (failed || (!scene.problem.empty())) continue;
        golden::SummaryComparison c;
        c.name = scene.name;
        c.test = scene.name + "/" + ref.file_name;
        c.status = tolerance.skip ? "skipped" : "passed";
        c.reference = (scene_dir(args, scene.name) / ref.file_name).string();
        c.problem = tolerance.skip ? tolerance.skip_reason : "";
        c.tolerance = describe_tolerance(tolerance);
        c.why = tolerance.why;
        c.accept = update_command(args, scene.name);
        out.push_back(c);
    }
}

/// "golden: all N scenes match exactly" (or "pass", when a tolerances.json may have allowed
/// differences), or "golden: F of N scenes failed"; ", S skipped" when some were.
void print_check_summary(const GoldenArgs& args, std::size_t scenes, std::size_t failed, std::size_t skipped) {
    const std::string skipped_text = skipped == 0 ? "" : ", " + std::to_string(skipped) + " skipped";
    if (failed == 0)
        std::printf("golden: all %zu scenes %s%s\n", scenes - skipped, args.tolerances_file ? "pass" : "match exactly",
                    skipped_text.c_str());
    else std::printf("golden: %zu of %zu scenes failed%s\n", failed, scenes, skipped_text.c_str());
}

int run_check(const GoldenArgs& args, const std::vector<std::string>& names) {
    std::vector<ReportEntry> failures;
    std::vector<PassedEntry> passed;
    std::vector<JunitCase> cases;
    std::vector<golden::SummaryComparison> comparisons;
    std::size_t failed_scenes = 0, skipped = 0;
    for (const std::string& name : names) {
        if (const std::string reason = skip_reason(args, name); !reason.empty()) {
            std::printf("golden: %-28s SKIP %s\n", name.c_str(), reason.c_str());
            cases.push_back({name, JunitCase::Outcome::skipped, reason, "", ""});
            comparisons.push_back({name, name + "/expected.png", "skipped", (scene_dir(args, name) / "expected.png").string(),
                                   reason, {}, std::nullopt, "skipped: " + reason, "", update_command(args, name)});
            ++skipped;
            continue;
        }
        const RenderedScene scene = render_golden_scene(args, name);
        std::vector<std::string> lines;
        const std::vector<ReportEntry> f = check_scene(args, scene, lines);
        cases.push_back(junit_case(name, lines));
        failed_scenes += f.empty() ? 0 : 1;
        failures.insert(failures.end(), f.begin(), f.end());
        add_comparisons(args, scene, f, comparisons);
        if (f.empty() && args.report_all) passed.push_back(passed_entry(args, scene));
    }
    print_check_summary(args, names.size(), failed_scenes, skipped);
    if (!failures.empty() || args.report_all) write_report(args, failures, static_cast<int>(names.size()), skipped, passed);
    if (!golden::write_junit_file(args.junit, "mmm golden check", cases)) return k_exit_failed;
    // A run that hands its results on (the report, or --junit for CI) leaves its summary too.
    const bool wrote_report = !failures.empty() || args.report_all;
    if ((wrote_report || !args.junit.empty()) &&
        !golden::write_summary(args.report_dir, "mmm golden check", golden::shard_text(args.shard), comparisons))
        return k_exit_failed;
    return failures.empty() ? k_exit_ok : k_exit_failed;
}

// ---- update --------------------------------------------------------------------------------

/// "unchanged", "new", or what changed and by how much.
std::string change_summary(const fs::path& path, const core::Image& actual) {
    std::string problem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return "new";
    const std::optional<core::Image> old = read_reference(path, "", problem);  // it exists: no hint needed
    if (!old) return "replaces an unreadable file";
    if (const std::string m = size_mismatch(*old, "old", actual, "new"); !m.empty()) return "size changed: " + m;
    const DiffStats stats = compare_images(*old, actual, exact());
    return stats.over_fail == 0 ? "unchanged" : exact_summary(stats);
}

bool running_in_ci() {
    const char* ci = std::getenv("CI");
    if (ci == nullptr) return false;
    const std::string value = ci;
    return !value.empty() && value != "false" && value != "0";
}

int run_update(const GoldenArgs& args, const std::vector<std::string>& names) {
    if (running_in_ci()) {
        print_error("mmm golden", core::DiagCode::golden_refused,
                    "refusing to update references with CI set: goldens change only by an explicit local command, "
                    "reviewed in the commit");
        return k_exit_usage;
    }
    // Render everything first: if any scene fails to render, no reference is touched.
    std::vector<RenderedScene> rendered;
    for (const std::string& name : names) {
        rendered.push_back(render_golden_scene(args, name));
        if (!rendered.back().problem.empty()) {
            print_error("mmm golden", core::DiagCode::render_failed, name + ": cannot render, nothing updated (why follows)");
            std::fputs(rendered.back().problem.c_str(), stderr);
            return k_exit_failed;
        }
    }
    for (const RenderedScene& scene : rendered) {
        for (const Reference& ref : scene.references) {
            const fs::path path = scene_dir(args, scene.name) / ref.file_name;
            const std::string change = change_summary(path, ref.actual);
            std::printf("golden: %s/%s: %s\n", scene.name.c_str(), ref.file_name.c_str(), change.c_str());
            if (change == "unchanged") continue;  // keep the file's bytes: no churn in git
            scene::OutputSpec output;
            output.pixel_type = ref.pixel_type;
            output.force = args.force;
            // References live in the repository: the smallest files, whatever the time.
            output.png_compression = args.png_compression.value_or(9);
            const std::string error = scene::write_framebuffer(path, scene.framebuffer, output);
            if (!error.empty()) {
                print_error(path.string(), core::DiagCode::output_unwritable, error);
                return k_exit_failed;
            }
        }
    }
    return k_exit_ok;
}

/// The scenes to work on: the named ones (each must exist), or every scene.
bool select_scenes(const GoldenArgs& args, std::vector<std::string>& names) {
    const std::vector<std::string> available = discover_scenes(args.golden_dir);
    if (args.scenes.empty()) {
        names = available;
        if (names.empty()) print_error(args.golden_dir.string(), core::DiagCode::scene_unknown, "no scene folders in it");
        return !names.empty();
    }
    for (std::string name : args.scenes) {
        while (!name.empty() && name.back() == '/') name.pop_back();  // shell completion adds it
        name = fs::path(name).filename().string();
        if (std::find(available.begin(), available.end(), name) == available.end()) {
            print_error(args.golden_dir.string(), core::DiagCode::scene_unknown, "no scene '" + name + "' in it");
            return false;
        }
        names.push_back(name);
    }
    return true;
}

/// Every reference of the folder's scenes, as tolerances.json names them ("scene/expected.png").
std::vector<std::string> known_references(const GoldenArgs& args) {
    std::vector<std::string> known;
    std::error_code ec;
    for (const std::string& name : discover_scenes(args.golden_dir)) {
        known.push_back(name + "/expected.png");
        if (fs::exists(scene_dir(args, name) / "expected.exr", ec)) known.push_back(name + "/expected.exr");
    }
    return known;
}

/// Reads --golden-dir's tolerances.json into `args`; false after printing its errors.
bool load_tolerances(GoldenArgs& args) {
    std::error_code ec;
    args.tolerances_file = fs::exists(args.golden_dir / k_tolerances_file, ec);
    TolerancesResult result = read_tolerances(args.golden_dir, exact(), known_references(args));
    for (const std::string& e : result.errors) std::fprintf(stderr, "%s\n", e.c_str());
    args.tolerances = std::move(result.tolerances);
    return result.ok();
}

/// --shard's value into `shard`; false after printing why it is not K/N.
bool parse_shard_flag(const std::string& text, std::optional<Shard>& shard) {
    if (text.empty()) return true;
    std::string error;
    shard = parse_shard(text, error);
    if (!shard) print_error("mmm golden", core::DiagCode::usage, error);
    return shard.has_value();
}

constexpr const char* k_shard_help =
    "run only part K of N (1 <= K <= N): the names whose FNV-1a hash mod N is K - 1; the N parts "
    "together are the whole suite, each name in exactly one";

void add_common_options(CLI::App& cmd, GoldenArgs& args) {
    cmd.add_option("SCENE", args.scenes, "scene folder names (default: every folder with a scene.json)");
    cmd.add_option("--golden-dir", args.golden_dir,
                   "folder holding the scene folders: mmm's golden/, or your own in the same layout")
        ->capture_default_str();
    cmd.add_option("--shard", args.shard_text, k_shard_help);
}

void add_render_options(CLI::App& cmd, GoldenArgs& args) {
    cmd.add_option("--threads", args.threads, "render threads, 0 = all cores (the pixels never depend on it)");
    cmd.add_option("--png-compression", args.png_compression,
                   "PNG zlib level 0..9 of the files written (default: 9 for update's references, "
                   "a fast level for check's report)")
        ->check(CLI::Range(0, 9));
}

void add_compare_options(CLI::App& cmd, golden::CompareArgs& args, std::string& shard_text) {
    cmd.add_option("EXPECTED_DIR", args.expected_dir, "the reference images (and an optional tolerances.json)")
        ->required();
    cmd.add_option("ACTUAL_DIR", args.actual_dir, "the images to check, at the same relative paths")->required();
    cmd.add_option("--report-dir", args.report_dir, "where the HTML report goes on failure")->capture_default_str();
    cmd.add_option("--junit", args.junit, "also write the results as JUnit XML to this file");
    cmd.add_option("--shard", shard_text, k_shard_help);
    cmd.add_option("--png-compression", args.png_compression, k_png_compression_help)->check(CLI::Range(0, 9));
}

int run_list(const std::vector<std::string>& names) {
    for (const std::string& name : names) std::printf("%s\n", name.c_str());
    return k_exit_ok;
}

}  // namespace

int cmd_golden(int argc, char** argv) {
    CLI::App app{"Check or update golden scenes (DIR/<scene>/scene.json + expected.png/.exr, DIR = golden/ or\n"
                 "your own --golden-dir, optional DIR/tolerances.json), or compare images another renderer made.\n"
                 "check, compare: exit 0 all pass, 1 some fail (HTML report written), 2 usage or input error.",
                 "mmm golden"};
    // merge and review have their own command lines (golden_merge.cpp, golden_review.cpp).
    if (argc >= 2 && std::string(argv[1]) == "merge") return cmd_golden_merge(argc - 1, argv + 1);
    if (argc >= 2 && std::string(argv[1]) == "review") return cmd_golden_review(argc - 1, argv + 1);
    GoldenArgs args;
    golden::CompareArgs compare_args;
    std::string compare_shard;
    CLI::App* check = app.add_subcommand("check", "render every scene (or the named ones) and compare with the references");
    add_common_options(*check, args);
    add_render_options(*check, args);
    check->add_option("--report-dir", args.report_dir, "where the HTML report goes on failure")->capture_default_str();
    check->add_flag("--report-all", args.report_all,
                    "always write the report, with a contact sheet of every scene that matched");
    check->add_option("--junit", args.junit, "also write the results as JUnit XML to this file");
    CLI::App* update = app.add_subcommand("update", "re-render the named scenes and rewrite their references");
    add_common_options(*update, args);
    add_render_options(*update, args);
    update->add_flag("--all", args.all, "update every scene (required when no SCENE is named)");
    add_force_flag(*update, args.force);
    CLI::App* list = app.add_subcommand("list", "print the scene names (of one --shard), one a line");
    add_common_options(*list, args);
    CLI::App* compare = app.add_subcommand(
        "compare", "compare the images of EXPECTED_DIR with those of ACTUAL_DIR (as mmm diff, with tolerances)");
    add_compare_options(*compare, compare_args, compare_shard);
    // Listed for --help only: cmd_golden hands these to their own parsers above.
    app.add_subcommand("merge", "join the results folders of N shards into one report and one JUnit file")->allow_extras();
    app.add_subcommand("review", "serve the failures of a check on 127.0.0.1 to Accept or Reject each")->allow_extras();
    app.require_subcommand(1);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);  // prints the help of the subcommand that was asked, returns 0
    } catch (const CLI::ParseError& e) {
        print_error("mmm golden", core::DiagCode::usage, e.what());
        return k_exit_usage;
    }
    if (compare->parsed()) {
        if (!parse_shard_flag(compare_shard, compare_args.shard)) return k_exit_usage;
        return golden::run_compare(compare_args);
    }
    if (!parse_shard_flag(args.shard_text, args.shard)) return k_exit_usage;
    std::vector<std::string> names;
    if (update->parsed() && args.scenes.empty() && !args.all) {
        print_error("mmm golden", core::DiagCode::usage, "update rewrites only the scenes you name (or --all)");
        return k_exit_usage;
    }
    if (!select_scenes(args, names)) return k_exit_usage;
    if (list->parsed()) return run_list(args.shard ? names_in_shard(names, *args.shard) : names);
    if (check->parsed() && (!golden::junit_target_ok(args.junit, args.report_dir) || !load_tolerances(args))) return k_exit_usage;
    names = golden::apply_shard(names, args.shard, "scenes");
    return check->parsed() ? run_check(args, names) : run_update(args, names);
}

}  // namespace mmm::cli

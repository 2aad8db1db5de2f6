// `mmm selftest`: draws the built-in scenes (mmm::selftest) and compares their hashes with the
// table this binary carries. All pass: this build draws the reference bits. One fails: its
// images are not valid references. Exit 0 all pass, 1 some fail, 2 usage error.
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "mmm/core/version.hpp"
#include "mmm/selftest/selftest.hpp"

namespace mmm::cli {
namespace {

constexpr const char* k_regenerate = "mmm selftest --print-table > selftest/src/expected_hashes.cpp";

struct SelftestArgs {
    int threads = 0;
    bool json = false;
    bool print_table = false;
    bool quiet = false;
};

bool contract_matches() { return selftest::table_contract_version() == core::k_pixel_contract_version; }

void print_text(const selftest::Report& report, const SelftestArgs& args) {
    for (const selftest::SceneResult& s : report.scenes) {
        if (!s.passed() || !args.quiet) std::printf("%s\n", selftest::result_line(s).c_str());
    }
    for (std::string_view name : report.stale) std::printf("FAIL %s in the table but not a built-in scene\n", std::string(name).c_str());
    if (!contract_matches()) {
        std::printf("FAIL table made for pixel contract %d, this build's contract is %d\n", selftest::table_contract_version(),
                    core::k_pixel_contract_version);
    }
    const auto total = static_cast<int>(report.scenes.size());
    const int failed = report.failures() + (contract_matches() ? 0 : 1);
    if (failed == 0) {
        std::printf("selftest: all %d scenes pass (pixel contract %d): this build draws mmm's reference bits\n", total,
                    core::k_pixel_contract_version);
        return;
    }
    std::printf("selftest: %d of %d scenes FAIL (pixel contract %d): this build does not draw mmm's reference bits, so its "
                "images are not valid references (a compiler contracting a*b+c into FMA, -ffast-math, or a platform that "
                "rounds differently; see docs/determinism.md, \"The promise\")\n",
                failed, total, core::k_pixel_contract_version);
    if (!contract_matches() || !report.stale.empty()) std::printf("selftest: regenerate the table with %s\n", k_regenerate);
}

void print_json(const selftest::Report& report, int threads) {
    nlohmann::ordered_json j;
    j["passed"] = report.passed() && contract_matches();
    j["pixel_contract"] = core::k_pixel_contract_version;
    j["table_contract"] = selftest::table_contract_version();
    j["threads"] = threads;
    j["failures"] = report.failures() + (contract_matches() ? 0 : 1);
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    const auto infos = selftest::scenes();
    for (std::size_t i = 0; i < report.scenes.size(); ++i) {
        const selftest::SceneResult& s = report.scenes[i];
        nlohmann::ordered_json scene;
        scene["name"] = s.name;
        scene["covers"] = infos[i].covers;
        scene["passed"] = s.passed();
        scene["expected"] = s.has_expected ? nlohmann::ordered_json(selftest::hex(s.expected)) : nlohmann::ordered_json();
        scene["actual"] = selftest::hex(s.actual);
        list.push_back(scene);
    }
    j["scenes"] = list;
    j["stale"] = report.stale;
    std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace

int cmd_selftest(int argc, char** argv) {
    CLI::App app{"Draw the built-in scenes (the demo morph, keyframes, blend shapes, every filter, wrap mode, light,\n"
                 "debug view, clipping, the fill rule, culling, two-sided lighting, separate specular) and compare\n"
                 "each picture's hash with the one this binary carries. Exit 0 when all match: this build draws\n"
                 "mmm's reference bits. Exit 1 when one does not: its images are not valid references.",
                 "mmm selftest"};
    SelftestArgs args;
    app.add_option("--threads", args.threads, "draw with N threads (default 0: all cores; the bits never depend on it)")
        ->check(CLI::Range(0, 256));
    app.add_flag("--json", args.json, "print the results as JSON");
    app.add_flag("-q,--quiet", args.quiet, "print only the failures and the summary");
    app.add_flag("--print-table", args.print_table,
                 std::string("print this build's hashes as the source of the table (") + k_regenerate + ")");
    if (const int code = parse_arguments(app, argc, argv); code >= 0) return code;
    if (args.json && args.print_table) return usage_error(app, "--json and --print-table: give one");

    const selftest::Report report = selftest::check(args.threads);
    if (args.print_table) {
        std::fputs(selftest::table_source(report, core::k_pixel_contract_version).c_str(), stdout);
        return k_exit_ok;
    }
    if (args.json) print_json(report, args.threads);
    else print_text(report, args);
    return report.passed() && contract_matches() ? k_exit_ok : k_exit_failed;
}

}  // namespace mmm::cli

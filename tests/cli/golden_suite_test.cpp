// `mmm golden` for other people's suites: check/update of one's own scene folders
// (--golden-dir, tolerances.json), compare of images another renderer made, --junit and
// --shard. Each test builds its folders itself and asserts the exit code, the exact lines
// printed and the exact files written.
#include <stdlib.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "golden_shard.hpp"
#include "mmm/imageio/imageio.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

fs::path golden_dir() { return (fs::path(MMM_CLI_DATA) / ".." / ".." / ".." / "golden").lexically_normal(); }

/// A w x h image of one grey value v / 255.
core::Image grey(int w, int h, int v) {
    core::Image image{w, h, std::vector<float>(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 1.0f)};
    for (std::size_t i = 0; i < image.rgba.size(); ++i)
        if (i % 4 != 3) image.rgba[i] = static_cast<float>(v) / 255.0f;
    return image;
}

void write_png(const fs::path& path, const core::Image& image) {
    fs::create_directories(path.parent_path());
    ASSERT_EQ(imageio::write_image(path, image), "") << path;
}

/// Adds `delta` / 255 to the red value of the first `count` pixels of row 0.
core::Image with_red_changed(core::Image image, int count, int delta) {
    for (int x = 0; x < count; ++x) image.rgba[static_cast<std::size_t>(x) * 4] += static_cast<float>(delta) / 255.0f;
    return image;
}

/// One 32x32 scene "tri": an unlit triangle with vertex colours, in `root`/tri/.
void write_triangle_scene(const fs::path& root, const std::string& name = "tri") {
    write_text(root / name / "tri.obj", "v -0.8 -0.7 0 1 0 0\nv 0.9 -0.5 0 0 1 0\nv -0.1 0.85 0 0 0 1\nf 1 2 3\n");
    write_text(root / name / "scene.json",
               R"({"mesh_a": "tri.obj", "size": [32, 32], "lighting": false,)"
               R"( "camera": {"eye": [0, 0, 2.5], "target": [0, 0, 0]}})");
}

class GoldenSuite : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override { unsetenv("CI"); }  // update refuses to run in CI
    RunResult mmm(const std::vector<std::string>& args, const RunOptions& options = {}) {
        return run_mmm(args, dir.path(), options);
    }
    /// suite/tri with its reference written by `mmm golden update`.
    void make_own_suite() {
        write_triangle_scene(dir / "suite");
        const RunResult r = mmm({"golden", "update", "tri", "--golden-dir", "suite"});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        ASSERT_EQ(r.out, "golden: tri/expected.png: new\n");
    }
    /// expected/ and actual/ for compare: a.png equal, sub/b.png 2 pixels 1/255 apart, c.png
    /// missing from actual/, e.png only in actual/, notes.txt not an image.
    void make_compare_folders() {
        write_png(dir / "expected" / "a.png", grey(4, 4, 100));
        write_png(dir / "actual" / "a.png", grey(4, 4, 100));
        write_png(dir / "expected" / "sub" / "b.png", grey(4, 4, 128));
        write_png(dir / "actual" / "sub" / "b.png", with_red_changed(grey(4, 4, 128), 2, 1));
        write_png(dir / "expected" / "c.png", grey(4, 4, 7));
        write_png(dir / "actual" / "e.png", grey(4, 4, 7));
        write_text(dir / "expected" / "notes.txt", "not an image\n");
    }
};

// ---- own suites: check/update --golden-dir --------------------------------------------------

TEST_F(GoldenSuite, OwnFolderUpdateThenCheckMatchesExactly) {
    make_own_suite();
    const RunResult r = mmm({"golden", "check", "--golden-dir", "suite", "--report-dir", "report"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "golden: tri                          ok\ngolden: all 1 scenes match exactly\n");
    EXPECT_EQ(r.err, "");
    EXPECT_FALSE(fs::exists(dir / "report"));
}

TEST_F(GoldenSuite, OwnFolderDifferenceFailsExactlyAndPassesWithinItsTolerance) {
    make_own_suite();
    const fs::path ref = dir / "suite" / "tri" / "expected.png";
    const imageio::ImageResult original = imageio::read_image(ref);
    ASSERT_TRUE(original.ok());
    write_png(ref, with_red_changed(original.image, 3, original.image.rgba[0] > 0.5f ? -2 : 2));
    const RunResult exact = mmm({"golden", "check", "--golden-dir", "suite", "--report-dir", "report"});
    EXPECT_EQ(exact.exit_code, 1);
    EXPECT_EQ(exact.out, "golden: tri                          FAIL expected.png: 3 pixels differ (0.293%), max "
                         "0.00784314 (2/255) at (0, 0, R)\n"
                         "golden: 1 of 1 scenes failed\n"
                         "golden: report: " + fs::absolute(dir / "report" / "index.html").string() + "\n");
    EXPECT_TRUE(fs::exists(dir / "report" / "tri" / "expected_png_diff.png"));

    write_text(dir / "suite" / "tolerances.json",
               R"({"images": {"tri/expected.png": {"fail": 0.004, "failpercent": 0.1, "why": "test"}}})");
    const RunResult fails = mmm({"golden", "check", "--golden-dir", "suite", "--report-dir", "report"});
    EXPECT_EQ(fails.exit_code, 1);
    EXPECT_NE(fails.out.find("FAIL expected.png: 3 pixels (0.293%) over fail 0.004 (allowed 0.1%), max 0.00784314"),
              std::string::npos)
        << fails.out;
    // The report: titled by its maker, counts and index first, the tolerance with its why, the
    // command that accepts, and a zoom on the worst pixel (a 3-pixel error is no longer a dot).
    const std::string page = read_text(dir / "report" / "index.html");
    EXPECT_NE(page.find("<h1>mmm golden check: 1 of 1 scenes failed</h1>"), std::string::npos);
    EXPECT_NE(page.find("tolerance: <code>fail 0.004, failpercent 0.1</code> &mdash; why: <span class=\"why\">test</span>"),
              std::string::npos);
    EXPECT_NE(page.find("<code class=\"accept-command\">mmm golden update --golden-dir suite tri</code>"),
              std::string::npos);
    EXPECT_LT(page.find("<ol class=\"index\">"), page.find("<table class=\"numbers\">"));
    EXPECT_LT(page.find("<table class=\"numbers\">"), page.find("tri/expected_png_actual.png"));
    EXPECT_NE(page.find("expected, &times;12 around (0, 0)"), std::string::npos);
    EXPECT_NE(page.find("actual (this build&#39;s render)"), std::string::npos);
    EXPECT_EQ(page.find("own goldens compare exactly"), std::string::npos);

    write_text(dir / "suite" / "tolerances.json", R"({"default": {"fail": 0.008}})");
    const RunResult passes = mmm({"golden", "check", "--golden-dir", "suite", "--report-dir", "report2"});
    EXPECT_EQ(passes.exit_code, 0) << passes.out;
    EXPECT_EQ(passes.out, "golden: tri                          ok\ngolden: all 1 scenes pass\n");
    EXPECT_FALSE(fs::exists(dir / "report2"));
}

TEST_F(GoldenSuite, OwnFolderSkippedSceneIsNotRendered) {
    make_own_suite();
    write_triangle_scene(dir / "suite", "broken");
    write_text(dir / "suite" / "broken" / "scene.json", R"({"mesh_a": "nothing.obj"})");
    write_text(dir / "suite" / "tolerances.json", R"({"images": {"broken/expected.png": {"skip": "mesh not ready"}}})");
    const RunResult r = mmm({"golden", "check", "--golden-dir", "suite"});
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(r.out, "golden: broken                       SKIP mesh not ready\n"
                     "golden: tri                          ok\n"
                     "golden: all 1 scenes pass, 1 skipped\n");
}

TEST_F(GoldenSuite, CheckHelpDocumentsGoldenDirJunitAndShard) {
    const RunResult r = mmm({"golden", "check", "--help"});
    EXPECT_EQ(r.exit_code, 0);
    for (const char* flag : {"--golden-dir", "your own in the same layout", "--junit", "--shard", "--report-dir"})
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag << "\n" << r.out;
    const RunResult top = mmm({"golden", "--help"});
    EXPECT_EQ(top.exit_code, 0);
    for (const char* text : {"check", "update", "list", "compare", "tolerances.json"})
        EXPECT_NE(top.out.find(text), std::string::npos) << text << "\n" << top.out;
}

// ---- tolerances.json errors ------------------------------------------------------------------

struct ToleranceCase {
    const char* text;
    const char* error;  ///< after "expected/tolerances.json:"
};

TEST_F(GoldenSuite, BadTolerancesFileIsAnInputErrorWithItsPlace) {
    make_compare_folders();
    const ToleranceCase cases[] = {
        {"{\"default\": {\"fail\": 0.1,}}", "1:26: error: invalid JSON: syntax error while parsing object key - "
                                            "unexpected '}'; expected string literal [invalid-tolerances]"},
        {"{\n  \"default\": {\"fial\": 0.1}\n}",
         "2:15: error: default.fial: unknown key (the keys are fail, warn, failpercent, warnpercent, hardfail, "
         "hardwarn, why) [invalid-tolerances]"},
        {"{\"images\": {\n \"a.png\": {\"fail\": -1}}}",
         "2:12: error: images[\"a.png\"].fail: must be a number >= 0, got -1 [invalid-tolerances]"},
        {"{\"images\": {\"a.png\": {\"failpercent\": 101}}}",
         "1:23: error: images[\"a.png\"].failpercent: must be between 0 and 100, got 101 [invalid-tolerances]"},
        {"{\"images\": {\"z.png\": {}}}",
         "1:13: error: images[\"z.png\"]: no reference image has this path (paths are relative to the folder, with "
         "'/') [invalid-tolerances]"},
        {"{\"default\": {\"fail\": \"0.1\"}}",
         "1:14: error: default.fail: must be a number, not string [invalid-tolerances]"},
        {"{\"default\": {}, \"default\": {}}", "1:17: error: default: duplicate key [invalid-tolerances]"},
        {"[1]", "1:1: error: the top level: must be an object, not array [invalid-tolerances]"},
        {"{\"images\": {\"a.png\": {\"skip\": \"\"}}}",
         "1:23: error: images[\"a.png\"].skip: must be a non-empty string (the reason) [invalid-tolerances]"},
    };
    for (const ToleranceCase& c : cases) {
        write_text(dir / "expected" / "tolerances.json", c.text);
        const RunResult r = mmm({"golden", "compare", "expected", "actual", "--junit", "out.xml"});
        EXPECT_EQ(r.exit_code, 2) << c.text;
        EXPECT_EQ(r.err, std::string("expected/tolerances.json:") + c.error + "\n") << c.text;
        EXPECT_EQ(r.out, "") << c.text;
        EXPECT_FALSE(fs::exists(dir / "out.xml"));
    }
}

TEST_F(GoldenSuite, TolerancesNestedTwentyThousandDeepAreRefusedBeforeParsing) {
    make_compare_folders();
    write_text(dir / "expected" / "tolerances.json",
               "{\"default\": {\"why\": " + std::string(20000, '[') + std::string(20000, ']') + "}}");
    const RunResult r = mmm({"golden", "compare", "expected", "actual"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "expected/tolerances.json:1:83: error: JSON nesting deeper than 64 [too-large]\n");
    EXPECT_EQ(r.out, "");
}

// ---- compare ---------------------------------------------------------------------------------

TEST_F(GoldenSuite, CompareReportsEachImageMissingAndExtra) {
    make_compare_folders();
    const RunResult r = mmm({"golden", "compare", "expected", "actual", "--report-dir", "report"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.out, "golden: a.png                        ok\n"
                     "golden: c.png                        FAIL missing: actual/c.png not found\n"
                     "golden: sub/b.png                    FAIL 2 pixels (12.5%) over fail 1e-06 (allowed 0%), max "
                     "0.00392157 (1/255) at (0, 0, R)\n"
                     "golden: e.png                        extra: only in actual, not compared\n"
                     "golden: 2 of 3 images failed (1 missing)\n"
                     "golden: report: " + fs::absolute(dir / "report" / "index.html").string() + "\n");
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(list_dir(dir / "report"), (std::vector<std::string>{"c_png", "index.html", "sub", "summary.json"}));
    EXPECT_EQ(list_dir(dir / "report" / "c_png"), (std::vector<std::string>{"expected.png"}));
    EXPECT_EQ(list_dir(dir / "report" / "sub" / "b_png"), (std::vector<std::string>{"actual.png", "diff.png", "expected.png"}));
    EXPECT_EQ(pixel_hash(dir / "report" / "sub" / "b_png" / "actual.png"), pixel_hash(dir / "actual" / "sub" / "b.png"));
    const std::string page = read_text(dir / "report" / "index.html");
    EXPECT_NE(page.find("sub/b_png/diff.png"), std::string::npos);
    EXPECT_NE(page.find("missing: actual/c.png not found"), std::string::npos);
    // Titled by what made it, the counts first, the tolerance and the command that accepts.
    EXPECT_NE(page.find("<h1>mmm golden compare: 2 of 3 images failed</h1>"), std::string::npos);
    EXPECT_LT(page.find("id=\"count-failed\">2<"), page.find("sub/b_png/actual.png"));
    EXPECT_NE(page.find("tolerance: <code>fail 1e-06, failpercent 0</code>"), std::string::npos);
    EXPECT_NE(page.find("<code class=\"accept-command\">cp actual/sub/b.png expected/sub/b.png</code>"), std::string::npos);
    EXPECT_NE(page.find("actual (actual)"), std::string::npos);
    EXPECT_EQ(page.find("own goldens compare exactly"), std::string::npos);
    EXPECT_EQ(page.find("this build"), std::string::npos);
}

TEST_F(GoldenSuite, CompareWithinToleranceAndAllPresentPasses) {
    make_compare_folders();
    write_png(dir / "actual" / "c.png", grey(4, 4, 7));
    write_text(dir / "expected" / "tolerances.json",
               R"({"default": {"warn": 0}, "images": {"sub/b.png": {"fail": 0.004, "why": "one step of rounding"}}})");
    const RunResult r = mmm({"golden", "compare", "expected", "actual", "--report-dir", "report"});
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(r.out, "golden: a.png                        ok\n"
                     "golden: c.png                        ok\n"
                     "golden: sub/b.png                    WARN 2 pixels over warn 0, max 0.00392157\n"
                     "golden: e.png                        extra: only in actual, not compared\n"
                     "golden: all 3 images pass\n");
    EXPECT_FALSE(fs::exists(dir / "report"));
}

TEST_F(GoldenSuite, CompareInsideItsOwnFolderDoesNotTakeTheReportAsImages) {
    make_compare_folders();
    for (int run = 0; run < 2; ++run) {
        const RunResult r = run_mmm({"golden", "compare", ".", "../actual", "--report-dir", "report"}, dir / "expected");
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_NE(r.out.find("golden: 2 of 3 images failed (1 missing)\n"), std::string::npos) << r.out;
        EXPECT_EQ(r.out.find("report/"), r.out.rfind("report/")) << r.out;  // only the "golden: report:" line
    }
}

TEST_F(GoldenSuite, CompareSizeAndUnreadableActualFailThatImage) {
    write_png(dir / "expected" / "a.png", grey(4, 4, 1));
    write_png(dir / "actual" / "a.png", grey(2, 4, 1));
    write_png(dir / "expected" / "b.png", grey(4, 4, 1));
    write_text(dir / "actual" / "b.png", "not a png");
    const RunResult r = mmm({"golden", "compare", "expected", "actual", "--report-dir", "report"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.out.find("golden: a.png                        FAIL size: expected is 4x4, actual is 2x4\n"),
              std::string::npos) << r.out;
    EXPECT_NE(r.out.find("golden: b.png                        FAIL actual image unreadable: actual/b.png"),
              std::string::npos) << r.out;
    EXPECT_NE(r.out.find("golden: 2 of 2 images failed\n"), std::string::npos) << r.out;
}

TEST_F(GoldenSuite, CompareUsageAndInputErrorsExit2) {
    write_png(dir / "expected" / "a.png", grey(4, 4, 1));
    fs::create_directories(dir / "empty");
    const struct {
        std::vector<std::string> args;
        std::string err;
    } cases[] = {
        {{"golden", "compare", "nothing", "expected"}, "nothing: error: not found [file-unreadable]\n"},
        {{"golden", "compare", "expected", "nothing"}, "nothing: error: not found [file-unreadable]\n"},
        {{"golden", "compare", "expected/a.png", "expected"}, "expected/a.png: error: EXPECTED_DIR is not a folder [wrong-format]\n"},
        {{"golden", "compare", "empty", "expected"}, "empty: error: no images (PNG, EXR, ...) in it [image-missing]\n"},
        {{"golden", "compare", "expected", "expected", "--junit", "empty"}, "empty: error: is a directory [output-unwritable]\n"},
    };
    for (const auto& c : cases) {
        const RunResult r = mmm(c.args);
        EXPECT_EQ(r.exit_code, 2) << c.args[2];
        EXPECT_EQ(r.err, c.err);
        EXPECT_EQ(r.out, "");
    }
    EXPECT_EQ(mmm({"golden", "compare", "expected"}).exit_code, 2);
}

// ---- --junit ---------------------------------------------------------------------------------

TEST_F(GoldenSuite, CompareJunitNamesEveryImageWithEscapedNamesAndTheMetrics) {
    make_compare_folders();
    const std::string odd = "q\"&<'>.png";
    write_png(dir / "expected" / odd, grey(2, 2, 9));
    write_png(dir / "actual" / odd, grey(2, 2, 9));
    write_png(dir / "expected" / "skip.png", grey(2, 2, 9));
    write_text(dir / "expected" / "tolerances.json", R"({"images": {"skip.png": {"skip": "known <bad>"}}})");
    const RunResult r = mmm({"golden", "compare", "expected", "actual", "--report-dir", "report", "--junit", "out.xml"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(read_text(dir / "out.xml"),
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<testsuite name=\"mmm golden compare\" tests=\"5\" failures=\"2\" errors=\"0\" skipped=\"1\">\n"
              "  <testcase classname=\"mmm golden compare\" name=\"a.png\"/>\n"
              "  <testcase classname=\"mmm golden compare\" name=\"c.png\">\n"
              "    <failure message=\"missing: actual/c.png not found\">missing: actual/c.png not found\n</failure>\n"
              "  </testcase>\n"
              "  <testcase classname=\"mmm golden compare\" name=\"q&quot;&amp;&lt;&apos;&gt;.png\"/>\n"
              "  <testcase classname=\"mmm golden compare\" name=\"skip.png\">\n"
              "    <skipped message=\"known &lt;bad&gt;\"/>\n"
              "  </testcase>\n"
              "  <testcase classname=\"mmm golden compare\" name=\"sub/b.png\">\n"
              "    <failure message=\"2 pixels (12.5%) over fail 1e-06 (allowed 0%), max 0.00392157 (1/255) at (0, 0, "
              "R)\">2 pixels (12.5%) over fail 1e-06 (allowed 0%), max 0.00392157 (1/255) at (0, 0, R)\n</failure>\n"
              "  </testcase>\n"
              "</testsuite>\n");
}

TEST_F(GoldenSuite, CheckJunitHasATestcasePerScene) {
    make_own_suite();
    write_triangle_scene(dir / "suite", "norefs");
    const RunResult r = mmm({"golden", "check", "--golden-dir", "suite", "--report-dir", "report", "--junit", "j.xml"});
    EXPECT_EQ(r.exit_code, 1);
    const std::string missing = (fs::path("suite") / "norefs" / "expected.png").string() +
                                " is missing (mmm golden update --golden-dir suite norefs)";
    EXPECT_EQ(read_text(dir / "j.xml"),
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<testsuite name=\"mmm golden check\" tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"0\">\n"
              "  <testcase classname=\"mmm golden check\" name=\"norefs\">\n"
              "    <failure message=\"expected.png: " + missing + "\">expected.png: " + missing + "\n</failure>\n"
              "  </testcase>\n"
              "  <testcase classname=\"mmm golden check\" name=\"tri\"/>\n"
              "</testsuite>\n");
}

TEST_F(GoldenSuite, CheckJunitNamesTheLoadErrorOfASceneThatCannotRender) {
    write_text(dir / "suite" / "broken" / "scene.json", R"({"mesh_a": "nothing.obj"})");
    const RunResult r = mmm({"golden", "check", "--golden-dir", "suite", "--report-dir", "report", "--junit", "j.xml"});
    EXPECT_EQ(r.exit_code, 1);
    const std::string xml = read_text(dir / "j.xml");
    const std::string open = "  <testcase classname=\"mmm golden check\" name=\"broken\">\n"
                             "    <failure message=\"scene.json: suite/broken/nothing.obj: error: ";
    EXPECT_NE(xml.find(open), std::string::npos) << xml;
    EXPECT_NE(xml.find(" [file-unreadable]\">scene.json: suite/broken/nothing.obj: error: "), std::string::npos) << xml;
    EXPECT_NE(xml.find("tests=\"1\" failures=\"1\" errors=\"0\" skipped=\"0\""), std::string::npos) << xml;
}

TEST_F(GoldenSuite, JunitWriteThatFailsKeepsTheOldFileAndLeavesNoTemporary) {
    for (int i = 0; i < 40; ++i) {
        const std::string name = "image_with_a_long_name_" + std::to_string(i) + ".png";
        write_png(dir / "expected" / name, grey(2, 2, i));
        write_png(dir / "actual" / name, grey(2, 2, i));
    }
    write_text(dir / "out" / "j.xml", "OLD\n");
    const RunResult r = mmm({"golden", "compare", "expected", "actual", "--junit", "out/j.xml"}, RunOptions{2048, {}});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "out/j.xml: error: cannot write out/j.xml: File too large [output-unwritable]\n");
    EXPECT_EQ(read_text(dir / "out" / "j.xml"), "OLD\n");
    EXPECT_EQ(list_dir(dir / "out"), std::vector<std::string>{"j.xml"});
    const RunResult ok = mmm({"golden", "compare", "expected", "actual", "--junit", "out/j.xml"});
    EXPECT_EQ(ok.exit_code, 0);
    EXPECT_NE(read_text(dir / "out" / "j.xml").find("tests=\"40\" failures=\"0\""), std::string::npos);
}

// ---- --shard ---------------------------------------------------------------------------------

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
        lines.push_back(text.substr(start, end - start));
    return lines;
}

TEST_F(GoldenSuite, ShardsOfTheGoldenSuiteAreDisjointAndCoverItExactlyOnce) {
    std::vector<std::string> scenes;
    for (const fs::directory_entry& e : fs::directory_iterator(golden_dir()))
        if (fs::exists(e.path() / "scene.json")) scenes.push_back(e.path().filename().string());
    std::sort(scenes.begin(), scenes.end());
    ASSERT_GT(scenes.size(), 30u);
    const RunResult all = mmm({"golden", "list", "--golden-dir", golden_dir().string()});
    ASSERT_EQ(all.exit_code, 0) << all.err;
    EXPECT_EQ(lines_of(all.out), scenes);
    for (const int n : {1, 2, 3, 7}) {
        std::vector<std::string> seen;
        for (int k = 1; k <= n; ++k) {
            const std::string shard = std::to_string(k) + "/" + std::to_string(n);
            const RunResult r = mmm({"golden", "list", "--golden-dir", golden_dir().string(), "--shard", shard});
            ASSERT_EQ(r.exit_code, 0) << shard << r.err;
            const std::vector<std::string> part = lines_of(r.out);
            for (const std::string& name : part) EXPECT_EQ(cli::shard_of(name, static_cast<std::uint64_t>(n)), k) << name;
            seen.insert(seen.end(), part.begin(), part.end());
        }
        std::sort(seen.begin(), seen.end());
        EXPECT_EQ(seen, scenes) << "N = " << n;  // sorted equal: every scene once, none twice
    }
}

TEST_F(GoldenSuite, ShardOfANameDependsOnItAlone) {
    EXPECT_EQ(cli::fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(cli::fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(cli::fnv1a64("foobar"), 0x85944171f73967e8ull);
    const std::vector<std::string> before{"cube_t0", "cube_t1", "debug_uv", "fill_rule_fan", "morph", "tex_floor"};
    std::vector<std::string> after = before;
    after.insert(after.begin() + 2, "a_new_scene");
    for (std::uint64_t k = 1; k <= 3; ++k) {
        std::vector<std::string> moved = cli::names_in_shard(after, {k, 3});
        moved.erase(std::remove(moved.begin(), moved.end(), "a_new_scene"), moved.end());
        EXPECT_EQ(moved, cli::names_in_shard(before, {k, 3}));
    }
}

TEST_F(GoldenSuite, BadShardValuesAreUsageErrors) {
    write_triangle_scene(dir / "suite");
    const struct {
        const char* value;
        const char* message;
    } cases[] = {
        {"0/3", "--shard 0/3: K must be between 1 and N (3)"},
        {"4/3", "--shard 4/3: K must be between 1 and N (3)"},
        {"a/b", "--shard a/b: must be K/N, two whole numbers such as 2/5"},
        {"1/0", "--shard 1/0: N must be at least 1"},
        {"2", "--shard 2: must be K/N, two whole numbers such as 2/5"},
        {"-1/3", "--shard -1/3: must be K/N, two whole numbers such as 2/5"},
        {"1/3/", "--shard 1/3/: must be K/N, two whole numbers such as 2/5"},
    };
    for (const auto& c : cases) {
        const std::vector<std::vector<std::string>> commands{
            {"golden", "check", "--golden-dir", "suite", "--shard", c.value},
            {"golden", "update", "--all", "--golden-dir", "suite", "--shard", c.value},
            {"golden", "list", "--golden-dir", "suite", "--shard", c.value},
            {"golden", "compare", "suite", "suite", "--shard", c.value},
        };
        for (const std::vector<std::string>& args : commands) {
            const RunResult r = mmm(args);
            EXPECT_EQ(r.exit_code, 2) << args[1] << " " << c.value;
            EXPECT_EQ(r.err, std::string("mmm golden: error: ") + c.message + " [usage]\n") << args[1];
            EXPECT_EQ(r.out, "") << args[1];
        }
    }
    EXPECT_FALSE(fs::exists(dir / "suite" / "tri" / "expected.png"));
}

TEST_F(GoldenSuite, CheckUpdateAndComparePrintTheirShard) {
    for (const char* name : {"s1", "s2", "s3", "s4"}) write_triangle_scene(dir / "suite", name);
    std::vector<std::string> all{"s1", "s2", "s3", "s4"};
    const std::vector<std::string> part = cli::names_in_shard(all, {2, 2});
    const RunResult update = mmm({"golden", "update", "--all", "--golden-dir", "suite", "--shard", "2/2"});
    ASSERT_EQ(update.exit_code, 0) << update.err;
    std::string expected = "golden: shard 2/2: " + std::to_string(part.size()) + " of 4 scenes\n";
    for (const std::string& name : part) expected += "golden: " + name + "/expected.png: new\n";
    EXPECT_EQ(update.out, expected);
    for (const std::string& name : all)
        EXPECT_EQ(fs::exists(dir / "suite" / name / "expected.png"), std::count(part.begin(), part.end(), name) == 1);

    const RunResult check = mmm({"golden", "check", "--golden-dir", "suite", "--shard", "2/2"});
    EXPECT_EQ(check.exit_code, 0) << check.out;
    std::string check_out = "golden: shard 2/2: " + std::to_string(part.size()) + " of 4 scenes\n";
    for (const std::string& name : part) check_out += "golden: " + name + std::string(29 - name.size(), ' ') + "ok\n";
    check_out += "golden: all " + std::to_string(part.size()) + " scenes match exactly\n";
    EXPECT_EQ(check.out, check_out);

    // compare: the union of the shards' lines is every image once
    for (int i = 0; i < 9; ++i) {
        const std::string name = std::string("i").append(std::to_string(i)).append(".png");
        write_png(dir / "expected" / name, grey(2, 2, i));
        write_png(dir / "actual" / name, grey(2, 2, i));
    }
    std::multiset<std::string> seen;
    std::size_t counted = 0;
    for (int k = 1; k <= 3; ++k) {
        const RunResult r = mmm({"golden", "compare", "expected", "actual", "--shard", std::to_string(k) + "/3"});
        EXPECT_EQ(r.exit_code, 0);
        const std::vector<std::string> lines = lines_of(r.out);
        ASSERT_GE(lines.size(), 2u);
        const std::size_t n = lines.size() - 2;
        EXPECT_EQ(lines.front(), "golden: shard " + std::to_string(k) + "/3: " + std::to_string(n) + " of 9 images");
        EXPECT_EQ(lines.back(), "golden: all " + std::to_string(n) + " images pass");
        for (std::size_t i = 1; i + 1 < lines.size(); ++i) seen.insert(lines[i]);
        counted += n;
    }
    EXPECT_EQ(counted, 9u);
    std::multiset<std::string> want;
    for (int i = 0; i < 9; ++i) want.insert("golden: i" + std::to_string(i) + ".png" + std::string(23, ' ') + "ok");
    EXPECT_EQ(seen, want);
}

}  // namespace
}  // namespace mmm::test

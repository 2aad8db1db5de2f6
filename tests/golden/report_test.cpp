// `mmm golden` end to end on a scene made here: update writes a reference that check then
// matches exactly; a reference with a known number of altered pixels fails with exactly that
// count and an HTML report; the report opens in headless Chromium with every image decoded.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "mmm/imageio/imageio.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using mmm::test::run;

using mmm::test::quoted;

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

/// A golden folder with one 64x64 scene: an unlit triangle with vertex colours.
fs::path make_golden_dir(const std::string& name) {
    const fs::path root = fs::path(::testing::TempDir()) / name;
    fs::remove_all(root);
    fs::create_directories(root / "tri");
    write_text(root / "tri" / "tri.obj",
               "v -0.8 -0.7 0 1 0 0\nv 0.9 -0.5 0 0 1 0\nv -0.1 0.85 0 0 0 1\nf 1 2 3\n");
    write_text(root / "tri" / "scene.json",
               R"({"description": "a test triangle", "mesh_a": "tri.obj", "size": [64, 64], "lighting": false,)"
               R"( "camera": {"eye": [0, 0, 2.5], "target": [0, 0, 0]}})");
    return root;
}

std::string golden(const fs::path& root, const std::string& rest) {
    std::string command("env -u CI ");
    command += quoted(MMM_EXE) + " golden " + rest + " --golden-dir " + quoted(root);
    return command;
}

/// Inverts the 8-bit value of `count` pixels of row 10 (v -> 1 - v never equals v for v = k/255).
void alter_pixels(const fs::path& png, int count) {
    auto r = mmm::imageio::read_image(png);
    ASSERT_TRUE(r.ok());
    for (int x = 0; x < count; ++x) {
        float& red = r.image.rgba[(10 * static_cast<std::size_t>(r.image.width) + static_cast<std::size_t>(x)) * 4];
        red = 1.0f - red;
    }
    ASSERT_EQ(mmm::imageio::write_image(png, r.image), "");
}

TEST(GoldenCommand, UpdateThenCheckMatchesExactly) {
    const fs::path root = make_golden_dir("mmm_golden_roundtrip");
    const auto update = run(golden(root, "update tri") + " 2>&1");
    ASSERT_EQ(update.exit_code, 0) << update.text;
    EXPECT_NE(update.text.find("tri/expected.png: new"), std::string::npos) << update.text;
    const auto again = run(golden(root, "update tri") + " 2>&1");
    EXPECT_NE(again.text.find("tri/expected.png: unchanged"), std::string::npos) << again.text;
    const auto check = run(golden(root, std::string("check tri --report-dir ").append(quoted(root / "report"))) + " 2>&1");
    EXPECT_EQ(check.exit_code, 0) << check.text;
    EXPECT_FALSE(fs::exists(root / "report" / "index.html"));
}

TEST(GoldenCommand, UpdateRefusesInCiAndTouchesNothing) {
    const fs::path root = make_golden_dir("mmm_golden_ci");
    ASSERT_EQ(run(golden(root, "update tri")).exit_code, 0);
    alter_pixels(root / "tri" / "expected.png", 3);
    const std::string before = read_text(root / "tri" / "expected.png");
    const auto out = run(std::string("CI=true ").append(quoted(MMM_EXE)) + " golden update tri --golden-dir " + quoted(root) + " 2>&1");
    EXPECT_EQ(out.exit_code, 2) << out.text;
    EXPECT_NE(out.text.find("CI"), std::string::npos) << out.text;
    EXPECT_EQ(read_text(root / "tri" / "expected.png"), before);
}

TEST(GoldenCommand, UpdateNeedsSceneNamesOrAll) {
    const fs::path root = make_golden_dir("mmm_golden_names");
    EXPECT_EQ(run(golden(root, "update") + " 2>&1").exit_code, 2);
    EXPECT_EQ(run(golden(root, "check nosuchscene") + " 2>&1").exit_code, 2);
}

/// Runs the failing check the report tests look at; returns the report folder.
fs::path failing_check(const std::string& name, int altered) {
    const fs::path root = make_golden_dir(name);
    EXPECT_EQ(run(golden(root, "update tri")).exit_code, 0);
    alter_pixels(root / "tri" / "expected.png", altered);
    const fs::path report = root / "report";
    const auto out = run(golden(root, std::string("check --report-dir ").append(quoted(report))) + " 2>&1");
    EXPECT_EQ(out.exit_code, 1) << out.text;
    EXPECT_NE(out.text.find(std::to_string(altered) + " pixels differ"), std::string::npos) << out.text;
    return report;
}

TEST(GoldenReport, FailingSceneGetsExpectedActualDiffAndTheNumbers) {
    const fs::path report = failing_check("mmm_golden_report", 7);
    const std::string html = read_text(report / "index.html");
    EXPECT_NE(html.find("1 of 1 scenes failed"), std::string::npos);
    EXPECT_NE(html.find("a test triangle"), std::string::npos);
    EXPECT_NE(html.find("7 of 4096"), std::string::npos);  // the pixel count in the numbers table
    for (const char* file : {"expected_png_expected.png", "expected_png_actual.png", "expected_png_diff.png"}) {
        EXPECT_TRUE(fs::exists(report / "tri" / file)) << file;
        EXPECT_NE(html.find(std::string("tri/") + file), std::string::npos) << file;
    }
    EXPECT_NE(html.find("swipe-slider"), std::string::npos);
    EXPECT_NE(html.find("class=\"flip\""), std::string::npos);
}

TEST(GoldenReport, ImagesLoadInHeadlessChromium) {
    const fs::path chromium = MMM_CHROMIUM;
    if (chromium.empty() || !fs::exists(chromium))
        GTEST_SKIP() << "chromium not found: install Debian's chromium (tools/install-deps.sh, MMM_WITH_BROWSER=1)";
    const fs::path report = failing_check("mmm_golden_browser", 12);
    const fs::path profile = report / "chromium-profile";
    // Headless, no network, no first-run work; the virtual time budget lets the load event run
    // before the DOM is dumped.
    const std::string browser = quoted(chromium) +
                                " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                                " --disable-background-networking --disable-component-update --disable-sync"
                                " --virtual-time-budget=5000 --user-data-dir=" + quoted(profile);
    const std::string url = "'file://" + fs::absolute(report / "index.html").string() + "'";
    const auto dom = run(browser + " --dump-dom " + url + " 2>/dev/null");
    ASSERT_EQ(dom.exit_code, 0);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(dom.text, m, std::regex(R"re(<p id="image-check"([^>]*)>([^<]*)<)re"))) << dom.text;
    const std::string attributes = m[1];
    const std::string sentence = m[2];
    std::smatch loaded, total;
    ASSERT_TRUE(std::regex_search(attributes, loaded, std::regex(R"re(data-loaded="(\d+)")re")));
    ASSERT_TRUE(std::regex_search(attributes, total, std::regex(R"re(data-total="(\d+)")re")));
    // expected, actual, difference, the two stacked in the swipe control, and the three zooms
    EXPECT_EQ(total[1], "8");
    EXPECT_EQ(loaded[1], "8") << sentence;
    EXPECT_EQ(sentence, "All 8 images loaded.");

    // A screenshot for people to look at (kept in the build folder), and a check that it is
    // not blank: the report's dark background plus bright images.
    const fs::path shot = fs::path(MMM_TEST_OUTPUT_DIR) / "golden_report_screenshot.png";
    fs::remove(shot);
    const auto s = run(browser + " --window-size=1280,900 --screenshot=" + quoted(shot) + " " + url + " 2>/dev/null");
    ASSERT_EQ(s.exit_code, 0);
    const auto image = mmm::imageio::read_image(shot);
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(image.image.width, 1280);
    EXPECT_EQ(image.image.height, 900);
    float lo = 1.0f, hi = 0.0f;
    for (std::size_t i = 0; i < image.image.rgba.size(); i += 4) {
        lo = std::min(lo, image.image.rgba[i + 1]);
        hi = std::max(hi, image.image.rgba[i + 1]);
    }
    EXPECT_LT(lo, 0.2f);
    EXPECT_GT(hi, 0.8f);
}

}  // namespace

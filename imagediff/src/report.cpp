// The golden report page. Plain string building: the page has to open from a build folder
// with no server and no network, so everything but the images is inline.
#include "mmm/imagediff/report.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

namespace mmm::imagediff {
namespace {

constexpr const char* k_style = R"(
body { font: 14px/1.45 system-ui, sans-serif; background: #1d1f21; color: #ddd; margin: 1.5em; }
h1 { font-size: 20px; }
h2 { font-size: 16px; margin-top: 2em; padding-top: 1em; border-top: 1px solid #444; }
.row { display: flex; gap: 14px; flex-wrap: wrap; align-items: flex-start; }
figure { margin: 0; }
figcaption { font-size: 12px; color: #aaa; max-width: 512px; }
/* Pixels stay square when enlarged: a one-pixel error must stay one visible block. The checker
   shows through transparent pixels. */
img { image-rendering: pixelated; display: block;
      background: repeating-conic-gradient(#555 0 25%, #333 0 50%) 0 0 / 16px 16px; }
.swipe { position: relative; display: inline-block; cursor: ew-resize; }
.swipe img.top { position: absolute; left: 0; top: 0; clip-path: inset(0 50% 0 0); }
.controls { margin-top: 4px; font-size: 12px; }
table { border-collapse: collapse; margin-top: 10px; }
th, td { padding: 2px 10px; border-bottom: 1px solid #333; text-align: left; }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
.fail { color: #ff6b6b; } .warn { color: #ffc857; } .pass { color: #7bd88f; }
#image-check.bad { color: #ff6b6b; font-weight: bold; }
.sheet { display: grid; grid-template-columns: repeat(auto-fill, 272px); gap: 14px; }
.sheet figcaption { font-size: 11px; }
.sheet b { color: #ddd; }
a { color: #8ab4f8; }
table.counts { margin: 0 0 10px; }
ol.index { margin-top: 4px; }
code { background: #2a2d30; padding: 1px 5px; border-radius: 3px; }
.zoom-window { position: relative; overflow: hidden; }
.zoom-window img.zoom { position: absolute; max-width: none; }
.zoom-window .worst { position: absolute; box-sizing: border-box; outline: 2px solid #00e5ff; }
.review .decision { margin-left: 8px; color: #aaa; }
)";

// The review page only (served at /TOKEN/, so the relative URLs carry the token): Accept and
// Reject post the scene's name; the server's answer replaces the section's decision text.
constexpr const char* k_review_script = R"(
(function () {
  function post(what, body) {
    return fetch(what, {
      method: 'POST', headers: {'Content-Type': 'application/x-www-form-urlencoded'}, body: body
    }).then(function (r) { return r.text().then(function (t) { return (r.ok ? '' : 'error: ') + t; }); });
  }
  document.querySelectorAll('p.review').forEach(function (p) {
    var decision = p.querySelector('.decision');
    ['accept', 'reject'].forEach(function (what) {
      p.querySelector('button.' + what).addEventListener('click', function () {
        decision.textContent = 'working...';
        post(what, 'scene=' + encodeURIComponent(p.dataset.scene)).then(function (t) { decision.textContent = t; });
      });
    });
  });
  document.getElementById('done').addEventListener('click', function () {
    post('done', '').then(function (t) { document.body.dataset.done = 'yes'; document.getElementById('done').textContent = t; });
  });
})();
)";

// The swipe shows `actual` left of the slider and `expected` right of it; the flip button
// shows one image whole, then the other, so an alternating blink reveals small shifts.
constexpr const char* k_script = R"(
(function () {
  function setSplit(figure, percent) {
    figure.querySelector('img.top').style.clipPath = 'inset(0 ' + (100 - percent) + '% 0 0)';
  }
  document.querySelectorAll('figure.compare').forEach(function (figure) {
    var slider = figure.querySelector('input.swipe-slider');
    var label = figure.querySelector('.showing');
    slider.addEventListener('input', function () { setSplit(figure, slider.value); label.textContent = 'swipe'; });
    figure.querySelector('.swipe').addEventListener('mousemove', function (e) {
      if (!e.buttons) return;
      var box = e.currentTarget.getBoundingClientRect();
      slider.value = Math.round(100 * (e.clientX - box.left) / box.width);
      setSplit(figure, slider.value);
    });
    figure.querySelector('button.flip').addEventListener('click', function () {
      var showActual = label.textContent !== 'actual';
      slider.value = showActual ? 100 : 0;
      setSplit(figure, slider.value);
      label.textContent = showActual ? 'actual' : 'expected';
    });
  });
  window.addEventListener('load', function () {
    var images = document.querySelectorAll('img');
    var loaded = 0, broken = [];
    images.forEach(function (img) {
      if (img.complete && img.naturalWidth > 0) loaded++; else broken.push(img.getAttribute('src'));
    });
    var check = document.getElementById('image-check');
    check.dataset.loaded = loaded;
    check.dataset.total = images.length;
    check.textContent = loaded === images.length
        ? 'All ' + images.length + ' images loaded.'
        : (images.length - loaded) + ' of ' + images.length + ' images did not load: ' + broken.join(', ');
    if (loaded !== images.length) check.className = 'bad';
  });
})();
)";

std::string number(const char* format, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, value);
    return buffer;
}

/// Enlarge small renders so single pixels can be seen; big ones stay at their size.
int display_width(const ReportEntry& e) {
    const int w = e.compared ? e.stats.width : 256;
    return w <= 320 ? 2 * w : w;
}

void figure(std::ostringstream& out, const std::string& src, const std::string& css_class, const std::string& caption,
            int width) {
    out << "<figure><img class=\"" << css_class << "\" src=\"" << html_escape(src) << "\" alt=\"" << css_class
        << "\" style=\"width:" << width << "px\"><figcaption>" << caption << "</figcaption></figure>\n";
}

void compare_figure(std::ostringstream& out, const ReportEntry& e, int width) {
    out << "<figure class=\"compare\"><div class=\"swipe\">"
        << "<img class=\"bottom\" src=\"" << html_escape(e.expected_image) << "\" alt=\"expected\" style=\"width:" << width
        << "px\"><img class=\"top\" src=\"" << html_escape(e.actual_image) << "\" alt=\"actual\" style=\"width:" << width
        << "px\"></div>\n<div class=\"controls\"><input type=\"range\" class=\"swipe-slider\" min=\"0\" max=\"100\" "
           "value=\"50\"> <button class=\"flip\">flip</button> showing: <span class=\"showing\">swipe</span></div>"
        << "<figcaption>swipe: actual left of the split, expected right of it (drag on the image or use the "
           "slider); flip shows one whole, then the other</figcaption></figure>\n";
}

void numbers_table(std::ostringstream& out, const ReportEntry& e) {
    const DiffStats& s = e.stats;
    static const char* const channels[] = {"R", "G", "B", "A"};
    const char* verdict = verdict_name(s.verdict);
    out << "<table class=\"numbers\">\n"
        << "<tr><th>result</th><td class=\"n " << verdict << "\">" << verdict << "</td></tr>\n"
        << "<tr><th>pixels differing</th><td class=\"n\">" << s.over_fail << " of " << s.pixels << " ("
        << number("%.4g", s.over_fail_percent()) << "%)</td></tr>\n"
        << "<tr><th>max difference</th><td class=\"n\">" << number("%.6g", s.max_diff) << " = "
        << number("%.4g", s.max_diff * 255.0) << "/255";
    if (s.max_diff != 0.0) {
        out << " at (" << s.max_x << ", " << s.max_y << ", " << channels[s.max_channel & 3] << "): expected "
            << number("%.6g", static_cast<double>(s.max_a)) << ", actual " << number("%.6g", static_cast<double>(s.max_b));
    }
    out << "</td></tr>\n"
        << "<tr><th>mean error</th><td class=\"n\">" << number("%.6g", s.mean) << "</td></tr>\n"
        << "<tr><th>RMS error</th><td class=\"n\">" << number("%.6g", s.rms) << "</td></tr>\n"
        << "<tr><th>PSNR</th><td class=\"n\">" << number("%.4g", s.psnr) << " dB</td></tr>\n"
        << "<tr><th>SSIM (luminance, 8&times;8)</th><td class=\"n\">" << number("%.6f", s.ssim) << "</td></tr>\n"
        << "</table>\n";
}

/// The magnified crop around the worst pixel of one image: a k_zoom_pixels square shown
/// k_zoom_scale times larger through a window onto the whole image, with the worst pixel
/// outlined. The image is the same file as the full-size figure, so nothing more is written.
void zoom_figure(std::ostringstream& out, const std::string& src, const std::string& caption, const ReportEntry& e) {
    const DiffStats& s = e.stats;
    const ZoomOrigin o = zoom_origin(s.max_x, s.max_y, s.width, s.height);
    const int window_width = std::min(k_zoom_pixels, s.width) * k_zoom_scale;
    const int window_height = std::min(k_zoom_pixels, s.height) * k_zoom_scale;
    out << "<figure class=\"zoom\"><div class=\"zoom-window\" style=\"width:" << window_width
        << "px;height:" << window_height << "px\"><img class=\"zoom\" src=\"" << html_escape(src) << "\" alt=\"zoom of " << caption
        << "\" style=\"width:" << s.width * k_zoom_scale << "px;left:" << -o.x * k_zoom_scale
        << "px;top:" << -o.y * k_zoom_scale << "px\"><div class=\"worst\" style=\"left:" << (s.max_x - o.x) * k_zoom_scale
        << "px;top:" << (s.max_y - o.y) * k_zoom_scale << "px;width:" << k_zoom_scale << "px;height:" << k_zoom_scale
        << "px\"></div></div><figcaption>" << caption << ", &times;" << k_zoom_scale << " around (" << s.max_x << ", "
        << s.max_y << ")</figcaption></figure>\n";
}

void zoom_row(std::ostringstream& out, const ReportEntry& e, const ReportPage& page) {
    if (!e.compared || e.stats.max_diff == 0.0 || e.stats.width <= 0 || e.stats.height <= 0) return;
    out << "<h3>Zoom on the worst pixel</h3>\n<div class=\"row\">\n";
    if (!e.expected_image.empty()) zoom_figure(out, e.expected_image, "expected", e);
    if (!e.actual_image.empty()) zoom_figure(out, e.actual_image, html_escape(page.actual_label), e);
    if (!e.diff_image.empty()) zoom_figure(out, e.diff_image, "difference", e);
    out << "</div>\n";
}

/// The rule the image was held to and why, then the command that accepts the new image.
void tolerance_and_accept(std::ostringstream& out, const ReportEntry& e) {
    if (!e.tolerance.empty()) {
        out << "<p class=\"tolerance\">tolerance: <code>" << html_escape(e.tolerance) << "</code>";
        if (!e.why.empty()) out << " &mdash; why: <span class=\"why\">" << html_escape(e.why) << "</span>";
        out << "</p>\n";
    }
    if (!e.accept_command.empty()) {
        out << "<p class=\"accept\">accept this image as the new reference: <code class=\"accept-command\">"
            << html_escape(e.accept_command) << "</code></p>\n";
    }
}

void review_buttons(std::ostringstream& out, const ReportEntry& e) {
    out << "<p class=\"review\" data-scene=\"" << html_escape(e.scene) << "\"><button class=\"accept\">Accept</button> "
        << "<button class=\"reject\">Reject</button> <span class=\"decision\">undecided</span></p>\n";
}

void scene_section(std::ostringstream& out, const ReportEntry& e, const ReportPage& page) {
    out << "<section class=\"scene\" id=\"scene-" << html_escape(e.scene) << "\">\n<h2>" << html_escape(e.scene);
    if (!e.reference_name.empty()) out << " <small>" << html_escape(e.reference_name) << "</small>";
    out << "</h2>\n";
    if (!e.description.empty()) out << "<p>" << html_escape(e.description) << "</p>\n";
    if (!e.problem.empty()) out << "<p class=\"fail\">" << html_escape(e.problem) << "</p>\n";
    if (e.compared) numbers_table(out, e);
    tolerance_and_accept(out, e);
    if (!page.review_token.empty()) review_buttons(out, e);
    const int width = display_width(e);
    out << "<div class=\"row\">\n";
    if (!e.expected_image.empty()) figure(out, e.expected_image, "expected", "expected (" + html_escape(e.reference_name) + ")", width);
    if (!e.actual_image.empty()) figure(out, e.actual_image, "actual", html_escape(page.actual_label), width);
    if (!e.diff_image.empty()) {
        figure(out, e.diff_image, "diff",
               "difference: black = equal; dark blue &rarr; red &rarr; yellow &rarr; white up to the error at full "
               "scale written under the bar",
               width);
    }
    if (!e.expected_image.empty() && !e.actual_image.empty()) compare_figure(out, e, width);
    out << "</div>\n";
    zoom_row(out, e, page);
    out << "</section>\n";
}

/// One line of the index: a link to the section and its one-line outcome.
std::string index_outcome(const ReportEntry& e) {
    if (!e.problem.empty()) return e.problem.substr(0, e.problem.find('\n'));
    if (!e.compared) return "failed";
    char text[160];
    std::snprintf(text, sizeof text, "%llu pixels differ, max %.4g/255 at (%d, %d)",
                  static_cast<unsigned long long>(e.stats.over_fail), e.stats.max_diff * 255.0, e.stats.max_x, e.stats.max_y);
    return text;
}

void counts_and_index(std::ostringstream& out, const ReportPage& page, const std::vector<ReportEntry>& failures,
                      std::size_t failed, int total) {
    const long long passed = static_cast<long long>(total) - static_cast<long long>(failed) - page.skipped;
    out << "<table class=\"counts\">\n<tr><th>checked</th><td class=\"n\" id=\"count-total\">" << total
        << "</td></tr>\n<tr><th>failed</th><td class=\"n fail\" id=\"count-failed\">" << failed
        << "</td></tr>\n<tr><th>passed</th><td class=\"n pass\" id=\"count-passed\">" << std::max(0LL, passed)
        << "</td></tr>\n";
    if (page.skipped > 0) out << "<tr><th>skipped</th><td class=\"n\" id=\"count-skipped\">" << page.skipped << "</td></tr>\n";
    out << "</table>\n";
    if (!page.rule.empty()) out << "<p class=\"rule\">" << html_escape(page.rule) << "</p>\n";
    if (failures.empty()) return;
    out << "<h2 class=\"index\">Failures</h2>\n<ol class=\"index\">\n";
    for (const ReportEntry& e : failures) {
        out << "<li><a href=\"#scene-" << html_escape(e.scene) << "\">" << html_escape(e.scene) << "</a> "
            << html_escape(e.reference_name) << ": " << html_escape(index_outcome(e)) << "</li>\n";
    }
    out << "</ol>\n";
}

}  // namespace

std::string html_escape(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

ZoomOrigin zoom_origin(int x, int y, int width, int height) {
    const auto axis = [](int at, int size) {
        if (size <= k_zoom_pixels) return 0;
        return std::clamp(at - k_zoom_pixels / 2, 0, size - k_zoom_pixels);
    };
    return {axis(x, width), axis(y, height)};
}

std::string report_html(const ReportPage& page, const std::vector<ReportEntry>& failures, int total,
                        const std::vector<PassedEntry>& passed) {
    std::ostringstream out;
    std::set<std::string> failed_scenes;  // a scene can fail on both its PNG and its EXR
    for (const ReportEntry& e : failures) failed_scenes.insert(e.scene);
    const std::string title = page.made_by + ": " + std::to_string(failed_scenes.size()) + " of " +
                              std::to_string(total) + " " + page.what + " failed";
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
        << "</title>\n<style>" << k_style << "</style>\n</head>\n<body>\n<h1>" << html_escape(title) << "</h1>\n";
    counts_and_index(out, page, failures, failed_scenes.size(), total);
    if (!page.review_token.empty()) {
        out << "<p class=\"review-done\"><button id=\"done\">Done</button> ends the review (the server stops)</p>\n";
    }
    out << "<p id=\"image-check\" data-loaded=\"0\" data-total=\"0\">Checking that the images load&hellip;</p>\n";
    for (const ReportEntry& e : failures) scene_section(out, e, page);
    if (!passed.empty()) {
        out << "<h2>Contact sheet: the " << passed.size() << " " << html_escape(page.what) << " that match</h2>\n<div class=\"sheet\">\n";
        for (const PassedEntry& p : passed) {
            out << "<figure><img src=\"" << html_escape(p.image) << "\" alt=\"" << html_escape(p.scene)
                << "\" style=\"width:256px\"><figcaption><b>" << html_escape(p.scene) << "</b> "
                << html_escape(p.description) << "</figcaption></figure>\n";
        }
        out << "</div>\n";
    }
    out << "<script>" << k_script << "</script>\n";
    if (!page.review_token.empty()) {
        out << "<script>" << k_review_script << "</script>\n";
    }
    out << "</body>\n</html>\n";
    return out.str();
}

std::string report_html(const std::vector<ReportEntry>& failures, int total, const std::vector<PassedEntry>& passed) {
    return report_html(ReportPage{}, failures, total, passed);
}

}  // namespace mmm::imagediff

// See review_server.hpp. cpp-httplib does the HTTP; this file decides what is answered.
#include "review_server.hpp"

#include <algorithm>
#include <cstdio>
#include <random>

#include <httplib.h>

#include "messages.hpp"
#include "mmm/core/file_io.hpp"
#include "mmm/imagediff/report.hpp"

namespace mmm::cli::review {

namespace fs = std::filesystem;

std::string random_token() {
    std::random_device device;  // libstdc++ reads the kernel's random source
    std::string token;
    static const char* const hex = "0123456789abcdef";
    for (int i = 0; i < 4; ++i) {
        std::uint32_t word = device();
        for (int nibble = 0; nibble < 8; ++nibble, word >>= 4) token += hex[word & 15];
    }
    return token;
}

Reviewer::Reviewer(Review review, std::string token, int port)
    : review_(std::move(review)), token_(std::move(token)), port_(port) {
    std::vector<imagediff::ReportEntry> entries;
    for (const golden::SummaryComparison& c : review_.failures) {
        entries.push_back(golden::report_entry(c));
        for (const auto& [kind, rel] : c.images) files_.push_back(rel);
    }
    imagediff::ReportPage page;
    page.made_by = "mmm golden review";
    page.rule = "Accept makes this build's render the scene's reference, exactly as the command under it does; "
                "Reject leaves the reference as it is. Done ends the review.";
    page.actual_label = "actual (this build's render)";
    page.review_token = token_;
    page_ = imagediff::report_html(page, entries, review_.total);
}

Answer Reviewer::file(const std::string& relative) const {
    // Only the exact paths the summary lists (checked to lie inside the folder when it was read).
    if (std::find(files_.begin(), files_.end(), relative) == files_.end()) return {};
    std::string bytes, message;
    if (core::read_whole_file(review_.results_dir / relative, 256ull << 20, bytes, message) != core::ReadStatus::ok)
        return {500, "text/plain; charset=utf-8", message};
    return {200, "image/png", bytes};
}

Answer Reviewer::decide(const std::string& what, const std::string& scene) {
    const bool known = std::any_of(review_.failures.begin(), review_.failures.end(),
                                   [&](const golden::SummaryComparison& c) { return c.name == scene; });
    if (!known) return {400, "text/plain; charset=utf-8", "no failed scene '" + scene + "' in this review"};
    if (what == "reject") {
        decided_.emplace_back(scene, "rejected");
        std::printf("golden review: %s rejected: its references are unchanged\n", scene.c_str());
        std::fflush(stdout);
        return {200, "text/plain; charset=utf-8", "rejected: the reference is unchanged"};
    }
    if (!review_.accept(scene)) return {500, "text/plain; charset=utf-8", "accept failed: see the terminal"};
    decided_.emplace_back(scene, "accepted");
    return {200, "text/plain; charset=utf-8", "accepted: the reference is this build's render"};
}

Answer Reviewer::handle(const std::string& method, const std::string& path, const std::string& scene,
                        const std::string& host) {
    const std::string port = std::to_string(port_);
    if (host != std::string("127.0.0.1:").append(port) && host != std::string("localhost:").append(port))
        return {403, "text/plain; charset=utf-8", "wrong host"};
    const std::string prefix = std::string("/").append(token_).append("/");
    if (path.compare(0, prefix.size(), prefix) != 0) return {};  // no token: as if nothing were here
    const std::string rest = path.substr(prefix.size());
    if (method == "GET" && (rest.empty() || rest == "index.html")) return {200, "text/html; charset=utf-8", page_};
    if (method == "GET") return file(rest);
    if (method != "POST") return {405, "text/plain; charset=utf-8", "method not allowed"};
    if (rest == "accept" || rest == "reject") return decide(rest, scene);
    if (rest == "done") return {200, "text/plain; charset=utf-8", "review ended: " + decisions(), true};
    return {};
}

std::string Reviewer::decisions() const {
    std::string accepted, rejected, undecided;
    const auto add = [](std::string& list, const std::string& name) {
        if (!list.empty()) list += ", ";
        list += name;
    };
    for (const golden::SummaryComparison& c : review_.failures) {
        std::string last;
        for (const auto& [scene, what] : decided_)
            if (scene == c.name) last = what;
        std::string& list = last == "accepted" ? accepted : last == "rejected" ? rejected : undecided;
        if (list.find(c.name) == std::string::npos) add(list, c.name);
    }
    const auto part = [](const char* what, const std::string& list) {
        return std::string(what).append(": ").append(list.empty() ? std::string("none") : list);
    };
    return part("accepted", accepted) + "; " + part("rejected", rejected) + "; " + part("undecided", undecided);
}

bool serve(const Review& review) {
    httplib::Server server;
    // One worker: requests (and so accepts, which write references) never run at once.
    server.new_task_queue = [] { return new httplib::ThreadPool(1); };
    const int port = server.bind_to_any_port("127.0.0.1");
    if (port < 0) {
        print_error("mmm golden review", core::DiagCode::output_unwritable, "cannot listen on 127.0.0.1");
        return false;
    }
    Reviewer reviewer(review, random_token(), port);
    const auto answer = [&](const httplib::Request& request, httplib::Response& response) {
        const std::string scene = request.has_param("scene") ? request.get_param_value("scene") : "";
        const Answer a = reviewer.handle(request.method, request.path, scene, request.get_header_value("Host"));
        response.status = a.status;
        response.set_content(a.body, a.content_type.c_str());
        response.set_header("Cache-Control", "no-store");
        if (a.done) server.stop();
    };
    server.Get(".*", answer);
    server.Post(".*", answer);
    std::printf("golden review: %zu failures of %d scenes: open http://127.0.0.1:%d/%s/\n", review.failures.size(),
                review.total, port, reviewer.token().c_str());
    std::printf("golden review: Done on the page (or Ctrl-C) ends it\n");
    std::fflush(stdout);
    server.listen_after_bind();
    std::printf("golden review: %s\n", reviewer.decisions().c_str());
    return true;
}

}  // namespace mmm::cli::review

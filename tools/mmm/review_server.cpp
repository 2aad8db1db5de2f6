// See review_server.hpp. The mmm_review module does the HTTP (cpp-httplib, loaded only here);
// this file decides what is answered.
#include "review_server.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <random>

#include "messages.hpp"
#include "mmm_review.h"
#include "mmm/core/file_io.hpp"
#include "mmm/core/module.hpp"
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

namespace {

using Serve = decltype(&mmm_review_serve);

/// The module's serve function, or null with `why` set.
Serve load_server(std::string& why) {
    const core::Module found = core::open_module("mmm_review.so", why);
    if (found.handle == nullptr) return nullptr;
    const auto version = reinterpret_cast<decltype(&mmm_review_abi_version)>(found.symbol("mmm_review_abi_version"));
    const auto serve = reinterpret_cast<Serve>(found.symbol("mmm_review_serve"));
    if (version == nullptr || version() != MMM_REVIEW_ABI_VERSION || serve == nullptr) {
        why = found.file.string() + " is not a module of this version of mmm";
        return nullptr;
    }
    return serve;
}

/// What the module's callbacks reach: the review, and the reviewer once the port is known.
struct Session {
    const Review& review;
    std::optional<Reviewer> reviewer;
    Answer last;  ///< the answer the module is sending (its strings must outlive the callback)
};

void on_listening(void* context, int port) {
    Session& session = *static_cast<Session*>(context);
    session.reviewer.emplace(session.review, random_token(), port);
    std::printf("golden review: %zu failures of %d scenes: open http://127.0.0.1:%d/%s/\n", session.review.failures.size(),
                session.review.total, port, session.reviewer->token().c_str());
    std::printf("golden review: Done on the page (or Ctrl-C) ends it\n");
    std::fflush(stdout);
}

void on_request(void* context, const char* method, const char* path, const char* scene, const char* host,
                mmm_review_answer* answer) {
    Session& session = *static_cast<Session*>(context);
    session.last = session.reviewer->handle(method, path, scene, host);
    *answer = {session.last.status, session.last.content_type.c_str(), session.last.body.data(),
               session.last.body.size(), session.last.done ? 1 : 0};
}

}  // namespace

bool serve(const Review& review) {
    std::string why;
    const Serve serve_with_module = load_server(why);
    if (serve_with_module == nullptr) {
        print_error("mmm golden review", core::DiagCode::format_unavailable, "the review server needs its module (" + why + ")");
        return false;
    }
    Session session{review, std::nullopt, {}};
    if (serve_with_module(on_request, on_listening, &session) != 0) {
        print_error("mmm golden review", core::DiagCode::output_unwritable, "cannot listen on 127.0.0.1");
        return false;
    }
    std::printf("golden review: %s\n", session.reviewer->decisions().c_str());
    return true;
}

}  // namespace mmm::cli::review

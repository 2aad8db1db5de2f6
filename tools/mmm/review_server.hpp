#pragma once
// The local server of `mmm golden review` (golden_review.cpp): the report page of a results
// folder, served with Accept and Reject buttons, on 127.0.0.1 only and under a secret token.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "golden_summary.hpp"

namespace mmm::cli::review {

struct Review {
    std::filesystem::path results_dir;                  ///< the images' folder (summary paths are relative to it)
    std::vector<golden::SummaryComparison> failures;    ///< the failed comparisons: the scenes that may be accepted
    int total = 0;                                      ///< scenes checked
    /// Makes scene's render its reference (only ever called with the name of a failure); true on success.
    std::function<bool(const std::string& scene)> accept;
};

/// 32 hex digits from the system's random source (std::random_device, /dev/urandom on Linux).
std::string random_token();

/// What the server answers; a pure function of the request, so it is tested without sockets.
struct Answer {
    int status = 404;
    std::string content_type = "text/plain; charset=utf-8";
    std::string body = "not found";
    bool done = false;  ///< the server stops after sending it
};

/// The server's state: the token, the page, the files it may serve, the decisions made.
class Reviewer {
public:
    Reviewer(Review review, std::string token, int port);
    /// GET or POST of `path` (the URL's path, percent-decoded), with the form field
    /// scene= of a POST body and the Host header. Only "/TOKEN/" (the page), "/TOKEN/<image the
    /// summary lists>" and POSTs of "/TOKEN/accept", "/TOKEN/reject", "/TOKEN/done" are
    /// answered; a Host other than 127.0.0.1:PORT or localhost:PORT is refused (DNS rebinding).
    Answer handle(const std::string& method, const std::string& path, const std::string& scene, const std::string& host);
    /// "accepted: a, b; rejected: c; undecided: d" for the terminal at the end.
    std::string decisions() const;
    const std::string& token() const { return token_; }

private:
    Review review_;
    std::string token_;
    int port_;
    std::string page_;
    std::vector<std::string> files_;  ///< relative paths the page refers to
    std::vector<std::pair<std::string, std::string>> decided_;  ///< scene, "accepted"/"rejected"
    Answer decide(const std::string& what, const std::string& scene);
    Answer file(const std::string& relative) const;
};

/// Serves `review` on 127.0.0.1 at a port the system picks, printing the URL, one request at a
/// time, until Done (or a signal). Returns false when the server could not start (printed).
bool serve(const Review& review);

}  // namespace mmm::cli::review

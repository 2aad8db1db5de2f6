// `mmm golden review`'s answers without a socket (Reviewer::handle is a pure function of the
// request): the token, the Host check, the file whitelist, Accept only for a failed scene.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "review_server.hpp"

namespace {

using mmm::cli::review::Answer;
using mmm::cli::review::Review;
using mmm::cli::review::Reviewer;

struct ReviewerTest : ::testing::Test {
    std::vector<std::string> accepted;
    Reviewer reviewer{make_review(), std::string(32, 'a'), 4321};
    const std::string host = "127.0.0.1:4321";
    const std::string root = "/" + std::string(32, 'a') + "/";

    Review make_review() {
        Review r;
        r.results_dir = ::testing::TempDir();
        mmm::cli::golden::SummaryComparison c;
        c.name = "tri";
        c.test = "tri/expected.png";
        c.status = "failed";
        c.images["actual"] = "tri/expected_png_actual.png";
        r.failures.push_back(c);
        r.total = 3;
        r.accept = [this](const std::string& scene) {
            accepted.push_back(scene);
            return true;
        };
        return r;
    }
};

TEST_F(ReviewerTest, ThePageOnlyUnderTheTokenAndOnlyForTheLoopbackHost) {
    const Answer page = reviewer.handle("GET", root, "", host);
    EXPECT_EQ(page.status, 200);
    EXPECT_NE(page.body.find("<h1>mmm golden review: 1 of 3 scenes failed</h1>"), std::string::npos);
    EXPECT_NE(page.body.find("<button class=\"accept\">Accept</button>"), std::string::npos);
    EXPECT_EQ(reviewer.handle("GET", "/", "", host).status, 404);
    EXPECT_EQ(reviewer.handle("GET", "/" + std::string(32, 'b') + "/", "", host).status, 404);
    EXPECT_EQ(reviewer.handle("GET", root, "", "evil.example:4321").status, 403);  // DNS rebinding
    EXPECT_EQ(reviewer.handle("GET", root, "", "127.0.0.1:80").status, 403);
}

TEST_F(ReviewerTest, OnlyTheListedImagesAreServed) {
    EXPECT_EQ(reviewer.handle("GET", root + "summary.json", "", host).status, 404);
    EXPECT_EQ(reviewer.handle("GET", root + "../tri/expected_png_actual.png", "", host).status, 404);
    EXPECT_EQ(reviewer.handle("GET", root + "/etc/passwd", "", host).status, 404);
    // Listed but absent on disk here: an error, not another file.
    EXPECT_EQ(reviewer.handle("GET", root + "tri/expected_png_actual.png", "", host).status, 500);
}

TEST_F(ReviewerTest, AcceptAndRejectArePostsNamingAFailedScene) {
    EXPECT_EQ(reviewer.handle("GET", root + "accept", "tri", host).status, 404);
    EXPECT_TRUE(accepted.empty());
    EXPECT_EQ(reviewer.handle("POST", root + "accept", "../../etc", host).status, 400);
    EXPECT_EQ(reviewer.handle("POST", root + "accept", "other", host).status, 400);
    EXPECT_TRUE(accepted.empty());
    EXPECT_EQ(reviewer.handle("POST", root + "reject", "tri", host).status, 200);
    EXPECT_TRUE(accepted.empty());
    EXPECT_EQ(reviewer.decisions(), "accepted: none; rejected: tri; undecided: none");
    EXPECT_EQ(reviewer.handle("POST", root + "accept", "tri", host).status, 200);
    EXPECT_EQ(accepted, std::vector<std::string>{"tri"});
    const Answer done = reviewer.handle("POST", root + "done", "", host);
    EXPECT_TRUE(done.done);
    EXPECT_EQ(done.body, "review ended: accepted: tri; rejected: none; undecided: none");
}

}  // namespace

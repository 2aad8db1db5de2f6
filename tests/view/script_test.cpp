// The viewer's --script reader (view_state.hpp, read_script): words and quotes, the checks made
// before the window opens, and the form of its errors.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "view_state.hpp"

namespace {

namespace fs = std::filesystem;

/// Writes `text` as a script in a fresh folder and reads it there (the paths it names are
/// relative to the working folder, as the viewer's are).
class ScriptFile {
public:
    explicit ScriptFile(const std::string& text) {
        dir_ = fs::temp_directory_path() / ("mmm-view-script-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "sub");
        std::ofstream(dir_ / "s.txt") << text;
        previous_ = fs::current_path();
        fs::current_path(dir_);
    }
    ~ScriptFile() {
        fs::current_path(previous_);
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    mmm::view::Script read(std::size_t lights = 1) const { return mmm::view::read_script("s.txt", {lights}); }

private:
    fs::path dir_, previous_;
};

TEST(ViewScript, QuotedWordsKeepSpacesQuotesAndHashes) {
    const ScriptFile file("drop \"my model.obj\"\n  drop \"say \\\"hi\\\" \\\\ #1.obj\" # comment\nset size 64x64#c\n");
    const mmm::view::Script script = file.read();
    ASSERT_TRUE(script.errors.empty()) << script.errors.front();
    ASSERT_EQ(script.commands.size(), 3u);
    EXPECT_EQ(script.commands[0].words, (std::vector<std::string>{"drop", "my model.obj"}));
    EXPECT_EQ(script.commands[0].columns, (std::vector<int>{1, 6}));
    EXPECT_EQ(script.commands[1].words, (std::vector<std::string>{"drop", "say \"hi\" \\ #1.obj"}));
    EXPECT_EQ(script.commands[1].columns, (std::vector<int>{3, 8}));
    EXPECT_EQ(script.commands[2].words, (std::vector<std::string>{"set", "size", "64x64"}));
    EXPECT_EQ(script.commands[2].line, 3);
}

TEST(ViewScript, RefusesWhatCouldNeverWorkWithItsPlaceAndCode) {
    const ScriptFile file(
        "ready nodir/r.txt\n"
        "dump-messages .\n"
        "set light 2 on\n"
        "set light 1 off\n"
        "key F13\n"
        "key Escape\n"
        "wait-file nodir/x\n"
        "wait-file sub/x\n"
        "ready sub/r.txt\n"
        "drop \"no end\n");
    const mmm::view::Script script = file.read(/*lights=*/2);
    const std::vector<std::string> expected{
        "s.txt:1:7: error: cannot write nodir/r.txt: No such file or directory [output-unwritable]",
        "s.txt:2:15: error: dump-messages .: is a directory [output-unwritable]",
        "s.txt:3:11: error: set light 2: the scene has 2 lights (0 to 1) [invalid-script]",
        "s.txt:5:5: error: key F13: no such key (S, Space, Left, Right, Q, Escape) [invalid-script]",
        "s.txt:7:11: error: wait-file nodir/x: the folder nodir does not exist [invalid-script]",
        "s.txt:10:6: error: a quote that is not closed [invalid-script]",
    };
    EXPECT_EQ(script.errors, expected);
    ASSERT_EQ(script.commands.size(), 4u);  // set light 1, key Escape, wait-file sub/x, ready sub/r.txt
    EXPECT_EQ(script.commands[0].line, 4);
    EXPECT_EQ(script.commands[3].line, 9);
}

TEST(ViewScript, AnUnreadableScriptIsAnError) {
    const mmm::view::Script script = mmm::view::read_script("/nonexistent/s.txt");
    EXPECT_EQ(script.errors, std::vector<std::string>{"/nonexistent/s.txt: error: cannot read the script [file-unreadable]"});
}

}  // namespace

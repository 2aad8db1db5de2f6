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
    mmm::view::Script read(const mmm::view::ScriptContext& context) const { return mmm::view::read_script("s.txt", context); }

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
        "s.txt:5:5: error: key F13: no such key (S, Space, Left, Right, I, Q, Escape) [invalid-script]",
        "s.txt:7:11: error: wait-file nodir/x: the folder nodir does not exist [invalid-script]",
        "s.txt:10:6: error: a quote that is not closed [invalid-script]",
    };
    EXPECT_EQ(script.errors, expected);
    ASSERT_EQ(script.commands.size(), 4u);  // set light 1, key Escape, wait-file sub/x, ready sub/r.txt
    EXPECT_EQ(script.commands[0].line, 4);
    EXPECT_EQ(script.commands[3].line, 9);
}

TEST(ViewScript, InspectTakesAPixelOfThePictureShownThenAndAFileThatCanBeWritten) {
    const ScriptFile file(
        "inspect 255 199 sub/t.json\n"
        "inspect 256 0\n"
        "inspect 0 200\n"
        "inspect -1 0\n"
        "inspect 1.5 2\n"
        "inspect 3\n"
        "inspect 1 2 nodir/t.json\n"
        "inspect 1 2 sub\n"
        "set size 64x32\n"
        "inspect 63 31\n"
        "inspect 64 10\n"
        "inspect off\n"
        "inspect on\n"
        "dump-trace nodir/t.json\n"
        "dump-trace sub/t.json\n"
        "key I\n");
    const mmm::view::Script script = file.read({1, 256, 200});
    const std::vector<std::string> expected{
        "s.txt:2:9: error: inspect 256 0: outside the 256x200 picture [invalid-script]",
        "s.txt:3:9: error: inspect 0 200: outside the 256x200 picture [invalid-script]",
        "s.txt:4:1: error: expected 'inspect X Y [FILE]' (a pixel: column, row from the top) or 'inspect off' [invalid-script]",
        "s.txt:5:1: error: expected 'inspect X Y [FILE]' (a pixel: column, row from the top) or 'inspect off' [invalid-script]",
        "s.txt:6:1: error: expected 'inspect X Y [FILE]' (a pixel: column, row from the top) or 'inspect off' [invalid-script]",
        "s.txt:7:13: error: cannot write nodir/t.json: No such file or directory [output-unwritable]",
        "s.txt:8:13: error: inspect sub: is a directory [output-unwritable]",
        "s.txt:11:9: error: inspect 64 10: outside the 64x32 picture [invalid-script]",
        "s.txt:13:1: error: expected 'inspect X Y [FILE]' (a pixel: column, row from the top) or 'inspect off' [invalid-script]",
        "s.txt:14:12: error: cannot write nodir/t.json: No such file or directory [output-unwritable]",
    };
    EXPECT_EQ(script.errors, expected);
    std::vector<int> lines;
    for (const mmm::view::ScriptCommand& c : script.commands) lines.push_back(c.line);
    EXPECT_EQ(lines, (std::vector<int>{1, 9, 10, 12, 15, 16}));
}

TEST(ViewScript, InspectPinsAPixelAndOffForgetsIt) {
    const ScriptFile file("inspect 10 20\ninspect off\nkey I\n");
    const mmm::view::Script script = file.read({1, 64, 64});
    ASSERT_TRUE(script.errors.empty()) << script.errors.front();
    mmm::view::ViewState state;
    state.dirty = false;
    ASSERT_TRUE(mmm::view::apply_command(state, script.commands[0]));
    EXPECT_TRUE(state.inspecting);
    EXPECT_EQ(state.pinned, (mmm::view::PixelPin{10, 20}));
    EXPECT_FALSE(state.dirty);  // the frame shown is traced; nothing is drawn anew
    ASSERT_TRUE(mmm::view::apply_command(state, script.commands[1]));
    EXPECT_FALSE(state.inspecting);
    EXPECT_FALSE(state.pinned);
    ASSERT_TRUE(mmm::view::apply_command(state, script.commands[2]));
    EXPECT_TRUE(state.inspecting);  // I turns inspect mode on, with no pixel pinned yet
    EXPECT_FALSE(state.pinned);
}

TEST(ViewScript, AnUnreadableScriptIsAnError) {
    const mmm::view::Script script = mmm::view::read_script("/nonexistent/s.txt");
    EXPECT_EQ(script.errors, std::vector<std::string>{"/nonexistent/s.txt: error: cannot read the script [file-unreadable]"});
}

}  // namespace

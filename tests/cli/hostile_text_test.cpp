// Files from strangers, through the command line: JSON nested 20,000 deep (generated here, never
// stored) refused at its place by every JSON reader; names with terminal control bytes and bytes
// that are not UTF-8 printed escaped (text) or replaced (JSON), never raw and never an abort;
// standard output checked like a file; messages that stay short and say what they mean.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "mmm/loaders/json_bounds.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

const fs::path k_two_nodes = fs::path(MMM_CLI_DATA) / "gltf" / "two_nodes.gltf";
const fs::path k_md2 = fs::path(MMM_CLI_DATA).parent_path() / "md2" / "sydney.md2";
const fs::path k_golden = fs::path(MMM_CLI_DATA).parent_path().parent_path().parent_path() / "golden";

/// `text` with its first `from` replaced by `to` (the test fails when `from` is not there).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

/// "LINE:COL" of the byte at `offset` (1-based, byte columns).
std::string place(const std::string& text, std::size_t offset) {
    int line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') ++line, column = 1;
        else ++column;
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

std::string nested_arrays(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

/// True when `text` holds a byte a terminal would act on: C0 controls other than the newline
/// that ends each line, DEL, and ESC above all.
bool has_control_bytes(const std::string& text) {
    for (const char c : text)
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f) return true;
    return false;
}

/// A GLB holding `json` (padded with spaces) and no BIN chunk.
std::string glb_of(std::string json) {
    while (json.size() % 4 != 0) json += ' ';
    const auto u32 = [](std::uint32_t v) {
        std::string s(4, '\0');
        for (int i = 0; i < 4; ++i) s[i] = static_cast<char>((v >> (8 * i)) & 0xff);
        return s;
    };
    return "glTF" + u32(2) + u32(static_cast<std::uint32_t>(20 + json.size())) +
           u32(static_cast<std::uint32_t>(json.size())) + "JSON" + json;
}

/// Runs `mmm ARGS > /dev/full` through the shell and returns its exit code and stderr.
RunResult run_to_dev_full(const std::vector<std::string>& args, const fs::path& cwd) {
    std::string command = "cd '" + cwd.string() + "' && '" MMM_EXE "'";
    for (const std::string& a : args) command += " '" + a + "'";
    command += " > /dev/full 2> '" + (cwd / "stderr.txt").string() + "'";
    const int status = std::system(command.c_str());
    RunResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = read_text(cwd / "stderr.txt");
    fs::remove(cwd / "stderr.txt");
    return r;
}

class HostileText : public ::testing::Test {
protected:
    TempDir dir;
    RunResult mmm(const std::vector<std::string>& args, const RunOptions& options = {}) {
        return run_mmm(args, dir.path(), options);
    }
};

// ---- 1. Deep JSON nesting ------------------------------------------------------------------

TEST_F(HostileText, TwentyThousandArraysInGltfExtrasAreRefusedByInfoAndRender) {
    // 40 KB of `extras` nested 20,000 deep: tinygltf's recursive walk overflowed the stack
    // (SIGSEGV) before the bounded pre-pass.
    const std::string text =
        replaced(read_text(k_two_nodes), "\"scene\": 0,", "\"extras\": " + nested_arrays(20000) + ", \"scene\": 0,");
    write_text(dir / "deep.gltf", text);
    const std::string expected =
        "deep.gltf:" + place(text, text.find("[[") + 63) + ": error: JSON nesting deeper than 64 [too-large]\n";
    // The document's own object is the first level, the 64th bracket of `extras` the 65th.
    EXPECT_EQ(expected, "deep.gltf:3:76: error: JSON nesting deeper than 64 [too-large]\n");
    for (const std::vector<std::string>& args : {std::vector<std::string>{"info", "deep.gltf"},
                                                 std::vector<std::string>{"info", "--json", "deep.gltf"},
                                                 std::vector<std::string>{"render", "deep.gltf", "-o", "out.png"}}) {
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 1) << args[0];
        EXPECT_EQ(r.err, expected) << args[0];
        EXPECT_EQ(r.out, "") << args[0];
    }
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST_F(HostileText, DeepNestingInTheJsonChunkOfAGlbIsRefusedAtItsPlaceInTheChunk) {
    const std::string json = "{\"asset\": {\"version\": \"2.0\"}, \"extras\": " + nested_arrays(20000) + "}";
    write_text(dir / "deep.glb", glb_of(json));
    const RunResult r = mmm({"info", "deep.glb"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "deep.glb:1:104: error: JSON nesting deeper than 64 [too-large]\n");
}

TEST_F(HostileText, ASceneFileNestedTwentyThousandDeepIsRefusedByRender) {
    write_text(dir / "deep.json", "{\"mesh_a\": \"cube.obj\",\n \"t\": " + nested_arrays(20000) + "}");
    const RunResult r = mmm({"render", "--scene", "deep.json", "-o", "out.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "deep.json:2:70: error: JSON nesting deeper than 64 [too-large]\n");
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST_F(HostileText, MillionsOfEmptyArraysInAGltfAreRefusedBeforeAnyTreeIsBuilt) {
    // 3 bytes a value: more than one per 4 bytes (the bound), where tinygltf's tree would take
    // about 60 times the file.
    std::string extras = "[[]";
    for (int i = 0; i < 300000; ++i) extras += ",[]";
    extras += "]";
    const std::string text = replaced(read_text(k_two_nodes), "\"scene\": 0,", "\"extras\": " + extras + ", \"scene\": 0,");
    write_text(dir / "wide.gltf", text);
    const RunResult r = mmm({"info", "wide.gltf"});
    EXPECT_EQ(r.exit_code, 1);
    const std::string bound = std::to_string(loaders::json_value_bound(text.size()));
    EXPECT_NE(r.err.find(": error: more JSON values than the " + bound + " allowed for " + std::to_string(text.size()) +
                         " bytes (4096 + one per 4 bytes) [too-large]\n"),
              std::string::npos)
        << r.err;
}

// ---- 2. Names that are not text ------------------------------------------------------------

TEST_F(HostileText, GltfNamesWithControlCharactersAreEscapedInTextAndExactInJson) {
    std::string text = read_text(k_two_nodes);
    text = replaced(text, "\"name\": \"tri\"", "\"name\": \"tri\\u001b]0;owned\\u0007\"");
    text = replaced(text, "\"name\": \"rise\"", "\"name\": \"ri\\rother.gltf: error: forged\\u001b[2K\"");
    text = replaced(text, "\"name\": \"child\"", "\"name\": \"ch\\u0000ild\"");
    text = replaced(text, "\"name\": \"violet\"", "\"name\": \"vi\\u009bolet\"");
    write_text(dir / "names.gltf", text);
    const RunResult info = mmm({"info", "names.gltf"});
    EXPECT_EQ(info.exit_code, 0);
    EXPECT_EQ(info.err, "");
    EXPECT_FALSE(has_control_bytes(info.out));
    EXPECT_NE(info.out.find("    tri\\x1b]0;owned\\x07  primitives 1"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("    ri\\x0dother.gltf: error: forged\\x1b[2K  channels 1"), std::string::npos) << info.out;
    // JSON escapes them its own way; the names come back exactly.
    const RunResult json = mmm({"info", "--json", "names.gltf"});
    EXPECT_EQ(json.exit_code, 0);
    EXPECT_FALSE(has_control_bytes(json.out));
    const nlohmann::json j = nlohmann::json::parse(json.out);
    EXPECT_EQ(j["meshes"][0]["name"], "tri\x1b]0;owned\x07");
    EXPECT_EQ(j["animations"][0]["name"], "ri\rother.gltf: error: forged\x1b[2K");
    // A message naming the animations escapes them too.
    const RunResult wrong = mmm({"render", "names.gltf", "--animation", "nope", "-o", "o.png"});
    EXPECT_EQ(wrong.exit_code, 1);
    EXPECT_FALSE(has_control_bytes(wrong.err)) << wrong.err;
    EXPECT_NE(wrong.err.find("ri\\x0dother.gltf: error: forged\\x1b[2K"), std::string::npos) << wrong.err;
}

TEST_F(HostileText, ObjAndMtlNamesAreEscapedInMessagesAndInfoAndExactInJson) {
    // Past the first block (a file that starts with control bytes is refused as binary): ESC and
    // BEL in `o`, `g`, `usemtl` and `newmtl` names.
    write_text(dir / "m.mtl", "newmtl red\x1b]0;t\x07\nKd 1 0 0\n");
    std::string obj;
    while (obj.size() < 16384) obj += "# a comment line to pass the first block\n";
    obj += "mtllib m.mtl\no \x1b]0;obj\x07\ng \x1b[31mgroup\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n"
           "usemtl red\x1b]0;t\x07\nf 1//1 2//1 3//1\nusemtl \x1b]2;title\x07\nf 1//1 2//1 3//1\n";
    write_text(dir / "n.obj", obj);
    const RunResult info = mmm({"info", "n.obj"});
    EXPECT_EQ(info.exit_code, 0) << info.err;
    EXPECT_FALSE(has_control_bytes(info.out)) << info.out;
    EXPECT_FALSE(has_control_bytes(info.err)) << info.err;
    EXPECT_NE(info.err.find("n.obj:410:8: warning: material '?]2;title?' is not defined"), std::string::npos) << info.err;
    EXPECT_NE(info.out.find("    red\\x1b]0;t\\x07  Kd 1 0 0"), std::string::npos) << info.out;
    const RunResult json = mmm({"info", "--json", "n.obj"});
    EXPECT_EQ(json.exit_code, 0);
    EXPECT_FALSE(has_control_bytes(json.out));
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(json.out)) << json.out;
    EXPECT_EQ(j["material_list"][0]["name"], "red\x1b]0;t\x07");
    // Bytes that are not UTF-8 are refused by the OBJ and MTL readers at their place.
    write_text(dir / "l.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\no caf\xe9\nf 1 2 3\n");
    const RunResult latin = mmm({"info", "l.obj"});
    EXPECT_EQ(latin.exit_code, 1);
    EXPECT_EQ(latin.err, "l.obj:4:6: error: invalid UTF-8 byte sequence [not-text]\n");
}

/// sydney.md2 with the name of frame 0 (and so of its animation) and one skin name replaced by
/// `name` (at most 15 bytes).
std::string md2_with_names(const std::string& name) {
    std::string bytes = read_text(k_md2);
    const auto u32_at = [&](std::size_t at) {
        std::uint32_t v;
        std::memcpy(&v, bytes.data() + at, 4);
        return v;
    };
    const auto put_u32 = [&](std::size_t at, std::uint32_t v) { std::memcpy(bytes.data() + at, &v, 4); };
    const std::size_t frames = u32_at(56);
    std::string field(16, '\0');
    field.replace(0, name.size(), name);
    bytes.replace(frames + 24, 16, field);
    // One skin: 64 bytes at the end (num_skins at byte 20, ofs_skins at 44, ofs_end at 64).
    std::string skin(64, '\0');
    skin.replace(0, name.size() + 4, name + ".pcx");
    put_u32(20, 1);
    put_u32(44, static_cast<std::uint32_t>(bytes.size()));
    bytes += skin;
    put_u32(64, static_cast<std::uint32_t>(bytes.size()));
    return bytes;
}

TEST_F(HostileText, Md2FrameAndSkinNamesThatAreNotUtf8AreEscapedAndReplacedNeverAnAbort) {
    // "st\xe9" "\x1b" "nd01": a Latin-1 é and an ESC in the first frame name. `mmm info --json`
    // aborted with nlohmann's type_error.316 on the é.
    write_text(dir / "s.md2", md2_with_names("st\xe9\x1b[2Jnd01"));
    const RunResult text = mmm({"info", "s.md2"});
    EXPECT_EQ(text.exit_code, 0) << text.err;
    EXPECT_FALSE(has_control_bytes(text.out));
    EXPECT_FALSE(has_control_bytes(text.err)) << text.err;
    EXPECT_NE(text.out.find("    st\\xe9\\x1b[2Jnd frames 0-0 (1)"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("    st\\xe9\\x1b[2Jnd01.pcx\n"), std::string::npos) << text.out;
    const RunResult json = mmm({"info", "--json", "s.md2"});
    EXPECT_EQ(json.exit_code, 0) << json.err;
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(json.out)) << json.out;
    EXPECT_EQ(j["animations"][0]["name"], "st\xef\xbf\xbd\x1b[2Jnd");
    EXPECT_EQ(j["skins"][0], "st\xef\xbf\xbd\x1b[2Jnd01.pcx");
}

// ---- 3. Standard output is checked ---------------------------------------------------------

TEST_F(HostileText, AFullStandardOutputIsAnErrorForEveryCommandThatPrints) {
    fs::copy_file(k_md2, dir / "sydney.md2");
    fs::copy_file(k_two_nodes, dir / "two_nodes.gltf");
    write_text(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
    ASSERT_EQ(mmm({"render", "tri.obj", "--size", "8x8", "-o", "a.png"}).exit_code, 0);
    const std::string expected = "standard output: error: cannot write standard output: No space left on device [output-unwritable]\n";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"golden", "list", "--golden-dir", k_golden.string()}, std::vector<std::string>{"info", "sydney.md2"},
          std::vector<std::string>{"info", "--json", "sydney.md2"}, std::vector<std::string>{"info", "--json", "two_nodes.gltf"},
          std::vector<std::string>{"info", "tri.obj"}, std::vector<std::string>{"diff", "--json", "a.png", "a.png"},
          std::vector<std::string>{"diff", "a.png", "a.png"}, std::vector<std::string>{"--version"}}) {
        const RunResult r = run_to_dev_full(args, dir.path());
        EXPECT_EQ(r.exit_code, 1) << args[0] << " " << args.back();
        EXPECT_EQ(r.err, expected) << args[0] << " " << args.back();
    }
}

TEST_F(HostileText, TheFileSizeLimitOnStandardOutputIsAnError) {
    // As (ulimit -f; mmm info --json m.md2 > f): the JSON is cut at the limit, and mmm says so.
    fs::copy_file(k_md2, dir / "sydney.md2");
    RunOptions limited;
    limited.file_size_limit = 100;
    const RunResult r = mmm({"info", "--json", "sydney.md2"}, limited);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "standard output: error: cannot write standard output: File too large [output-unwritable]\n");
    EXPECT_EQ(r.out.size(), 100u);
}

// ---- 6. Messages that hurt ----------------------------------------------------------------

TEST_F(HostileText, ADataUriOfTheWrongSizeIsNotEchoedWhole) {
    // 100,000 bytes of base64 where the buffer says 148: tinygltf's message held the whole URI.
    const std::string text = replaced(read_text(k_two_nodes), "base64,", "base64," + std::string(100000, 'A'));
    write_text(dir / "uri.gltf", text);
    const RunResult r = mmm({"info", "uri.gltf"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_LT(r.err.size(), 400u) << r.err.substr(0, 400);
    // The glTF reader checks a data URI's size itself and names it by its place, not its text.
    EXPECT_EQ(r.err, "uri.gltf:33:35: error: buffers[0].uri: the data URI holds 75148 bytes; byteLength says 148 "
                     "[malformed-statement]\n");
}

TEST_F(HostileText, AnIndexBeyondIntIsRefusedNotPrintedAsNegative) {
    // tinygltf keeps indices as int: 2147483648 became -2147483648, 4294967295 became -1 (none).
    write_text(dir / "a.gltf", replaced(read_text(k_two_nodes), "\"scene\": 0,", "\"scene\": 2147483648,"));
    const RunResult a = mmm({"info", "a.gltf"});
    EXPECT_EQ(a.exit_code, 1);
    EXPECT_EQ(a.err, "a.gltf:3:3: error: scene: index 2147483648 is out of range (0 to 2147483647) [schema-violation]\n");
    write_text(dir / "b.gltf", replaced(read_text(k_two_nodes), "\"children\": [1]", "\"children\": [4294967295]"));
    const RunResult b = mmm({"info", "b.gltf"});
    EXPECT_EQ(b.exit_code, 1);
    EXPECT_EQ(b.err, "b.gltf:6:84: error: nodes[0].children[0]: index 4294967295 is out of range (0 to 2147483647) [schema-violation]\n");
    write_text(dir / "c.gltf", replaced(read_text(k_two_nodes), "\"POSITION\": 0,", "\"POSITION\": -2147483649,"));
    const RunResult c = mmm({"info", "c.gltf"});
    EXPECT_EQ(c.exit_code, 1);
    EXPECT_EQ(c.err, "c.gltf:10:20: error: meshes[0].primitives[0].attributes.POSITION: index -2147483649 is out of "
                     "range (0 to 2147483647) [schema-violation]\n");
}

TEST_F(HostileText, ADenormalTimeIsANumber) {
    fs::copy_file(k_two_nodes, dir / "two_nodes.gltf");
    const std::vector<std::string> base = {"render", "two_nodes.gltf", "--animation", "rise", "--size", "16x16"};
    auto with = [&](const std::string& time, const std::string& out) {
        std::vector<std::string> args = base;
        args.insert(args.end(), {"--time", time, "-o", out});
        return mmm(args);
    };
    const RunResult zero = with("0", "zero.png");
    ASSERT_EQ(zero.exit_code, 0) << zero.err;
    for (const char* tiny : {"1e-320", "1e-40", "1e-400"}) {
        const RunResult r = with(tiny, "tiny.png");
        EXPECT_EQ(r.exit_code, 0) << tiny << ": " << r.err;
        EXPECT_EQ(pixel_hash(dir / "tiny.png"), pixel_hash(dir / "zero.png")) << tiny;
    }
    const RunResult huge = with("1e39", "huge.png");
    EXPECT_EQ(huge.exit_code, 2);
    EXPECT_NE(huge.err.find("--time: a number beyond the float range (about 3.4e38), got '1e39'"), std::string::npos)
        << huge.err;
}

TEST_F(HostileText, ATimePastTheEndPrintsTwoDifferentNumbersAndTheEndItselfIsNotPast) {
    // The animation ends at a float (6.366667 s for Pulse, printed "6.36667" before); a scene's
    // time is a double. The end as written in decimal is the end, not past it by a hair; the next
    // float is past it, and the message shows both so they differ.
    const fs::path model = fs::path(MMM_CLI_DATA) / ".." / "gltf" / "MorphStressTest" / "glTF" / "MorphStressTest.gltf";
    const RunResult info = run_mmm({"info", "--json", model.string()}, dir.path());
    ASSERT_EQ(info.exit_code, 0);
    const float end = static_cast<float>(nlohmann::json::parse(info.out)["animations"][2]["duration"].get<double>());
    const auto scene_at = [&](double time) {
        char text[64];
        std::snprintf(text, sizeof text, "%.17g", time);
        write_text(dir / "s.json", "{\"gltf\": {\"file\": \"" + model.string() + "\", \"animation\": \"Pulse\", \"time\": " +
                                       text + "}, \"size\": [16, 16]}");
        return mmm({"render", "--scene", "s.json", "-o", "o.png"});
    };
    const RunResult at_end = scene_at(6.3666666666666667);
    EXPECT_EQ(static_cast<float>(6.3666666666666667), end);
    EXPECT_EQ(at_end.exit_code, 0) << at_end.err;
    const RunResult past = scene_at(static_cast<double>(std::nextafter(end, 100.0f)));
    EXPECT_EQ(past.exit_code, 1);
    EXPECT_NE(past.err.find("animations[2] ('Pulse'): time 6.3666673 s is past its end (6.366667 s)"), std::string::npos)
        << past.err;
}

}  // namespace
}  // namespace mmm::test

// `mmm info FILE.md2`: the counts, animations and skins of sydney.md2 as text and JSON, the skin
// found next to the model (by a stored name, or named after a model naming none, drawn alike),
// and a corrupt file's error with its byte offset.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "run_mmm.hpp"

namespace mmm::test {
namespace {

const std::filesystem::path k_md2_data = std::filesystem::path(MMM_CLI_DATA).parent_path() / "md2";

class InfoMd2 : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override { std::filesystem::copy_file(k_md2_data / "sydney.md2", dir.path() / "sydney.md2"); }
    RunResult mmm(std::vector<std::string> args) { return run_mmm(args, dir.path()); }
};

TEST_F(InfoMd2, TextOfSydney) {
    const RunResult r = mmm({"info", "sydney.md2"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out,
              "sydney.md2\n"
              "  frames      198\n"
              "  vertices    482 per frame (one per distinct vertex/st pair; the file has 342)\n"
              "  texcoords   456\n"
              "  triangles   679\n"
              "  animations  16\n"
              "    stand      frames 0-39 (40)\n"
              "    run        frames 40-45 (6)\n"
              "    attack     frames 46-53 (8)\n"
              "    pain       frames 54-65 (12)\n"
              "    jump       frames 66-71 (6)\n"
              "    flip       frames 72-83 (12)\n"
              "    salute     frames 84-94 (11)\n"
              "    taunt      frames 95-111 (17)\n"
              "    wave       frames 112-122 (11)\n"
              "    point      frames 123-134 (12)\n"
              "    crstnd     frames 135-153 (19)\n"
              "    crwalk     frames 154-159 (6)\n"
              "    crattak    frames 160-168 (9)\n"
              "    crpain     frames 169-172 (4)\n"
              "    crdeth     frames 173-177 (5)\n"
              "    death      frames 178-197 (20)\n"
              "  skin size   308 x 193\n"
              "  skins       0\n"
              "  skin used   none\n");
}

TEST_F(InfoMd2, JsonOfSydney) {
    const RunResult r = mmm({"info", "--json", "sydney.md2"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(r.out);
    std::vector<std::string> keys;
    for (const auto& item : j.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"frames", "md2_vertices", "texcoords", "vertices", "triangles",
                                              "skin_width", "skin_height", "skins", "skin", "animations"}));
    EXPECT_EQ(j["frames"], 198);
    EXPECT_EQ(j["md2_vertices"], 342);
    EXPECT_EQ(j["vertices"], 482);
    EXPECT_EQ(j["triangles"], 679);
    EXPECT_TRUE(j["skin"].is_null());
    ASSERT_EQ(j["animations"].size(), 16u);
    EXPECT_EQ(j["animations"][1].dump(), R"({"name":"run","first_frame":40,"frame_count":6})");
    EXPECT_EQ(j["animations"][15].dump(), R"({"name":"death","first_frame":178,"frame_count":20})");
}

/// sydney.md2 with one skin name written into it: num_skins 1 and a 64-byte name where the
/// skins already start (ofs_skins 68, the texture coordinates move up by 64 bytes).
std::string with_skin(const std::string& md2, const std::string& name) {
    std::string out = md2.substr(0, 68) + name + std::string(64 - name.size(), '\0') + md2.substr(68);
    const auto put = [&](std::size_t at, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out[at + std::size_t(i)] = static_cast<char>(v >> (8 * i));
    };
    const auto get = [&](std::size_t at) {
        std::uint32_t v = 0;
        for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(out[at + std::size_t(i)]);
        return v;
    };
    put(20, 1);
    for (std::size_t at = 48; at <= 64; at += 4) put(at, get(at) + 64);
    return out;
}

TEST_F(InfoMd2, AStoredQuakePathIsFoundByItsNameNextToTheModel) {
    std::ifstream in(dir.path() / "sydney.md2", std::ios::binary);
    const std::string md2((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir.path() / "skinned.md2", std::ios::binary) << with_skin(md2, "models/players/sydney/skin.pcx");
    std::ofstream(dir.path() / "skin.pcx", std::ios::binary) << "not read by info";
    const RunResult r = mmm({"info", "skinned.md2"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_NE(r.out.find("  skins       1\n    models/players/sydney/skin.pcx\n  skin used   skin.pcx\n"),
              std::string::npos)
        << r.out;
}

TEST_F(InfoMd2, TheSkinNamedAfterAModelNamingNoneIsShownWithTheWarning) {
    std::filesystem::copy_file(k_md2_data / "sydney.bmp", dir.path() / "sydney.bmp");
    std::ofstream(dir.path() / "sydney.jpg") << "found after .bmp";
    const RunResult r = mmm({"info", "sydney.md2"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "sydney.md2: warning: names no skin; using 'sydney.bmp' next to it, the first image named after "
                     "the model (sydney.pcx, .png, .bmp, .jpg, .tga, in that order) [skin-inferred]\n");
    EXPECT_NE(r.out.find("  skins       0\n  skin used   sydney.bmp\n"), std::string::npos) << r.out;
    const RunResult j = mmm({"info", "--json", "sydney.md2"});
    EXPECT_EQ(j.exit_code, 0);
    EXPECT_EQ(nlohmann::json::parse(j.out)["skin"], "sydney.bmp");
}

TEST_F(InfoMd2, AnInferredSkinDrawsAsTheSameNameStoredInTheFile) {
    std::filesystem::copy_file(k_md2_data / "sydney.bmp", dir.path() / "sydney.bmp");
    std::ifstream in(dir.path() / "sydney.md2", std::ios::binary);
    const std::string md2((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir.path() / "skinned.md2", std::ios::binary) << with_skin(md2, "models/players/sydney/sydney.bmp");
    const std::vector<std::string> view = {"--frame", "41", "--size", "48x64", "--eye", "60,10,40", "--target", "0,0,0", "-q"};
    std::vector<std::string> inferred = {"render", "sydney.md2", "-o", "inferred.png"};
    std::vector<std::string> stored = {"render", "skinned.md2", "-o", "stored.png"};
    inferred.insert(inferred.end(), view.begin(), view.end());
    stored.insert(stored.end(), view.begin(), view.end());
    EXPECT_EQ(mmm(inferred).exit_code, 0);
    const RunResult r = mmm(stored);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");  // found by its file name next to the model: nothing to say
    EXPECT_EQ(pixel_hash(dir.path() / "inferred.png"), pixel_hash(dir.path() / "stored.png"));
}

TEST_F(InfoMd2, AMissingSkinIsShownAsMissing) {
    std::ifstream in(dir.path() / "sydney.md2", std::ios::binary);
    const std::string md2((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir.path() / "skinned.md2", std::ios::binary) << with_skin(md2, "models/players/sydney/skin.pcx");
    const RunResult r = mmm({"info", "skinned.md2"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "skinned.md2: warning: skin 'models/players/sydney/skin.pcx' not found, nor 'skin.pcx' next to the "
                     "model; it renders as white [texture-missing]\n");
    EXPECT_NE(r.out.find("  skin used   models/players/sydney/skin.pcx (missing)\n"), std::string::npos) << r.out;
}

TEST_F(InfoMd2, ACorruptFileIsOneErrorWithItsByteOffset) {
    std::ifstream in(dir.path() / "sydney.md2", std::ios::binary);
    std::string md2((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    md2[40] = 0x70, md2[41] = 0x11, md2[42] = 0x01;  // num_frames 70000
    std::ofstream(dir.path() / "bad.md2", std::ios::binary) << md2;
    const RunResult r = mmm({"info", "bad.md2"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "bad.md2: error: byte 40: num_frames 70000 exceeds the file (70000 frames of 1408 bytes from byte "
                     "10040 end at byte 98570040, the file has 302128 bytes) [malformed-statement]\n");
    const RunResult missing = mmm({"info", "missing.md2"});
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_EQ(missing.out, "");
    EXPECT_NE(missing.err.find("missing.md2"), std::string::npos);
}

}  // namespace
}  // namespace mmm::test

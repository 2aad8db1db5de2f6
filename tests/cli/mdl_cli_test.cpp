// Quake I MDL models from the command line: `mmm info`, renders of single frames and of a frame
// group's poses, the front faces towards the camera under culling, a palette as .lmp or as an
// image (the same pixels as the skin painted beforehand), the untextured warning, in-betweens at
// 10 → 60 FPS in `sequence` and `render --scene`, the formats sharing the extension, and what
// `mmm info` prints of two real models.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../loaders/mdl_builder.hpp"
#include <nlohmann/json.hpp>

#include "mmm/imageio/imageio.hpp"
#include "mmm/loaders/mdl.hpp"
#include "run_mmm.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

/// Index i of the test palette: (8i, 255 - i, 37i) mod 256; Quake's own palette is the game's.
loaders::MdlPalette test_palette() {
    loaders::MdlPalette palette{};
    for (std::size_t i = 0; i < 256; ++i)
        palette[i] = {static_cast<std::uint8_t>((8 * i) % 256), static_cast<std::uint8_t>(255 - i),
                      static_cast<std::uint8_t>((37 * i) % 256)};
    return palette;
}

/// The flag, its top edge at rise 0, 4, 8 bytes ("wave1".."wave3"), then a frame group of
/// "mid1" (rise 2) and "mid2" (rise 6) with intervals 0.1 and 0.2. Scale 1/4, so the flag is
/// half a unit wide.
MdlSpec cli_flag() {
    MdlSpec spec = flag_spec({0, 4, 8, 2, 6});
    spec.scale = {0.25f, 0.25f, 0.25f};
    group_last_frames(spec, {0.1f, 0.2f}, {"mid1", "mid2"});
    return spec;
}

class MdlCli : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override {
        const std::string bytes = build_mdl(cli_flag()).bytes;
        std::ofstream(dir / "flag.mdl", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        std::string lmp;
        for (const auto& colour : test_palette())
            for (const std::uint8_t c : colour) lmp.push_back(static_cast<char>(c));
        std::ofstream(dir / "test.lmp", std::ios::binary) << lmp;
    }
    RunResult mmm(std::vector<std::string> args) { return run_mmm(args, dir.path()); }
    /// `mmm info FILE` succeeds, silent on stderr, and prints `text`.
    void expect_info(const std::string& file, const std::string& text) {
        const RunResult r = mmm({"info", file});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(r.err, "");
        EXPECT_EQ(r.out, text);
    }
    /// What `mmm info --json FILE` prints (discarded when it is not JSON).
    nlohmann::json info_json(const std::string& file) {
        const RunResult r = mmm({"info", "--json", file});
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return nlohmann::json::parse(r.out, nullptr, false);
    }
    std::string render_hash(std::vector<std::string> args, const std::string& err = "", const std::string& eye = "0.25,0.6,2.6") {
        args.insert(args.end(), {"--size", "48x48", "--eye", eye, "--target", "0.25,0.6,0", "-q", "-o", "r.png"});
        const RunResult r = mmm(args);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(r.err, err);
        return pixel_hash(dir / "r.png");
    }
    std::string textured(std::vector<std::string> args, const std::string& eye = "0.25,0.6,2.6") {
        args.insert(args.end(), {"--palette", "test.lmp"});
        return render_hash(args, "", eye);
    }
};

TEST_F(MdlCli, InfoListsFramesGroupsSkinsAndAnimations) {
    expect_info("flag.mdl",
                "flag.mdl\n"
                "  frames      5 (the file's 4, frame groups expanded)\n"
                "  vertices    5 per frame (4 in the file; 1 on the seam's back side)\n"
                "  triangles   2\n"
                "  skins       1 of 8 x 4 palette indices\n"
                "    0          single\n"
                "  groups      1\n"
                "    entry 3    frames 3-4 (2), intervals 0.1 0.2\n"
                "  header      scale 0.25 0.25 0.25, translate 0 0 0\n"
                "              radius 2.5, eye 0 0 0.75, synctype 0, flags 8, size 1.5\n"
                "  animations  2\n"
                "    wave       frames 0-2 (3)\n"
                "    mid        frames 3-4 (2)\n");
    const nlohmann::json j = info_json("flag.mdl");
    EXPECT_EQ(j["frames"], 5);
    EXPECT_EQ(j["file_frames"], 4);
    EXPECT_EQ(j["vertices"], 5);
    EXPECT_EQ(j["frame_groups"].size(), 1u);
    EXPECT_EQ(j["frame_groups"][0]["first_frame"], 3);
    EXPECT_EQ(j["frame_groups"][0]["intervals"], nlohmann::json::array({double(0.1f), double(0.2f)}));
    EXPECT_EQ(j["animations"][1]["name"], "mid");
    EXPECT_EQ(j["skin"], nullptr);
}

// The two Free Models Project files: their frames, frame groups, names and counts are the
// files' own (their headers and sections, read by hand when they were added).
TEST_F(MdlCli, InfoOfTheRealModelsPrintsTheirFramesGroupsAndNames) {
    const fs::path tests_data = data_dir().parent_path();
    fs::copy_file(tests_data / "mdl" / "steg.mdl", dir / "steg.mdl");
    fs::copy_file(tests_data.parent_path().parent_path() / "golden/assets/fmp-mdl/tekmechbot.MDL", dir / "tekmechbot.MDL");
    expect_info("steg.mdl",
                "steg.mdl\n"
                "  frames      1 (the file's 1, frame groups expanded)\n"
                "  vertices    348 per frame (197 in the file; 151 on the seam's back side)\n"
                "  triangles   305\n"
                "  skins       1 of 12 x 10 palette indices\n"
                "    0          single\n"
                "  groups      0\n"
                "  header      scale 0.586234 0.116203 0.214923, translate -99.025 -15.7553 -0.266404\n"
                "              radius 114.143, eye 0 0 0, synctype 1, flags 0, size 33.6791\n"
                "  animations  1\n"
                "    base       frames 0-0 (1)\n");
    expect_info("tekmechbot.MDL",
                "tekmechbot.MDL\n"
                "  frames      22 (the file's 22, frame groups expanded)\n"
                "  vertices    1480 per frame (910 in the file; 570 on the seam's back side)\n"
                "  triangles   1748\n"
                "  skins       1 of 56 x 36 palette indices\n"
                "    0          single\n"
                "  groups      0\n"
                "  header      scale 0.19078 0.160747 0.145327, translate -26.8967 -26.4798 -1.23899\n"
                "              radius 52.035, eye 0 0 -24, synctype 1, flags 0, size 2.10946\n"
                "  animations  1\n"
                "    mech       frames 0-21 (22)\n");
    const nlohmann::json j = info_json("tekmechbot.MDL");
    EXPECT_EQ(j["frames"], 22);
    EXPECT_EQ(j["file_frames"], 22);
    EXPECT_EQ(j["file_vertices"], 910);
    EXPECT_EQ(j["frame_groups"], nlohmann::json::array());
    EXPECT_EQ(j["animations"], nlohmann::json::parse(R"([{"name": "mech", "first_frame": 0, "frame_count": 22}])"));
}

TEST_F(MdlCli, FramesRenderAndTheFrontFacesFaceTheCamera) {
    const std::string frame1 = textured({"render", "flag.mdl", "--frame", "1"});
    EXPECT_EQ(frame1, "ae4b6229dbeb849b");  // this renderer's exact pixels
    EXPECT_NE(frame1, textured({"render", "flag.mdl", "--frame", "2"}));
    EXPECT_EQ(textured({"render", "flag.mdl", "--frame", "1", "--cull"}), frame1);
    EXPECT_EQ(textured({"render", "flag.mdl", "--animation", "mid", "--frame", "1"}), textured({"render", "flag.mdl", "--frame", "4"}));
    // From behind, culling leaves nothing of the flag: only the blue background.
    textured({"render", "flag.mdl", "--cull", "--background", "0,0,1"}, "0.25,0.6,-2.6");
    const imageio::ImageResult behind = imageio::read_image(dir / "r.png");
    ASSERT_TRUE(behind.ok());
    for (std::size_t i = 0; i < behind.image.rgba.size(); ++i) ASSERT_EQ(behind.image.rgba[i], i % 4 >= 2 ? 1.0f : 0.0f) << i;
    // Without culling the back is drawn (unlit: black).
    textured({"render", "flag.mdl", "--background", "0,0,1"}, "0.25,0.6,-2.6");
    EXPECT_NE(pixel_hash(dir / "r.png"), pixel_hash(behind.image));
}

TEST_F(MdlCli, APaletteImageOrThePaintedSkinGiveTheLmpsPixels) {
    const std::string lmp = textured({"render", "flag.mdl"});
    core::Image palette_image;
    palette_image.width = palette_image.height = 16;
    for (const auto& colour : test_palette()) {
        for (const std::uint8_t c : colour) palette_image.rgba.push_back(float(c) / 255.0f);
        palette_image.rgba.push_back(1.0f);
    }
    ASSERT_EQ(imageio::write_image(dir / "palette.png", palette_image), "");
    EXPECT_EQ(render_hash({"render", "flag.mdl", "--palette", "palette.png"}), lmp);
    const loaders::MdlResult model = loaders::read_mdl(dir / "flag.mdl");
    ASSERT_TRUE(model.ok());
    ASSERT_EQ(imageio::write_image(dir / "skin.png", loaders::mdl_skin_image(model.model, 0, 0, test_palette())), "");
    EXPECT_EQ(render_hash({"render", "flag.mdl", "--texture0", "skin.png"}), lmp);
    // An image named after the model, next to it, is its skin (with a warning saying so).
    fs::copy_file(dir / "skin.png", dir / "flag.png");
    EXPECT_EQ(render_hash({"render", "flag.mdl"}, "flag.mdl: warning: names no skin; using 'flag.png' next to it, the first "
                                                  "image named after the model (flag.pcx, .png, .bmp, .jpg, .tga, in that "
                                                  "order) [skin-inferred]\n"),
              lmp);
}

TEST_F(MdlCli, WithoutAPaletteItIsDrawnUntexturedWithAWarning) {
    const std::string plain =
        render_hash({"render", "flag.mdl"},
                    "flag.mdl: warning: drawn untextured: its skins are indices into Quake's palette, which the file does "
                    "not hold; give the palette (--palette palette.lmp) or a skin image (--texture0, or an image named "
                    "after the model next to it) [texture-missing]\n");
    EXPECT_NE(plain, textured({"render", "flag.mdl"}));
    write_text(dir / "short.lmp", "abc");
    const RunResult bad = mmm({"render", "flag.mdl", "--palette", "short.lmp", "-o", "bad.png"});
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_EQ(bad.err, "short.lmp: error: a palette .lmp has 768 bytes (256 x R, G, B); this one has 3 [malformed-statement]\n");
    EXPECT_FALSE(fs::exists(dir / "bad.png"));
    write_text(dir / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const RunResult obj = mmm({"render", "m.obj", "--palette", "test.lmp", "-o", "bad.png"});
    EXPECT_EQ(obj.exit_code, 2);
    EXPECT_NE(obj.err.find("--palette: needs a Quake I MDL model"), std::string::npos) << obj.err;
}

TEST_F(MdlCli, InBetweensAt60FpsFromKeysAt10) {
    // wave: 3 keys at 10 FPS shown at 60, clamped: 2 * 6 + 1 = 13 frames, frame 6k exactly key k.
    const RunResult r = mmm({"sequence", "flag.mdl", "--animation", "wave", "--palette", "test.lmp", "--source-fps", "10",
                             "--display-fps", "60", "--size", "48x48", "--eye", "0.25,0.6,2.6", "--target", "0.25,0.6,0", "-q",
                             "-o", "seq"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(list_dir(dir / "seq").size(), 13u);
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0006.png"), textured({"render", "flag.mdl", "--frame", "1"}));
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0012.png"), textured({"render", "flag.mdl", "--frame", "2"}));
    // Half way from key 0 (rise 0) to key 1 (rise 4): the group's first pose, "mid1", rises 2.
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0003.png"), textured({"render", "flag.mdl", "--frame", "3"}));
    EXPECT_EQ(pixel_hash(dir / "seq" / "frame_0003.png"), "d99ba185a8460986");  // this renderer's exact pixels
    write_text(dir / "half.json", R"({"md2": {"file": "flag.mdl", "palette": "test.lmp", "display_fps": 60, "frame": 3}})");
    EXPECT_EQ(render_hash({"render", "--scene", "half.json"}), pixel_hash(dir / "seq" / "frame_0003.png"));
}

TEST_F(MdlCli, OtherMdlFormatsAreRefusedByName) {
    std::string bytes = build_mdl(cli_flag()).bytes;
    bytes.replace(0, 4, "IDST");
    std::ofstream(dir / "hl.mdl", std::ios::binary) << bytes;
    const RunResult render = mmm({"render", "hl.mdl", "-o", "hl.png"});
    EXPECT_EQ(render.exit_code, 1);
    EXPECT_EQ(render.err, "hl.mdl: error: byte 0: a Half-Life MDL (magic \"IDST\"), not Quake I's [wrong-format]\n");
    EXPECT_FALSE(fs::exists(dir / "hl.png"));
    const RunResult info = mmm({"info", "hl.mdl"});
    EXPECT_EQ(info.exit_code, 1);
    EXPECT_EQ(info.err, "hl.mdl: error: byte 0: a Half-Life MDL (magic \"IDST\"), not Quake I's [wrong-format]\n");
    const RunResult b = mmm({"render", "flag.mdl", "B.obj", "-o", "x.png"});
    EXPECT_EQ(b.exit_code, 2);
    EXPECT_NE(b.err.find("an MDL model has its own frames: give no B.obj"), std::string::npos) << b.err;
}

}  // namespace
}  // namespace mmm::test

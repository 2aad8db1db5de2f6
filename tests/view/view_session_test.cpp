// The viewer's glTF playback (view_session.hpp): the file is read once, and every moment is
// posed from it, so with the .gltf, its .bin and its textures removed after the first frame,
// later frames are still the ones `mmm render` drew for them from the file, messages included.
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

#include "mmm/scene/scene.hpp"
#include "view_session.hpp"
#include "view_state.hpp"

namespace {

namespace fs = std::filesystem;

/// A fresh folder holding a copy of Khronos MorphStressTest (.gltf, .bin, images), removed at the end.
class StressCopy {
public:
    StressCopy() {
        dir_ = fs::temp_directory_path() / ("mmm-view-session-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                           "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const fs::path sample = fs::path(MMM_GOLDEN_DIR) / "assets" / "khronos-morph" / "MorphStressTest";
        for (const fs::directory_entry& entry : fs::directory_iterator(sample)) {
            const std::string ext = entry.path().extension().string();
            if (ext == ".gltf" || ext == ".bin" || ext == ".png") fs::copy_file(entry.path(), dir_ / entry.path().filename());
        }
    }
    ~StressCopy() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    StressCopy(const StressCopy&) = delete;
    StressCopy& operator=(const StressCopy&) = delete;
    fs::path file() const { return dir_ / "MorphStressTest.gltf"; }
    /// Removes the model's files, so that anything read from now on fails.
    void remove_files() const {
        for (const char* name : {"MorphStressTest.gltf", "MorphStressTest.bin", "TinyGrid.png", "ColorSwatches.png"}) {
            ASSERT_TRUE(fs::remove(dir_ / name)) << name;
        }
    }

private:
    fs::path dir_;
};

mmm::scene::SceneSpec pulse(const fs::path& file, std::int64_t frame) {
    mmm::scene::GltfScene g;
    g.path = file;
    g.animation = "Pulse";
    g.display_fps = 60.0;
    g.frame = frame;
    mmm::scene::SceneSpec spec;
    spec.width = spec.height = 40;
    spec.threads = 1;
    spec.source = g;
    return spec;
}

/// What `mmm render` draws for the spec, and the messages it has.
struct Rendered {
    std::vector<std::uint8_t> rgba8;
    std::vector<std::string> messages;
};

Rendered render(const mmm::scene::SceneSpec& spec) {
    const mmm::scene::PreparedScene p = mmm::scene::prepare_scene(spec);
    EXPECT_TRUE(p.ok());
    Rendered r;
    r.rgba8 = mmm::scene::render_scene(p, 1).to_rgba8();
    for (const mmm::core::Diagnostic& d : p.diagnostics) r.messages.push_back(mmm::core::format_diagnostic(d));
    return r;
}

std::vector<std::string> texts(const std::vector<mmm::view::Message>& messages) {
    std::vector<std::string> out;
    for (const mmm::view::Message& m : messages) out.push_back(m.text);
    return out;
}

TEST(ViewSession, GltfPlaybackPosesEveryFrameFromTheFileReadOnce) {
    const StressCopy copy;
    const std::vector<std::int64_t> frames = {97, 190, 382, 0};
    std::vector<Rendered> expected;
    for (const std::int64_t k : frames) expected.push_back(render(pulse(copy.file(), k)));
    ASSERT_NE(expected[0].rgba8, expected[1].rgba8);

    mmm::view::ViewSession session;
    mmm::view::ViewState state;
    state.spec = pulse(copy.file(), frames[0]);
    ASSERT_TRUE(session.update(state));
    ASSERT_TRUE(session.has_frame());
    EXPECT_EQ(session.frame().rgba8, expected[0].rgba8);
    EXPECT_TRUE(session.frame().color.empty());  // the window's bytes alone are kept
    EXPECT_EQ(state.length.gltf_end, static_cast<double>(6.36666679f));  // Pulse's length, for the slider
    copy.remove_files();
    EXPECT_FALSE(mmm::scene::prepare_scene(pulse(copy.file(), frames[1])).ok());  // nothing left to read
    for (std::size_t i = 1; i < frames.size(); ++i) {
        mmm::view::set_frame(state, frames[i]);
        ASSERT_TRUE(state.dirty);
        ASSERT_TRUE(session.update(state));
        ASSERT_TRUE(session.has_frame()) << "frame " << frames[i];
        EXPECT_EQ(session.frame().rgba8, expected[i].rgba8) << "frame " << frames[i];
        EXPECT_EQ(texts(session.messages()), expected[i].messages) << "frame " << frames[i];
    }
}

}  // namespace

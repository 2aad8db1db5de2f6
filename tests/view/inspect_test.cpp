// The viewer's pixel inspector without a window (view_inspect.hpp): a click's window point to the
// image pixel, the outline's corners, and the trace of the pinned pixel, which is always of the
// frame shown: `mmm trace --json` of the scene the viewer would save, to the byte, traced again
// when the frame changes and not otherwise.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mmm/raster/trace.hpp"
#include "mmm/scene/scene.hpp"
#include "mmm/scene/sources.hpp"
#include "trace_json.hpp"
#include "view_inspect.hpp"
#include "view_session.hpp"
#include "view_state.hpp"

namespace {

using mmm::view::ImagePlace;
using mmm::view::PixelPin;
using mmm::view::ScreenPoint;

TEST(ViewInspect, AWindowPointIsThePixelItFallsInRightOfThePanel) {
    const ImagePlace place{340, 0, 256, 200};
    EXPECT_EQ(mmm::view::pixel_at(place, 340.0f, 0.0f), (PixelPin{0, 0}));
    EXPECT_EQ(mmm::view::pixel_at(place, 340.99f, 0.99f), (PixelPin{0, 0}));
    EXPECT_EQ(mmm::view::pixel_at(place, 468.5f, 17.0f), (PixelPin{128, 17}));
    EXPECT_EQ(mmm::view::pixel_at(place, 595.9f, 199.9f), (PixelPin{255, 199}));
    for (const auto& [x, y] : {std::pair{339.9f, 5.0f}, {596.0f, 5.0f}, {400.0f, 200.0f}, {400.0f, -0.5f}}) {
        EXPECT_FALSE(mmm::view::pixel_at(place, x, y)) << x << ", " << y;
    }
}

TEST(ViewInspect, OnAHighDensityDisplayAWindowUnitIsSeveralPixels) {
    // Window units are half the renderer's pixels: the picture starts at window x 170.
    const ImagePlace place{340, 0, 256, 256, 2.0f, 2.0f};
    EXPECT_EQ(mmm::view::pixel_at(place, 170.0f, 0.0f), (PixelPin{0, 0}));
    EXPECT_EQ(mmm::view::pixel_at(place, 234.25f, 10.5f), (PixelPin{128, 21}));
    EXPECT_FALSE(mmm::view::pixel_at(place, 169.9f, 10.0f));
}

TEST(ViewInspect, AFixedPointCornerLiesInThePixelBelowAndLeftOfIt) {
    const ImagePlace place{340, 10, 256, 256};
    EXPECT_EQ(mmm::view::screen_point(place, 128 * 256 + 255, 3 * 256), (ScreenPoint{468, 13}));
    // Left of and above the picture (a corner made by clipping): rounded down, not towards 0.
    EXPECT_EQ(mmm::view::screen_point(place, -1, -257), (ScreenPoint{339, 8}));
}

/// The viewer's state showing a golden scene, and its session with the first frame drawn.
struct Shown {
    mmm::view::ViewState state;
    mmm::view::ViewSession session;
    explicit Shown(const std::string& golden) {
        const auto loaded = mmm::scene::load_scene_json(std::filesystem::path(MMM_GOLDEN_DIR) / golden / "scene.json");
        EXPECT_TRUE(loaded.ok());
        state.spec = loaded.spec;
        EXPECT_TRUE(session.update(state));
    }
    /// `mmm trace --json` of the scene the viewer would save now (shown_spec), at `pixel`.
    std::string expected_json(PixelPin pixel) const {
        const mmm::scene::PreparedScene p = mmm::scene::prepare_scene(mmm::view::shown_spec(state));
        EXPECT_TRUE(p.ok());
        const mmm::raster::PixelTrace trace = mmm::raster::trace_pixel(p.mesh(), p.scene, pixel.x, pixel.y);
        const mmm::scene::Sources sources =
            mmm::scene::find_sources(mmm::view::shown_spec(state), mmm::cli::trace_format::winner_query(trace));
        return mmm::view::trace_json_text(trace, sources);
    }
    /// What the viewer writes for the inspector's trace (`inspect X Y FILE`): with its places.
    std::string viewer_json(mmm::view::Inspector& inspector, const mmm::raster::PixelTrace& trace) const {
        return mmm::view::trace_json_text(trace, inspector.sources(mmm::view::shown_spec(state)));
    }
};

TEST(ViewInspect, NothingIsTracedUntilAPixelIsPinnedInInspectMode) {
    Shown shown("cube_t050");
    mmm::view::Inspector inspector;
    EXPECT_EQ(inspector.trace(shown.state, shown.session), nullptr);
    mmm::view::pin_pixel(shown.state, {128, 128});
    EXPECT_TRUE(shown.state.inspecting);
    EXPECT_FALSE(shown.state.dirty);  // pinning draws nothing anew
    EXPECT_NE(inspector.trace(shown.state, shown.session), nullptr);
    mmm::view::press_key(shown.state, "I");  // off: the pin is forgotten
    EXPECT_FALSE(shown.state.pinned);
    EXPECT_EQ(inspector.trace(shown.state, shown.session), nullptr);
}

TEST(ViewInspect, ThePinnedPixelIsTracedOnTheFrameShownAndAgainWhenItChanges) {
    Shown shown("cube_t050");
    mmm::view::Inspector inspector;
    const PixelPin pixel{128, 128};
    mmm::view::pin_pixel(shown.state, pixel);
    const mmm::raster::PixelTrace* trace = inspector.trace(shown.state, shown.session);
    ASSERT_NE(trace, nullptr);
    ASSERT_GE(trace->winner, 0);
    EXPECT_FALSE(trace->fragment.textures.empty());  // a textured, lit pixel
    EXPECT_EQ(shown.viewer_json(inspector, *trace), shown.expected_json(pixel));
    // The places the panel shows: the visible triangle's f line in both files of the morph.
    const mmm::scene::Sources& places = inspector.sources(mmm::view::shown_spec(shown.state));
    ASSERT_EQ(places.primitive.size(), 2u);
    EXPECT_EQ(places.primitive[0].what, "f");
    EXPECT_GT(places.primitive[0].line, 0u);
    const std::vector<std::uint8_t> bytes = shown.session.frame().to_rgba8();
    for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(trace->rgba8[c], bytes[(128u * 256u + 128u) * 4u + c]);
    inspector.trace(shown.state, shown.session);
    EXPECT_EQ(inspector.traces(), 1u);  // the same frame: not traced again

    const std::string at_half = shown.viewer_json(inspector, *trace);
    mmm::view::set_t(shown.state, 0.25f);
    ASSERT_TRUE(shown.session.update(shown.state));
    trace = inspector.trace(shown.state, shown.session);
    ASSERT_NE(trace, nullptr);
    EXPECT_EQ(inspector.traces(), 2u);
    EXPECT_NE(shown.viewer_json(inspector, *trace), at_half);
    EXPECT_EQ(shown.viewer_json(inspector, *trace), shown.expected_json(pixel));

    // A moved camera and a debug view: the state's own camera, not the scene file's.
    mmm::view::orbit(shown.state, 20.0f, 5.0f);
    mmm::view::set_debug_view(shown.state, mmm::raster::DebugView::normals);
    ASSERT_TRUE(shown.session.update(shown.state));
    trace = inspector.trace(shown.state, shown.session);
    ASSERT_NE(trace, nullptr);
    EXPECT_EQ(trace->debug_view, mmm::raster::DebugView::normals);
    EXPECT_EQ(shown.viewer_json(inspector, *trace), shown.expected_json(pixel));
}

TEST(ViewInspect, TheOutlineIsTheVisibleTrianglesRasterizedCorners) {
    Shown shown("cube_t050");
    mmm::view::Inspector inspector;
    mmm::view::pin_pixel(shown.state, {128, 128});
    const mmm::raster::PixelTrace* trace = inspector.trace(shown.state, shown.session);
    ASSERT_NE(trace, nullptr);
    const ImagePlace place{340, 0, 256, 256};
    const auto outline = mmm::view::winner_outline(*trace, place);
    ASSERT_TRUE(outline);
    const auto& corners = trace->candidates[static_cast<std::size_t>(trace->winner)].corners;
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ((*outline)[i], (ScreenPoint{340 + corners[i].fixed_x / 256, corners[i].fixed_y / 256})) << i;
    }
    // The background: no triangle, no outline.
    mmm::view::pin_pixel(shown.state, {2, 2});
    trace = inspector.trace(shown.state, shown.session);
    ASSERT_NE(trace, nullptr);
    EXPECT_EQ(trace->winner, -1);
    EXPECT_FALSE(mmm::view::winner_outline(*trace, place));
    EXPECT_EQ(shown.viewer_json(inspector, *trace), shown.expected_json({2, 2}));
}

TEST(ViewInspect, APixelOutsideTheFrameHasNoTrace) {
    Shown shown("cube_t050");
    mmm::view::Inspector inspector;
    mmm::view::pin_pixel(shown.state, {256, 0});
    EXPECT_EQ(inspector.trace(shown.state, shown.session), nullptr);
    EXPECT_FALSE(shown.session.trace({0, 256}));
    EXPECT_FALSE(mmm::view::ViewSession().trace({0, 0}));  // no frame yet
}

}  // namespace

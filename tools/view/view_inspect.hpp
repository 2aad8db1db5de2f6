#pragma once
// The pixel inspector without a window (the I key, `inspect X Y` in a script), as RenderDoc's
// pixel history is for a GPU: where a click on the picture lands in the image, the trace of the
// pinned pixel (raster::trace_pixel, mmm/raster/trace.hpp) kept of the frame shown, its JSON, and
// the outline of the visible triangle over the picture. view_inspect_panel.cpp shows it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "mmm/raster/trace.hpp"
#include "mmm/scene/sources.hpp"
#include "view_session.hpp"
#include "view_state.hpp"

namespace mmm::view {

/// Where the picture is drawn, in the renderer's pixels: 1:1, its top-left corner at (x, y).
/// scale_x, scale_y: renderer pixels per window unit (a mouse coordinate), 1 unless the window
/// is on a high-density display.
struct ImagePlace {
    int x = 0, y = 0, width = 0, height = 0;
    float scale_x = 1.0f, scale_y = 1.0f;
};

/// The image pixel under the window point (window_x, window_y) (SDL's mouse coordinates); nullopt
/// off the picture.
std::optional<PixelPin> pixel_at(const ImagePlace& place, float window_x, float window_y);

/// The colours drawn over the picture in inspect mode: the visible triangle's outline (magenta)
/// and the square around the pinned pixel (yellow). The tests look for them on the screen.
struct OverlayColour {
    std::uint8_t r = 0, g = 0, b = 0;
};
constexpr OverlayColour k_outline_colour{255, 0, 255};
constexpr OverlayColour k_marker_colour{255, 255, 0};

/// A renderer pixel.
struct ScreenPoint {
    int x = 0, y = 0;
    bool operator==(const ScreenPoint&) const = default;
};

/// The renderer pixel that image point (x, y) in 24.8 fixed point (1/256 px, y down, the trace's
/// snapped corners) lies in.
ScreenPoint screen_point(const ImagePlace& place, std::int64_t fixed_x, std::int64_t fixed_y);

/// The visible triangle's three corners as rasterized (after clipping and snapping: the trace's
/// candidates[winner].corners) in renderer pixels; a segment's two ends (the second repeated)
/// or a point three times; nullopt for the background.
std::optional<std::array<ScreenPoint, 3>> winner_outline(const raster::PixelTrace& trace, const ImagePlace& place);

/// The trace's JSON as `mmm trace --json` prints it, to the byte (tools/common's trace_json and
/// dump_json, then a newline), with the places `sources` found in the files.
std::string trace_json_text(const raster::PixelTrace& trace, const scene::Sources& sources);

/// The pinned pixel's trace, always of the frame shown: traced again when the session has drawn
/// another frame (t, the frame, the camera or a switch changed) or another pixel is pinned, since
/// a user who pins a pixel and moves the slider expects the panel to explain the picture in front
/// of them, not one that is gone.
class Inspector {
public:
    /// nullptr when no pixel is pinned, there is no frame, or the pixel is outside it.
    const raster::PixelTrace* trace(const ViewState& state, const ViewSession& session);
    /// How many traces it has made.
    std::uint64_t traces() const { return traces_; }
    /// Milliseconds the last trace took (shown in the panel: a trace costs about a draw).
    double trace_ms() const { return trace_ms_; }
    /// Where the traced pixel's visible triangle and its corners were written (scene::find_sources
    /// for `spec`, the frame shown). It reads the files again, so it is looked up only when the
    /// triangle, its corners or the files of the frame change. Call after trace().
    const scene::Sources& sources(const scene::SceneSpec& spec);

private:
    std::optional<raster::PixelTrace> trace_;
    std::optional<PixelPin> traced_pin_;
    std::uint64_t traced_generation_ = 0;
    std::uint64_t traces_ = 0;
    double trace_ms_ = 0.0;
    std::string sources_key_;
    scene::Sources sources_;
};

}  // namespace mmm::view

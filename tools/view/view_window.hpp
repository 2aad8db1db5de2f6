#pragma once
// The window of `mmm view`: SDL2 + Dear ImGui on SDL_Renderer. The picture is mmm's own
// framebuffer, drawn 1:1 with its top-left corner at (k_panel_width, 0) of the window; the
// panel of widgets and messages is to its left, and in inspect mode the pixel trace to its right.
#include <string>

#include "view_state.hpp"

namespace mmm::view {

constexpr int k_panel_width = 340;
constexpr int k_min_window_height = 560;
/// Inspect mode widens the window by a column right of the picture for the pixel trace.
constexpr int k_trace_column_width = 420;

struct WindowOptions {
    std::string save_as = "mmm-view";  ///< S writes SAVE_AS-NNNN.png and .json
};

/// Opens the window and runs until it is closed (or the script quits). Returns the exit code:
/// 0, or 1 when the window cannot be opened or a script command fails to write its file (the
/// error printed). Without SDL2 and ImGui at
/// build time: prints that and returns 1.
int run_window(ViewState& state, const Script& script, const WindowOptions& options);

}  // namespace mmm::view

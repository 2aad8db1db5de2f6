#pragma once
// Rendering an animation, shared by `mmm sequence` and `mmm demo --frames N`.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mmm/scene/player.hpp"
#include "mmm/scene/scene.hpp"
#include "mmm/scene/timeline.hpp"

namespace mmm::cli {

struct SequenceOutputs {
    std::filesystem::path dir;            ///< frames go to dir/frame_0000.<extension>, ...
    std::string extension = "png";
    std::filesystem::path gif;            ///< empty: no GIF
    double gif_fps = 25.0;
    std::filesystem::path contact_sheet;  ///< empty: no contact sheet
    int columns = 0;                      ///< 0: about the square root of the frame count
    int thumb_width = 128;                ///< thumbnails are the frame shrunk by a whole factor to fit
    bool quiet = false;                   ///< no progress output
    bool clean = false;                   ///< remove frames of an earlier, longer run (see stale_frames)
    std::string command = "sequence";     ///< names the command in an out-of-memory error
};

/// Renders and writes frames 0 .. frames - 1 of `timeline` (Timeline::show on spec's source),
/// each posed by `player` (progress on stdout), then the GIF and the contact sheet, then removes
/// the stale frames (`clean`) or warns that they remain. The files are written with
/// spec.output.force. Returns the exit code (0, or 1 after printing why a frame could not be
/// drawn or a file could not be written or removed).
int render_sequence(const scene::SceneSpec& spec, scene::Player& player, const scene::Timeline& timeline, int frames,
                    const SequenceOutputs& outputs);

/// Why the contact sheet of `frames` frames of width × height cannot be made (over
/// 8192 × 8192 pixels, or a side over 16384), naming the flags that size it; "" when it can.
std::string contact_sheet_problem(const SequenceOutputs& outputs, int frames, int width, int height);

/// "frame_0007.png" for k = 7.
std::string frame_name(int k, const std::string& extension);

/// The files in `dir` named exactly as frame_name(k, extension) names them for some k >= frames:
/// what an earlier, longer run left behind. Nothing else (other names, other extensions) is
/// ever listed. Sorted by name.
std::vector<std::filesystem::path> stale_frames(const std::filesystem::path& dir, int frames, const std::string& extension);

}  // namespace mmm::cli

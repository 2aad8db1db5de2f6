#pragma once
// Rendering an animation, shared by `mmm sequence` and `mmm demo --frames N`.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mmm/morph/morph.hpp"
#include "mmm/scene/scene.hpp"

namespace mmm::cli {

// The commands are a layer over mmm::scene: its names read as the CLI's own.
using namespace mmm::scene;

/// How many frames, and how each is chosen: the morph keys[0] → keys[1] with t = k / (N - 1),
/// or keyframes authored at source_fps shown at display_fps (morph::sample_keys).
struct SequencePlan {
    bool keyframes = false;
    int frames = 30;
    double source_fps = 0.0, display_fps = 0.0;
    morph::EndMode end = morph::EndMode::clamp;
    std::size_t key_count = 2;

    /// Which two of the loaded keys, at which local t and texture blend, frame k shows (the
    /// choice's keys stay empty: from and to index the keys the sequence loaded).
    FrameChoice frame(int k, const SceneSpec& spec) const;
};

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

/// Renders and writes every frame (progress on stdout), then the GIF and the contact sheet,
/// then removes the stale frames (`clean`) or warns that they remain. The files are written
/// with spec.output.force. Returns the exit code (0, or 1 after printing why a file could not
/// be written or removed).
int render_sequence(const SceneSpec& spec, const SceneAssets& assets, const SequencePlan& plan,
                    const SequenceOutputs& outputs);

/// Why the contact sheet of `frames` frames of width × height cannot be made (over
/// k_max_pixels, or a side over 16384), naming the flags that size it; "" when it can.
/// A glTF source's animation sampled at the plan's display_fps: frame k is the moment
/// k / display_fps s posed from `model` (the file read once), the frame load_gltf_assets gives.
/// Returns the exit code, as render_sequence.
int render_gltf_sequence(const SceneSpec& spec, const LoadedGltf& model, const SequencePlan& plan,
                         const SequenceOutputs& outputs);

std::string contact_sheet_problem(const SequenceOutputs& outputs, int frames, int width, int height);

/// "frame_0007.png" for k = 7.
std::string frame_name(int k, const std::string& extension);

/// The files in `dir` named exactly as frame_name(k, extension) names them for some k >= frames:
/// what an earlier, longer run left behind. Nothing else (other names, other extensions) is
/// ever listed. Sorted by name.
std::vector<std::filesystem::path> stale_frames(const std::filesystem::path& dir, int frames, const std::string& extension);

}  // namespace mmm::cli

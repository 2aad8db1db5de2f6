#pragma once
// The viewer's drawing, without a window: plays the state's source with a scene::Player (read
// once, and again only when the source's files, the texture mipmaps or an untouched camera's
// framing change; so playing keyframes or a glTF animation reads nothing more),
// draws the state with mmm::scene, keeps the messages of the loaders, and saves the frame as a
// PNG with the scene file that reproduces it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mmm/core/diagnostics.hpp"
#include "mmm/raster/raster.hpp"
#include "mmm/raster/trace.hpp"
#include "mmm/scene/player.hpp"
#include "mmm/scene/scene.hpp"
#include "view_state.hpp"

namespace mmm::view {

/// One line of the messages panel.
struct Message {
    enum class Level { note, warning, error };
    Level level = Level::warning;
    std::string text;  ///< "FILE:LINE:COL: warning: ... [code]" as the CLI prints it
};

class ViewSession {
public:
    /// Brings the frame up to date with `state`: loads and draws when state.dirty (clearing it).
    /// Returns true when a new frame was drawn.
    bool update(ViewState& state);

    /// The frame, drawn into the same buffer every time (no allocation while the size stays).
    const raster::Framebuffer& frame() const { return frame_; }
    bool has_frame() const { return frame_.width > 0; }
    /// Milliseconds the last frame took in mmm (morph + draw), and the last load.
    double frame_ms() const { return frame_ms_; }
    double load_ms() const { return load_ms_; }
    std::uint64_t triangles() const { return triangles_; }
    /// Counts the frames drawn (and failed loads): changes whenever frame() may have.
    std::uint64_t generation() const { return generation_; }

    /// raster::trace_pixel of `pixel` on the very mesh and scene the frame was drawn from (the
    /// same t or frame, camera, lights, switches and debug view): its colour is the frame's pixel
    /// to the bit. nullopt without a frame or for a pixel outside it.
    std::optional<raster::PixelTrace> trace(PixelPin pixel) const;

    /// The loaders' warnings and errors of the assets shown, then the viewer's own notes.
    std::vector<Message> messages() const;
    void note(Message::Level level, std::string text);

    /// Writes the frame to `png` and, beside it with the extension .json, the scene that
    /// reproduces it (its output is `png`). Returns "" or the error. Nothing is written when
    /// either target is refused.
    std::string save(const ViewState& state, const std::filesystem::path& png) const;

private:
    /// What the loaded scene::Player was read for: another source file, the texture mipmaps,
    /// or (while the camera is the scene's own framing) the size asks for a new one.
    struct AssetsKey {
        std::vector<std::filesystem::path> files;
        std::string md2_animation;
        bool mipmaps = false;
        int width = 0, height = 0;  ///< only while the camera is the scene's own framing
        bool operator==(const AssetsKey&) const = default;
    };
    AssetsKey key_of(const ViewState& state) const;
    void load(ViewState& state);
    /// The frame count of an MD2 just loaded, the length of a glTF animation (from the loaded
    /// file): what the panel's slider and the step controls stop at.
    AnimationLength length_of(const scene::SceneSpec& spec) const;
    void draw(ViewState& state);

    /// What the morphed vertex arrays depend on: a change of camera or switch draws the
    /// prepared scene again without morphing (or copying the textures) again.
    struct MorphKey {
        std::uint64_t player = 0;
        std::int64_t frame = 0;     ///< keyframes, MD2, glTF: the display frame
        float t = 0.0f;             ///< a morph's t, keyframes' local t
        double seconds = 0.0;       ///< glTF: the moment
        std::string animation;      ///< glTF: the animation
        std::vector<float> weights; ///< blend shapes
        bool morph_texcoords = true;
        bool operator==(const MorphKey&) const = default;
    };
    MorphKey morph_key(const scene::SceneSpec& spec) const;

    std::optional<AssetsKey> loaded_key_;
    /// Reads the source once (every key of a keyframe scene when they share their materials, a
    /// glTF file with its textures) and poses each frame from it.
    std::optional<scene::Player> player_;
    std::uint64_t players_ = 0;
    std::optional<MorphKey> prepared_key_;
    scene::PreparedScene prepared_;
    raster::Framebuffer frame_;
    std::vector<core::Diagnostic> frame_diagnostics_;
    std::vector<Message> notes_;
    double frame_ms_ = 0.0, load_ms_ = 0.0;
    std::uint64_t triangles_ = 0;
    std::uint64_t generation_ = 0;
};

/// The byte order of the 8-bit pixels write_rgba8 writes.
enum class ByteOrder { rgba, bgra };

/// Writes `frame` as 8-bit pixels, top row first, each row starting `pitch` bytes after the
/// previous one (the bytes between rows are left alone): the bytes of raster's to_rgba8 (GL's
/// round(clamp(c) * 255)), in `order`: the kept 8-bit plane copied (the session's frames), else
/// the float colour converted. For the window's texture, written in place.
void write_rgba8(const raster::Framebuffer& frame, std::uint8_t* rows, std::size_t pitch, ByteOrder order);

/// The first of BASE-0001.png, BASE-0002.png ... for which neither the .png nor the .json exists.
std::filesystem::path next_save_path(const std::string& base);

}  // namespace mmm::view

// Loading, drawing and saving for the viewer (view_session.hpp).
#include "view_session.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <limits>
#include <system_error>
#include <variant>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "mmm/core/output.hpp"
#include "mmm/scene/scene_writer.hpp"
#include "view_animation.hpp"

namespace mmm::view {

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// What load_assets puts into the raster scene from the spec, for the settings the viewer
/// changes without loading again: the library's own fill_scene_options, then the lights and the
/// camera the viewer holds.
void apply_options(const scene::SceneSpec& spec, const raster::Camera& camera, raster::Scene& scene) {
    scene::fill_scene_options(spec, scene);
    scene.lights = spec.lights;
    scene.camera = camera;
}

bool trilinear(const scene::SceneSpec& spec) {
    return spec.texture0.sampler.filter == raster::Filter::trilinear ||
           spec.texture1.sampler.filter == raster::Filter::trilinear;
}

std::uint32_t bits_of(float f) { return std::bit_cast<std::uint32_t>(f); }

/// Framebuffer::to_rgba8's byte, round(clamp(c) * 255) with halves up, without std::round and
/// without branches: every choice is an integer mask. The float bits order non-negative floats
/// as their values; below 1 the product c * 255 is the same float as to_rgba8's, and the part
/// above its integer part (exact, both below 256) decides the rounding.
std::uint8_t to_byte(float c) {
    const std::uint32_t u = bits_of(c);
    const std::uint32_t below_one = 0u - static_cast<std::uint32_t>(u < bits_of(1.0f));  // +0 <= c < 1
    const std::uint32_t one_or_more = 0u - (static_cast<std::uint32_t>(u >= bits_of(1.0f)) &
                                            static_cast<std::uint32_t>(u <= bits_of(std::numeric_limits<float>::infinity())));
    const float scaled = std::bit_cast<float>(u & below_one) * 255.0f;  // NaN and negatives: 0
    const int whole = static_cast<int>(scaled);
    const std::uint32_t up = static_cast<std::uint32_t>(bits_of(scaled - static_cast<float>(whole)) >= bits_of(0.5f));
    return static_cast<std::uint8_t>((static_cast<std::uint32_t>(whole) + up) | (one_or_more & 255u));
}

#if defined(__SSE2__)
/// to_byte of four floats at once, the same steps: maxps with 0 then minps with 1 clamp (maxps
/// gives its second operand, 0, for a NaN and for -0), then the same product, truncation and
/// comparison of the fraction with one half (the mask is -1 where it rounds up).
__m128i to_bytes4(__m128 c) {
    const __m128 clamped = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    const __m128 scaled = _mm_mul_ps(clamped, _mm_set1_ps(255.0f));
    const __m128i whole = _mm_cvttps_epi32(scaled);
    const __m128 fraction = _mm_sub_ps(scaled, _mm_cvtepi32_ps(whole));
    return _mm_sub_epi32(whole, _mm_castps_si128(_mm_cmpge_ps(fraction, _mm_set1_ps(0.5f))));
}

/// Four pixels, 16 floats, to 16 bytes; with Bgra the floats of each pixel are reordered first.
template <bool Bgra>
void write_4_pixels(const float* in, std::uint8_t* out) {
    __m128i bytes[4];
    for (int i = 0; i < 4; ++i) {
        __m128 pixel = _mm_loadu_ps(in + 4 * i);
        if constexpr (Bgra) pixel = _mm_shuffle_ps(pixel, pixel, _MM_SHUFFLE(3, 0, 1, 2));
        bytes[i] = to_bytes4(pixel);
    }
    const __m128i words = _mm_packs_epi32(bytes[0], bytes[1]), more = _mm_packs_epi32(bytes[2], bytes[3]);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_packus_epi16(words, more));
}
#endif

/// One row: four pixels at a time where SSE2 is there, the rest with to_byte.
template <bool Bgra>
void write_row(const glm::vec4* in, std::size_t width, std::uint8_t* out) {
    const float* channels = &in[0].r;  // glm::vec4 is four packed floats, r g b a
    std::size_t x = 0;
#if defined(__SSE2__)
    for (; x + 4 <= width; x += 4) write_4_pixels<Bgra>(channels + 4 * x, out + 4 * x);
#endif
    constexpr int red = Bgra ? 2 : 0, blue = 2 - red;
    for (; x < width; ++x) {
        out[4 * x + red] = to_byte(channels[4 * x]);
        out[4 * x + 1] = to_byte(channels[4 * x + 1]);
        out[4 * x + blue] = to_byte(channels[4 * x + 2]);
        out[4 * x + 3] = to_byte(channels[4 * x + 3]);
    }
}

}  // namespace

namespace {

/// The kept 8-bit plane's rows, copied, or with red and blue swapped for bgra.
void copy_rgba8(const raster::Framebuffer& frame, std::uint8_t* rows, std::size_t pitch, ByteOrder order) {
    const std::size_t row = static_cast<std::size_t>(frame.width) * 4;
    for (std::size_t y = 0; y < static_cast<std::size_t>(frame.height); ++y) {
        const std::uint8_t* in = frame.rgba8.data() + y * row;
        std::uint8_t* out = rows + y * pitch;
        if (order == ByteOrder::rgba) {
            std::memcpy(out, in, row);
            continue;
        }
        for (std::size_t i = 0; i < row; i += 4) {
            out[i] = in[i + 2];
            out[i + 1] = in[i + 1];
            out[i + 2] = in[i];
            out[i + 3] = in[i + 3];
        }
    }
}

}  // namespace

void write_rgba8(const raster::Framebuffer& frame, std::uint8_t* rows, std::size_t pitch, ByteOrder order) {
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
    const std::size_t width = static_cast<std::size_t>(frame.width);
    if (frame.keep.rgba8 && frame.rgba8.size() == width * static_cast<std::size_t>(frame.height) * 4) {
        return copy_rgba8(frame, rows, pitch, order);
    }
    for (std::size_t y = 0; y < static_cast<std::size_t>(frame.height); ++y) {
        const glm::vec4* in = frame.color.data() + y * width;
        if (order == ByteOrder::bgra) {
            write_row<true>(in, width, rows + y * pitch);
        } else {
            write_row<false>(in, width, rows + y * pitch);
        }
    }
}

ViewSession::AssetsKey ViewSession::key_of(const ViewState& state) const {
    AssetsKey key;
    key.files = source_files(state.spec);
    if (const auto* md2 = std::get_if<scene::Md2Keyframes>(&state.spec.source)) key.md2_animation = md2->animation;
    key.mipmaps = trilinear(state.spec);
    if (!state.camera_moved) {
        key.width = state.spec.width;
        key.height = state.spec.height;
    }
    return key;
}

namespace {

/// The spec a frame is read and posed with: the lights and camera come from the spec on the
/// first load only, later the state owns them; an untouched camera stays the scene's framing.
scene::SceneSpec posed_spec(const ViewState& state) {
    scene::SceneSpec spec = state.lights_known ? shown_spec(state) : state.spec;
    if (!state.camera_moved) spec.camera = state.spec.camera;
    return spec;
}

}  // namespace

void ViewSession::load(ViewState& state) {
    const auto start = std::chrono::steady_clock::now();
    const scene::SceneSpec spec = posed_spec(state);
    prepared_key_.reset();
    prepared_ = {};
    player_.emplace(spec, scene::KeyLoading::all);
    // A key that cannot be morphed with the first: the frames whose pairs can are still shown,
    // each pair read as `mmm render --frame` reads it.
    if (!player_->ok() && std::holds_alternative<scene::Keyframes>(spec.source)) player_.emplace(spec, scene::KeyLoading::pairwise);
    ++players_;
    load_ms_ = ms_since(start);
    loaded_key_ = key_of(state);
    state.length = length_of(spec);
    const scene::SceneAssets& assets = player_->assets();
    if (!assets.ok()) return;
    if (!state.camera_moved) state.camera = assets.scene.camera;
    if (!state.lights_known) {
        state.lights = assets.scene.lights;
        state.light_on.assign(state.lights.size(), true);
        state.lights_known = true;
    }
}

AnimationLength ViewSession::length_of(const scene::SceneSpec& spec) const {
    AnimationLength length;
    if (std::holds_alternative<scene::Md2Keyframes>(spec.source) && player_->ok()) length.md2_keys = player_->assets().keys.size();
    const auto* gltf = std::get_if<scene::GltfScene>(&spec.source);
    if (gltf == nullptr || gltf->animation.empty()) return length;
    const scene::GltfTimeline timeline = player_->gltf()->timeline(*gltf);
    length.gltf_end = timeline.end;
    length.gltf_known = timeline.ok();
    return length;
}

ViewSession::MorphKey ViewSession::morph_key(const scene::SceneSpec& spec) const {
    MorphKey key;
    key.player = players_;
    key.t = scene::source_t(spec.source);
    key.morph_texcoords = spec.morph_texcoords;
    if (const auto* keys = std::get_if<scene::Keyframes>(&spec.source)) key.frame = keys->frame;
    if (const auto* md2 = std::get_if<scene::Md2Keyframes>(&spec.source)) key.frame = md2->frame;
    if (const auto* shapes = std::get_if<scene::BlendShapes>(&spec.source)) {
        key.weights = shapes->weights;
        for (const auto& named : shapes->named_weights) key.weights.push_back(named.second);  // a file's own shapes
    }
    if (const auto* gltf = std::get_if<scene::GltfScene>(&spec.source)) {
        key.seconds = scene::gltf_seconds(*gltf);
        key.animation = gltf->animation;
        key.frame = gltf->frame;
        key.weights = gltf->weights;
    }
    return key;
}

void ViewSession::draw(ViewState& state) {
    const scene::SceneSpec spec = posed_spec(state);
    const auto start = std::chrono::steady_clock::now();
    const MorphKey key = morph_key(spec);
    if (!prepared_key_ || !(*prepared_key_ == key)) {
        prepared_ = player_->prepare(spec);
        prepared_key_ = key;
    }
    frame_diagnostics_ = prepared_.diagnostics;
    if (!prepared_.ok()) {
        frame_ = {};
        return;
    }
    // A glTF moment may bring its own camera (an animated camera node): the pose's, as the
    // first load's is for any other source.
    if (!state.camera_moved) state.camera = prepared_.scene.camera;
    apply_options(shown_spec(state), state.camera, prepared_.scene);
    // scene::render_scene's draw, into the frame kept from the last one: raster::render clears
    // it, and reusing it saves allocating and faulting in its pages every frame.
    raster::DrawOptions options;
    options.threads = spec.threads;
    // The window shows 8-bit pixels, and nothing else reads the frame's planes (the inspector
    // traces its pixel again; a saved PNG is these bytes): the tiles are rounded into the 8-bit
    // plane as they are stored, the bytes write_rgba8 made from the float colour, and neither the
    // float colour (16 bytes a pixel) nor the depth is kept.
    frame_.keep = raster::Planes{true, false, false};
    const raster::DrawStats stats = raster::render(prepared_.mesh(), prepared_.scene, options, frame_);
    frame_ms_ = ms_since(start);
    triangles_ = stats.triangles_in;
}

bool ViewSession::update(ViewState& state) {
    if (!state.dirty) return false;
    state.dirty = false;
    ++generation_;
    if (!loaded_key_ || !(*loaded_key_ == key_of(state))) load(state);
    if (!player_->ok()) {
        frame_diagnostics_ = player_->assets().diagnostics;
        frame_ = {};
        return true;
    }
    draw(state);
    return true;
}

std::optional<raster::PixelTrace> ViewSession::trace(PixelPin pixel) const {
    if (!has_frame() || !pixel_outside(pixel, frame_.width, frame_.height).empty()) return std::nullopt;
    return raster::trace_pixel(prepared_.mesh(), prepared_.scene, pixel.x, pixel.y);
}

std::vector<Message> ViewSession::messages() const {
    std::vector<Message> all;
    for (const core::Diagnostic& d : frame_diagnostics_) all.push_back({d.severity == core::Severity::error ? Message::Level::error : Message::Level::warning,
                       core::format_diagnostic(d)});
    all.insert(all.end(), notes_.begin(), notes_.end());
    return all;
}

void ViewSession::note(Message::Level level, std::string text) { notes_.push_back({level, std::move(text)}); }

std::string ViewSession::save(const ViewState& state, const std::filesystem::path& png) const {
    if (!has_frame()) return "there is no frame to save";
    std::filesystem::path json = png;
    json.replace_extension(".json");
    for (const auto& target : {png, json}) {
        if (std::string problem = core::check_output_target(target); !problem.empty()) return target.string() + ": " + problem;
    }
    scene::SceneSpec spec = shown_spec(state);
    spec.output = {};
    spec.output.path = png;
    if (std::string error = scene::write_framebuffer(png, frame_, spec.output); !error.empty()) return error;
    return core::write_file_atomically(json, scene_json_text(spec, png.parent_path()));
}

std::filesystem::path next_save_path(const std::string& base) {
    std::error_code ec;
    for (int n = 1;; ++n) {
        char suffix[32];
        std::snprintf(suffix, sizeof suffix, "-%04d", n);
        const std::filesystem::path png = base + suffix + ".png";
        const std::filesystem::path json = base + suffix + ".json";
        if (!std::filesystem::exists(png, ec) && !std::filesystem::exists(json, ec)) return png;
    }
}

}  // namespace mmm::view

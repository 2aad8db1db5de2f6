// The pixel inspector's logic (view_inspect.hpp).
#include "view_inspect.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "json_output.hpp"
#include "mmm/scene/spec.hpp"
#include "trace_json.hpp"

namespace mmm::view {

std::optional<PixelPin> pixel_at(const ImagePlace& place, float window_x, float window_y) {
    // The window point in renderer pixels, then in the picture: pixel (i, j) covers [i, i + 1).
    const double x = std::floor(static_cast<double>(window_x) * place.scale_x) - place.x;
    const double y = std::floor(static_cast<double>(window_y) * place.scale_y) - place.y;
    if (!(x >= 0.0 && y >= 0.0 && x < place.width && y < place.height)) return std::nullopt;
    return PixelPin{static_cast<int>(x), static_cast<int>(y)};
}

ScreenPoint screen_point(const ImagePlace& place, std::int64_t fixed_x, std::int64_t fixed_y) {
    // >> 8 rounds towards minus infinity (C++20 defines it for negative values): the pixel a
    // point left or above the picture (a clipped corner) lies in, too.
    return {place.x + static_cast<int>(fixed_x >> 8), place.y + static_cast<int>(fixed_y >> 8)};
}

std::optional<std::array<ScreenPoint, 3>> winner_outline(const raster::PixelTrace& trace, const ImagePlace& place) {
    if (trace.winner < 0) return std::nullopt;
    const raster::TraceCandidate& c = trace.candidates[static_cast<std::size_t>(trace.winner)];
    std::array<ScreenPoint, 3> corners;
    for (std::size_t i = 0; i < 3; ++i) {
        const raster::TraceRasterVertex& v = c.corners[std::min(i, static_cast<std::size_t>(c.corner_count - 1))];
        corners[i] = screen_point(place, v.fixed_x, v.fixed_y);
    }
    return corners;
}

std::string trace_json_text(const raster::PixelTrace& trace, const scene::Sources& sources) {
    return cli::dump_json(cli::trace_format::trace_json(trace, &sources)) + "\n";
}

namespace {

/// What find_sources' answer depends on: the triangle and corners asked for, and the files of
/// the frame (its keys, an MD2 frame pair, a glTF file).
std::string sources_key(const scene::SourceQuery& query, const scene::SceneSpec& spec) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "x" + std::string here.
    std::string key = query.triangle ? "t" : query.line ? "l" : query.point ? "p" : "-";
    const std::optional<std::uint32_t>& primitive = query.triangle ? query.triangle : query.line ? query.line : query.point;
    if (primitive) key += std::to_string(*primitive);
    for (const std::uint32_t v : query.vertices) key.append(1, ',').append(std::to_string(v));
    for (const std::filesystem::path& file : scene::choose_frame(spec).keys) key.append(1, '|').append(file.string());
    if (const auto* md2 = std::get_if<scene::Md2Keyframes>(&spec.source))
        key.append(1, '|').append(md2->animation).append(1, '#').append(std::to_string(md2->frame));
    return key;
}

}  // namespace

const scene::Sources& Inspector::sources(const scene::SceneSpec& spec) {
    const scene::SourceQuery query = trace_ ? cli::trace_format::winner_query(*trace_) : scene::SourceQuery{};
    const std::string key = sources_key(query, spec);
    if (key != sources_key_) {
        sources_key_ = key;
        sources_ = query.triangle || query.line || query.point ? scene::find_sources(spec, query) : scene::Sources{};
    }
    return sources_;
}

const raster::PixelTrace* Inspector::trace(const ViewState& state, const ViewSession& session) {
    if (!state.inspecting || !state.pinned) return nullptr;
    if (traced_pin_ != state.pinned || traced_generation_ != session.generation()) {
        traced_pin_ = state.pinned;
        traced_generation_ = session.generation();
        const auto start = std::chrono::steady_clock::now();
        trace_ = session.trace(*state.pinned);
        trace_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (trace_) ++traces_;
    }
    return trace_ ? &*trace_ : nullptr;
}

}  // namespace mmm::view

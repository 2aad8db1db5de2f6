#pragma once
// The built-in scenes: what each one draws, built on demand.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "mmm/morph/morph.hpp"
#include "mmm/raster/raster.hpp"

namespace mmm::selftest::detail {

/// A scene ready to draw: the vertex arrays (already morphed), one material per triangle, the
/// rest of the state.
struct BuiltScene {
    morph::Frame frame;
    std::vector<std::int32_t> triangle_material;
    raster::Scene scene;
};

struct SceneEntry {
    std::string_view name;
    std::string_view covers;
    BuiltScene (*build)(int threads);  ///< `threads` for the morph (the bits never depend on it)
};

[[nodiscard]] std::span<const SceneEntry> scene_entries();

}  // namespace mmm::selftest::detail

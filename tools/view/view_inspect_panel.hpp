#pragma once
// The inspector's part of the panel (Dear ImGui): one pixel trace (mmm/raster/trace.hpp) as
// collapsible sections, in the order docs/trace.md explains them. Only the window builds it.
#include "mmm/raster/trace.hpp"
#include "mmm/scene/sources.hpp"

namespace mmm::view {

/// Draws `trace` into the current ImGui window: the pixel and its 8-bit value, the candidates,
/// the visible triangle's corners (vertex, position, eye, clip, window, 24.8 fixed, lighting per
/// light), the corners as rasterized, the edges and weights, the texture units and the fragment.
void draw_trace(const raster::PixelTrace& trace, const scene::Sources& sources);

}  // namespace mmm::view

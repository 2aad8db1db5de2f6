#pragma once
// Edge functions of a set-up triangle (Pineda 1988; see rasterize.cpp), shared by the coverage
// pass and the shading pass, which must see the very same integers.
#include <cstdint>

#include "pipeline.hpp"

namespace mmm::raster::detail {

struct Edge {
    std::int64_t step_x;  ///< E(p + (1 px, 0)) - E(p)
    std::int64_t step_y;  ///< E(p + (0, 1 px)) - E(p)
    std::int64_t bias;    ///< 0 for a top or left edge, else -1
    std::int64_t at_start;
};

inline Edge make_edge(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t px, std::int64_t py)
{
    const std::int64_t dx = bx - ax;
    const std::int64_t dy = by - ay;
    Edge e;
    e.step_x = -dy * k_subpixel_one;
    e.step_y = dx * k_subpixel_one;
    const bool top_left = dy < 0 || (dy == 0 && dx > 0);
    e.bias = top_left ? 0 : -1;
    e.at_start = dx * (py - ay) - dy * (px - ax);
    return e;
}

inline std::int64_t doubled_area(const SetupTriangle& t)
{
    return (std::int64_t{t.x[1]} - t.x[0]) * (std::int64_t{t.y[2]} - t.y[0]) -
           (std::int64_t{t.y[1]} - t.y[0]) * (std::int64_t{t.x[2]} - t.x[0]);
}

}  // namespace mmm::raster::detail

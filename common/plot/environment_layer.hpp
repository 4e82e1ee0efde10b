#pragma once
// The static world under a plot's paths: the occupancy map's occupied cells as
// merged rectangles (dark grey, one <polygon class="map-cell"> each) and every obstacle as a
// filled polygon (one <polygon class="obstacle" data-blocks="..."> each): walls and
// buildings grey, no-fly zones red outlined and dashed over a pale red, ground-only ones
// (water, flower beds) green. Nothing is drawn for an empty environment.
#include <vector>

#include "common/plot/axes.hpp"
#include "common/plot/legend.hpp"
#include "common/plot/svg.hpp"
#include "common/scenario/environment.hpp"

namespace tcf::plot {

/// Grows `bounds` by every obstacle vertex and every occupied map cell.
void add_environment_bounds(Bounds& bounds, const Environment& environment);

/// Draws the map cells, then the obstacles (group class "environment"); call it before the
/// paths so they go over it.
void draw_environment(SvgDocument& svg, const Axes& axes, const Environment& environment);

/// One legend row per kind of obstacle present (and the map if any).
std::vector<LegendEntry> environment_legend(const Environment& environment);

}  // namespace tcf::plot

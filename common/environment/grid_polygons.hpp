#pragma once
// An occupancy grid as polygons, so one planner serves maps and polygon obstacles.
#include <vector>

#include "common/geometry/polygon.hpp"
#include "common/scenario/environment.hpp"

namespace tcf::environment {

/// The occupied (and unknown) cells as axis-aligned counter-clockwise rectangles in the
/// world frame: runs of cells along each row, a run merged with the one below it when both
/// span the same columns. The rectangles cover exactly the occupied cells and do not overlap.
std::vector<geometry::Polygon> grid_rectangles(const OccupancyGrid& grid);

}  // namespace tcf::environment

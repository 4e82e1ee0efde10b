#pragma once
// The free parts of a segment for one robot class: what a raster line or a
// patrol edge keeps when it crosses an obstacle. A point is blocked inside a polygon or
// closer than radius_m to it (exact, like ObstacleSet::free), and also inside the outline
// the planner's visibility graph goes around (inflate(), arcs circumscribed: at most
// r (1 / cos 22.5 deg - 1) = 0.08 r more at the corners): a rule from before the graph
// could link points there, kept so that the task paths stay as they were.
#include <utility>
#include <vector>

#include "common/environment/obstacle_set.hpp"

namespace tcf::environment {

/// Parameter intervals [t0, t1] of a + t (b - a), t in [0, 1], whose points are free, in
/// increasing order. An interval ending at a blocked part stops `margin_m` short of it, so
/// its end points are clearly free, off the planner's outline edges (a point on them has
/// ill-conditioned tangents to the visibility graph); the ends 0 and 1 are kept exact.
/// A zero-length segment is {[0, 1]} when a is free, else nothing.
std::vector<std::pair<double, double>> free_intervals(const ObstacleSet& obstacles,
                                                      const Eigen::Vector2d& a,
                                                      const Eigen::Vector2d& b,
                                                      double margin_m = 1e-3);

}  // namespace tcf::environment

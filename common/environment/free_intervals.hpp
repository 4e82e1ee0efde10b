#pragma once
// The free parts of a segment for one robot class (issue 20 §2): what a raster line or a
// patrol edge keeps when it crosses an obstacle. Exact against the disc-inflated polygons,
// like ObstacleSet::free: a point is blocked inside a polygon or closer than radius_m to it.
#include <utility>
#include <vector>

#include "common/environment/obstacle_set.hpp"

namespace tcf::environment {

/// Parameter intervals [t0, t1] of a + t (b - a), t in [0, 1], whose points are free, in
/// increasing order. An interval ending at a blocked part stops `margin_m` short of it (so
/// its end points pass ObstacleSet::free despite rounding); the ends 0 and 1 are kept exact.
/// A zero-length segment is {[0, 1]} when a is free, else nothing.
std::vector<std::pair<double, double>> free_intervals(const ObstacleSet& obstacles,
                                                      const Eigen::Vector2d& a,
                                                      const Eigen::Vector2d& b,
                                                      double margin_m = 1e-6);

}  // namespace tcf::environment

#pragma once
// Minkowski offset of a polygon by a disc, as a polygon: the outline a robot's centre must
// stay outside of (the obstacle inflated by the robot's radius).
#include <numbers>

#include "common/geometry/polygon.hpp"

namespace tcf::environment {

/// The counter-clockwise polygon's offset by radius_m. Convex corners get the arc around
/// the vertex, approximated from OUTSIDE (circumscribed: every outline point is at least
/// radius_m from the polygon, at most radius_m / cos(max_arc_step_rad / 2)), in steps of at
/// most max_arc_step_rad; concave corners the meeting point of the two offset edges. Exact
/// for convex polygons up to the arc approximation; a concave polygon whose features are
/// narrower than 2 radius_m may give a self-intersecting outline (the planner uses the
/// outline's convex vertices only and checks each against the obstacles, see ObstacleSet).
geometry::Polygon inflate(const geometry::Polygon& polygon, double radius_m,
                          double max_arc_step_rad = std::numbers::pi / 4);

}  // namespace tcf::environment

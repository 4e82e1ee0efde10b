#pragma once
// ORCA half-planes of static obstacles (van den Berg, Guy, Lin, Manocha 2011, Section 6 and
// the RVO2 library): the velocity obstacle of an edge for the time horizon tau_obst is the
// truncated cone from the agent to the edge inflated by the agent's radius; the half-plane
// is its tangent at the point nearest the current velocity. The obstacle takes no share of
// the avoidance, so the half-plane passes through that point, and it is kept hard.
#include <Eigen/Core>
#include <span>

#include "robot_agent/motion/linear_program.hpp"
#include "robot_agent/motion/obstacle_set.hpp"

namespace tcf::motion {

/// Writes the half-planes of the edges `near` (ObstacleSet::neighbors, nearest first) of an
/// agent at `position_m` with velocity `velocity_mps` and radius `radius_m` to `out` (room for
/// near.size()); returns how many. An edge whose velocity obstacle is already excluded by the
/// half-planes of nearer edges adds none. inv_horizon = 1 / tau_obst.
std::size_t obstacle_half_planes(const ObstacleSet& obstacles,
                                 std::span<const ObstacleSet::Neighbor> near,
                                 const Eigen::Vector2d& position_m,
                                 const Eigen::Vector2d& velocity_mps, double radius_m,
                                 double inv_horizon, HalfPlane* out);

}  // namespace tcf::motion

#pragma once
// AvoidancePlanner (Table 5.2 RVO_planner): the robot's collision-free velocity v_opt from its
// goal and the poses and velocities of the robots around it, through the motion library's
// CrowdPlanner (thesis RVO of Appendix A3, or ORCA). Robots far apart in height (a UAV
// above a UGV) cannot collide and are left out. The planner holds one agent per robot in
// view: one that leaves the neighbourhood frees its agent for the next one that comes, so
// the planner's size follows the neighbourhood, not the fleet. The obstacles that block the
// robot's class are ORCA's static constraints (RVO2's obstacle lines), given once.
#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "common/geometry/polygon.hpp"
#include "common/motion/task_path.hpp"
#include "common/scenario/scenario.hpp"
#include "robot_agent/agent/observation.hpp"
#include "robot_agent/motion/crowd_planner.hpp"

namespace tcf::agent {

/// How close, centre to centre in the plane, ORCA lets a robot come to a lost neighbour: a
/// lost robot stands where the sim knows it exactly (a UAV landed, a UGV stopped), so only
/// the two bodies must not meet; a neighbour's disc cannot shrink below a point, so never
/// less than the robot's own planning radius (AvoidancePlanner::planning_radius_m()).
double lost_reach_m(const Neighbour& lost, double own_body_radius_m, double own_planning_radius_m);

class AvoidancePlanner {
 public:
  /// `time_horizon_s` is ORCA's tau (how far ahead collisions are avoided), > 0.
  /// `obstacles`: counter-clockwise polygons the robot must keep out of (none: open world).
  AvoidancePlanner(RobotType type, const RobotTypeParams& params, motion::Planner planner,
                   double time_horizon_s, std::vector<geometry::Polygon> obstacles = {});

  /// v_opt for step k towards `target` (hold position when nullopt). `idle`: the robot has
  /// nothing to do (a_i), so it yields to working robots next to it (yield_velocity());
  /// a robot waiting for a prerequisite holds the pose its task starts from.
  Eigen::Vector2d compute(const Observation& observation,
                          const std::optional<motion::Waypoint>& target, bool idle = false);

  /// The planner's control input for the last v_opt (ground robots).
  motion::ControlInput control_input() const;

  /// The radius this robot keeps clear in its planner (CrowdPlanner::planning_radius()).
  double planning_radius_m() const { return planning_radius_m_; }

 private:
  int planner_id(const Neighbour& neighbour);
  /// The radius the planner gives neighbour `n`: its inflated radius, or for a lost one what
  /// makes the two radii lost_reach_m().
  double neighbour_radius_m(const Neighbour& n) const;
  /// Idle: the velocity that steps away from the nearest working robot within
  /// the two radii plus kYieldMarginM (zero when none), so that it reaches a waypoint next
  /// to this robot instead of circling it.
  Eigen::Vector2d yield_velocity(const Observation& observation) const;
  /// Parks and frees the agents of robots not in this step's view.
  void release_unseen(long long step);

  RobotType type_;
  RobotTypeParams params_;
  motion::Planner planner_kind_;
  double time_horizon_s_;
  double planning_radius_m_;  // this robot's, computed once (neighbour_radius_m() each step)
  std::vector<geometry::Polygon> obstacles_;     // added to the crowd when it is made
  std::unique_ptr<motion::CrowdPlanner> crowd_;  // made at the first step (needs dt)
  int self_ = -1;
  std::map<int, int> neighbour_ids_;  // robot id -> planner agent id, robots in view
  std::vector<long long> seen_step_;  // per planner agent id: step it was last in view
  std::vector<int> slot_robot_;       // per planner agent id: robot id, -1 when free
  std::vector<int> free_ids_;         // planner agent ids free for robots coming into view
};

}  // namespace tcf::agent

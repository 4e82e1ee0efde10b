#pragma once
// The global path of one travel leg: the corners of the environment planner's
// shortest path from where the robot set off to its goal, handed out one by one as the
// waypoint to drive to. A corner is passed once the robot is at it or already sees the next
// one (no stop at every corner); a robot pushed off the path (ORCA, another robot), that no
// longer sees its next corner, re-plans from where it stands. No DDS.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/environment/path_planner.hpp"
#include "common/motion/task_path.hpp"

namespace tcf::motion {

class GlobalRoute {
 public:
  /// Plans from `from_m` to `goal` on `planner` (kept by reference, must outlive the route).
  /// With no path (an end inside an obstacle) the route is the straight leg to the goal.
  GlobalRoute(const environment::PathPlanner& planner, const Eigen::Vector3d& from_m, Waypoint goal,
              double pass_tolerance_m = 0.1);

  /// Passes the corners reached or seen past from `position_m`, re-plans when the next one
  /// is out of sight; returns the waypoint to drive to now (a corner at the goal's height,
  /// without yaw, or the goal itself).
  const Waypoint& update(const Eigen::Vector3d& position_m);

  /// The waypoint to drive to now (as the last update() returned).
  const Waypoint& target() const { return corners_.empty() ? goal_ : corner_; }
  /// Corners still ahead (the goal not counted).
  const std::vector<Eigen::Vector2d>& corners() const { return corners_; }
  const Waypoint& goal() const { return goal_; }
  /// The path of the last plan (or re-plan): where the robot stood, the corners, the goal
  /// (planar). Unlike corners() it does not shrink as corners are passed, so it changes
  /// only when the robot re-plans (what the agent publishes for the dashboard).
  const std::vector<Eigen::Vector2d>& planned() const { return planned_; }
  bool found() const { return found_; }  ///< false: the last plan found no path
  int replans() const { return replans_; }

 private:
  void plan(const Eigen::Vector2d& from);
  /// The free point standing in for p (p itself, or its snap when within the inflation).
  Eigen::Vector2d free_stand_in(const Eigen::Vector2d& p) const;
  bool sees(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  void set_corner();
  /// planned_ from `from` through corners_ to the goal.
  void set_planned(const Eigen::Vector2d& from);

  const environment::PathPlanner* planner_;
  Waypoint goal_;
  Eigen::Vector2d goal_free_;  // the goal's free stand-in, for the sight tests
  double pass_tolerance_m_;
  std::vector<Eigen::Vector2d> corners_;  // ahead, the next one first
  std::vector<Eigen::Vector2d> planned_;  // see planned()
  Waypoint corner_;
  bool found_ = true;
  int replans_ = 0;
};

}  // namespace tcf::motion

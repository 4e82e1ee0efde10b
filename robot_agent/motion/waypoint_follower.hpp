#pragma once
// Follows a task's waypoints and reports when the task is done (Section 4.2).
#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "common/motion/kinematics.hpp"
#include "common/motion/task_path.hpp"

namespace tcf::motion {

/// When a waypoint counts as reached.
struct ArrivalTolerance {
  double position_m = 0.1;        ///< horizontal distance to the waypoint, > 0
  double height_m = 0.15;         ///< vertical distance (only if check_height), > 0
  double yaw_rad = 0.1;           ///< heading error, for waypoints that carry a yaw, > 0
  bool check_height = true;       ///< false for ground robots (z is ignored)
  double blocked_margin_m = 0.1;  ///< a waypoint covered by a standing robot counts as reached
                                  ///< within this gap of that robot, > 0
  /// No-progress watch (watch_progress()): this long without getting closer to the waypoint
  /// by progress_m is a no-progress event, s, > 0.
  double stall_s = 15.0;
  double progress_m = 0.01;  ///< least approach that counts as progress, m, > 0
  /// At a no-progress event the waypoint counts as reached when a standing robot is within
  /// its reach plus this of it (it is the obstacle) and the robot came this close to the
  /// waypoint or is this close to touching that robot, m, > 0.
  double stall_margin_m = 0.5;
};

/// A robot that holds its position (idle, waiting or lost) near the path. Should it cover a
/// waypoint, the robot could only circle it: the waypoint counts as reached once the robot
/// is next to it, as CrowdPlanner's blocked goal (crowd_planner.hpp).
struct StandingRobot {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double reach_m = 0.6;  ///< its radius plus ours: closer than this the two touch, m, > 0
};

/// Walks a TaskPath: update() advances past every waypoint the robot has reached; the task
/// is done once the last one is reached (with its yaw, for task B).
class WaypointFollower {
 public:
  WaypointFollower(TaskPath path, ArrivalTolerance tolerance);

  /// Advances with the robot's current state; returns done().
  bool update(const RobotState& state, std::span<const StandingRobot> standing = {});

  bool done() const { return done_; }
  /// The waypoint to drive to now (the last one once done).
  const Waypoint& target() const { return path_.waypoints[index_]; }
  std::size_t index() const { return index_; }
  const TaskPath& path() const { return path_; }

  /// Whether `state` is at waypoint `w` within the tolerances, or next to a standing robot
  /// that covers it.
  bool reached(const Waypoint& w, const RobotState& state,
               std::span<const StandingRobot> standing = {}) const;
  /// reached(target()), or target() accepted at a no-progress event.
  bool at_target(const RobotState& state, std::span<const StandingRobot> standing = {}) const;

  /// No-progress watch, once per step of dt_s that the robot drives to target(): after
  /// stall_s without getting closer, the robot can only circle or wait (ORCA keeps it off a
  /// standing robot next to the waypoint, or a deadlock): a no-progress event. When a
  /// standing robot is the obstacle (standing_obstacle()), target()
  /// counts as reached from then on (at_target(), update()). Returns whether an event happened.
  bool watch_progress(const RobotState& state, std::span<const StandingRobot> standing,
                      double dt_s);
  int no_progress_events() const { return no_progress_events_; }

 private:
  /// A standing robot is next to `w` (within its reach plus stall_margin_m), and the robot
  /// came within stall_margin_m of `w` or stands next to that robot (within the same).
  bool standing_obstacle(const Waypoint& w, const RobotState& state,
                         std::span<const StandingRobot> standing) const;

  TaskPath path_;
  ArrivalTolerance tolerance_;
  std::size_t index_ = 0;
  bool done_ = false;
  std::size_t watched_ = 0;  ///< waypoint index the watch below refers to
  double best_m_ = -1.0;     ///< closest approach to it so far, < 0: none yet
  double since_progress_s_ = 0.0;
  bool accepted_ = false;  ///< waypoint `watched_` accepted at a no-progress event
  int no_progress_events_ = 0;
};

}  // namespace tcf::motion

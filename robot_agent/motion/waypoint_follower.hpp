#pragma once
// Follows a task's waypoints and reports when the task is done (Section 4.2).
#include <cstddef>

#include "common/motion/kinematics.hpp"
#include "common/motion/task_path.hpp"

namespace tcf::motion {

/// When a waypoint counts as reached.
struct ArrivalTolerance {
  double position_m = 0.1;   ///< horizontal distance to the waypoint, > 0
  double height_m = 0.15;    ///< vertical distance (only if check_height), > 0
  double yaw_rad = 0.1;      ///< heading error, for waypoints that carry a yaw, > 0
  bool check_height = true;  ///< false for ground robots (z is ignored)
};

/// Walks a TaskPath: update() advances past every waypoint the robot has reached; the task
/// is done once the last one is reached (with its yaw, for task B).
class WaypointFollower {
 public:
  WaypointFollower(TaskPath path, ArrivalTolerance tolerance);

  /// Advances with the robot's current state; returns done().
  bool update(const RobotState& state);

  bool done() const { return done_; }
  /// The waypoint to drive to now (the last one once done).
  const Waypoint& target() const { return path_.waypoints[index_]; }
  std::size_t index() const { return index_; }
  const TaskPath& path() const { return path_; }

  /// Whether `state` is at waypoint `w` within the tolerances.
  bool reached(const Waypoint& w, const RobotState& state) const;

 private:
  TaskPath path_;
  ArrivalTolerance tolerance_;
  std::size_t index_ = 0;
  bool done_ = false;
};

}  // namespace tcf::motion

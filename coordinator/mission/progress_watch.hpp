#pragma once
// The coordinator's stall detector, pure (no DDS): a mission is stalled only when no robot
// makes progress against its plan for a window of simulated time. Progress is a task done,
// a robot's task or task phase changing (it set off, arrived, started, finished), or a
// robot travelling to its task getting closer to it than it ever was on this leg (by
// min_gain_m). A long leg (a task 100 km away) is progress all the way; a robot that
// circles, or performs one task for longer than the window, is not.
#include <map>

#include "coordinator/mission/mission_tracker.hpp"

namespace tcf::mission {

/// What one robot is doing, as the coordinator sees it.
struct RobotProgress {
  int task_id = -1;  ///< the task it executes or waits for, -1 when none
  TaskPhase phase = TaskPhase::kUnassigned;
  double distance_m = 0.0;  ///< planar distance to that task's location
};

class ProgressWatch {
 public:
  explicit ProgressWatch(double window_s, double min_gain_m = 0.1)
      : window_s_(window_s), min_gain_m_(min_gain_m) {}

  /// Robot `robot_id` at simulated time `time_s` (non-decreasing across calls).
  void observe(int robot_id, const RobotProgress& now, double time_s);
  /// The mission's done-task count at `time_s`; a new count is progress.
  void observe_done(int done_count, double time_s);
  /// True when nothing progressed in the `window_s` before `time_s`.
  bool stalled(double time_s) const { return time_s - last_progress_s_ >= window_s_; }
  double last_progress_s() const { return last_progress_s_; }
  double window_s() const { return window_s_; }

 private:
  struct Seen {
    int task_id = -1;
    TaskPhase phase = TaskPhase::kUnassigned;
    double best_distance_m = 0.0;  // closest to the task on this leg
  };
  std::map<int, Seen> seen_;
  int done_ = -1;
  double window_s_;
  double min_gain_m_;
  double last_progress_s_ = 0.0;
};

}  // namespace tcf::mission

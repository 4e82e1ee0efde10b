#include "coordinator/mission/progress_watch.hpp"

namespace tcf::mission {

void ProgressWatch::observe(int robot_id, const RobotProgress& now, double time_s) {
  const auto [it, first] = seen_.try_emplace(robot_id);
  Seen& seen = it->second;
  if (first || seen.task_id != now.task_id || seen.phase != now.phase) {
    seen = {now.task_id, now.phase, now.distance_m};
    last_progress_s_ = time_s;
    return;
  }
  // Only a leg towards a task has a distance that must shrink; while a robot performs a
  // task (a patrol, a coverage pattern) its distance to the task's centre goes up and down.
  if (now.phase == TaskPhase::kTravelling && now.distance_m < seen.best_distance_m - min_gain_m_) {
    seen.best_distance_m = now.distance_m;
    last_progress_s_ = time_s;
  }
}

void ProgressWatch::observe_done(int done_count, double time_s) {
  if (done_count != done_) {
    done_ = done_count;
    last_progress_s_ = time_s;
  }
}

}  // namespace tcf::mission

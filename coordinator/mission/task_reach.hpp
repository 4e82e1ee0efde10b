#pragma once
// Whether a requested task can be done at all within the mission's limits, judged when the
// request is made (OnlineMission::check_and_queue), so that a task no robot can ever do is
// rejected with the reason instead of accepted and left open. A task is refused when, for
// every live robot that may take it (suitable type, only_robots):
//  - environment: it cannot reach the task's place or a waypoint of its path (inside an
//    obstacle, enclosed, off the map: common/environment TaskReachability);
//  - range (capacity constraint, eq. 3.14): its usage so far, plus the path from where it
//    stood to the task, the task's own cost and (return_to_start) the way back exceed its
//    capacity u_i,max;
//  - time (`mission: time_limit_s`): even straight there at top speed, doing the task at
//    top speed, it would finish after the limit.
// Each is a lower bound of what any plan needs (paths obey the triangle inequality and a
// robot's usage grows by at least the distance it moves), so a refused task is one every
// later re-plan would leave unallocatable; one that passes may still be, when the robots'
// other tasks leave no room (the reply says "accepted but unallocatable"). The robots are
// taken where they stood at the last hold (positions, usage, time), or at their starts.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/environment/environment_validate.hpp"
#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/problem.hpp"
#include "coordinator/mission/mission_views.hpp"

namespace tcf::mission {

class TaskReach {
 public:
  /// Both must outlive it (OnlineMission's own members).
  TaskReach(const Scenario& mission, const alloc::ProblemOptions& problem);

  /// The reason ("task: ..." or "task.location: ...") when none of `robots` can do `task`,
  /// else nothing. `at_hold`: the robots at the last hold (empty: at their starts, time 0).
  std::optional<std::string> refusal(const Task& task, const std::vector<const Robot*>& robots,
                                     const std::map<int, RobotTruthView>& at_hold,
                                     double hold_time_s) const;

 private:
  double leg_m(const Robot& robot, const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  std::optional<std::string> range_refusal(const Task& task,
                                           const std::vector<const Robot*>& robots,
                                           const std::map<int, RobotTruthView>& at_hold) const;
  std::optional<std::string> time_refusal(const Task& task, const std::vector<const Robot*>& robots,
                                          const std::map<int, RobotTruthView>& at_hold,
                                          double hold_time_s) const;

  const Scenario& mission_;
  const alloc::ProblemOptions& problem_;
  environment::TaskWaypoints waypoints_;  // the agents' task paths (B point, raster, patrol)
  std::unique_ptr<environment::TaskReachability> environment_;  // null: no obstacles, no map
};

}  // namespace tcf::mission

#pragma once
// The environment checks of a scenario that need the planner: the reader
// already refused bad polygons and maps; these refuse a robot whose body starts in an
// obstacle that blocks it, and a task whose location or path no suitable robot can reach.
// Call after load_scenario wherever a scenario enters a process (tcf validate does).
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"

namespace tcf::environment {

/// The points a robot visits to do a task, the first one the goal of its travel (3-D: an
/// aerial robot's z is its flight height there). tcf validate passes the motion library's
/// task paths (motion::plan_task_path: raster, patrol, the B observation point).
using TaskWaypoints = std::function<std::vector<Eigen::Vector3d>(const Task&, const Robot&)>;

/// Default waypoints: the task's location alone, at location.z, or for an aerial robot
/// its cruise_height_m when location.z is 0.
std::vector<Eigen::Vector3d> location_only(const Scenario& scenario, const Task& task,
                                           const Robot& robot);

class PlannerCache;  // environment_validate.cpp

/// Whether some robot can do a task in the scenario's environment, with the planners it
/// built for the question kept for the next (a run-time request is asked about the same
/// world). `scenario` must outlive it.
class TaskReachability {
 public:
  explicit TaskReachability(const Scenario& scenario);
  ~TaskReachability();

  /// Why none of `robots` (those that may take the task) can do it along its waypoints from
  /// its start, as "key: reason" (`key` names the task: "tasks[3]"; the location or the
  /// waypoint inside an obstacle is named after it), or nothing when one can or `robots` is
  /// empty. A robot reaches from where it stands whatever it reaches from its start (it
  /// moves only through free space), so the start stands for its current place.
  std::optional<std::string> refusal(const Task& task, const std::string& key,
                                     const std::vector<const Robot*>& robots,
                                     const TaskWaypoints& waypoints) const;

 private:
  const Scenario& scenario_;
  std::unique_ptr<PlannerCache> planners_;
};

/// Throws InputError "file:line: key: reason" (the source lines of Scenario::robot_lines,
/// task_lines) on the first of:
///  - robots[i].start: the body (body_radius_m) overlaps an obstacle that blocks it;
///  - tasks[j].location: inside an obstacle, or out of reach from the start, for every robot
///    that may take the task (suitable type, only_robots), at its class's cruise height:
///    the allocation prices and approaches every task there (eq. 3.9's legs), so a raster
///    or patrol whose centre is blocked is refused even if part of its area is free;
///  - tasks[j]: waypoint k (tasks[j]: observation point for B): a point of the task's path
///    inside an obstacle for every such robot (a raster area wholly blocked, a patrol square
///    with no free corner: task_path_environment.hpp keeps their free-world corners);
///  - tasks[j]: no such robot has a path from its start to the first waypoint and between
///    consecutive ones.
/// Does nothing for an empty environment.
void validate_environment(const Scenario& scenario, const TaskWaypoints& waypoints = {});

}  // namespace tcf::environment

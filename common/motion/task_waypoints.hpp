#pragma once
// The points of a task's path (task_path.hpp) as validate_environment takes them
// (common/environment/environment_validate.hpp): the B observation point, the raster and
// patrol corners, a go-to-goal's goal at its flight height.
#include <functional>
#include <vector>

#include "common/motion/task_path.hpp"

namespace tcf::motion {

inline std::function<std::vector<Eigen::Vector3d>(const Task&, const Robot&)> task_waypoints(
    const Scenario& scenario) {
  return [&scenario](const Task& task, const Robot& robot) {
    std::vector<Eigen::Vector3d> points;
    const TaskPath path =
        plan_task_path(task, robot.type, scenario.params(robot.type), robot.start);
    for (const Waypoint& waypoint : path.waypoints) points.push_back(waypoint.position_m);
    return points;
  };
}

}  // namespace tcf::motion

#pragma once
// The points of a task's path (task_path_environment.hpp) as validate_environment takes them
// (common/environment/environment_validate.hpp): the B observation point, the raster and
// patrol corners, a go-to-goal's goal at its flight height. In a world with obstacles the
// raster and patrol paths are the ones the agents fly, around the obstacles of the robot's
// class (at its cruise height, as the agent and the coordinator plan): a task whose area is
// partly blocked passes when its free part is reachable; one whose whole area is blocked
// keeps its free-world corners, which validation refuses.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "common/motion/task_path_environment.hpp"

namespace tcf::motion {

inline std::function<std::vector<Eigen::Vector3d>(const Task&, const Robot&)> task_waypoints(
    const Scenario& scenario) {
  using Planners = std::array<std::shared_ptr<const environment::PathPlanner>, kRobotTypeCount>;
  auto planners = std::make_shared<Planners>();  // built on first use, one per robot type
  return [&scenario, planners](const Task& task, const Robot& robot) {
    std::shared_ptr<const environment::PathPlanner>& planner =
        (*planners)[static_cast<int>(robot.type)];
    if (!planner && !scenario.environment.empty()) {
      planner = std::make_shared<const environment::PathPlanner>(
          scenario.environment, environment::robot_class(scenario, robot.type));
    }
    std::vector<Eigen::Vector3d> points;
    const TaskPath path =
        plan_task_path(task, robot.type, scenario.params(robot.type), robot.start, planner.get());
    for (const Waypoint& waypoint : path.waypoints) points.push_back(waypoint.position_m);
    return points;
  };
}

}  // namespace tcf::motion

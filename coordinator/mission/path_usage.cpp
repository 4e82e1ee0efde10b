#include "coordinator/mission/path_usage.hpp"

#include <algorithm>

#include "common/motion/task_path.hpp"

namespace tcf::mission {

double path_usage(const Scenario& scenario, int robot_id, const std::vector<int>& task_ids,
                  const alloc::LegModel* legs) {
  const Robot& robot = scenario.robots[static_cast<std::size_t>(scenario.robot_index(robot_id))];
  const RobotTypeParams& params = scenario.params(robot.type);
  Eigen::Vector3d position = robot.start;
  double usage = 0.0;
  const auto leg_m = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    return legs != nullptr ? legs->travel_m(scenario, robot.type, from, to)
                           : (to.head<2>() - from.head<2>()).norm();
  };
  for (const int id : task_ids) {
    const Task& task = scenario.tasks[static_cast<std::size_t>(scenario.task_index(id))];
    const motion::TaskPath path = motion::plan_task_path(task, robot.type, params, position);
    usage += leg_m(position, path.waypoints.front().position_m);
    double length = 0.0;
    for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
      length +=
          (path.waypoints[i].position_m.head<2>() - path.waypoints[i - 1].position_m.head<2>())
              .norm();
    }
    usage += length + std::max(0.0, task.cost - length);
    position = path.waypoints.back().position_m;
  }
  if (scenario.return_to_start && !task_ids.empty()) {
    usage += leg_m(position, robot.start);
  }
  return usage;
}

}  // namespace tcf::mission

#include "coordinator/mission/path_usage.hpp"

#include <algorithm>

#include "common/motion/task_path_environment.hpp"

namespace tcf::mission {
namespace {

double planar_length_m(const motion::TaskPath& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    length += (path.waypoints[i].position_m.head<2>() - path.waypoints[i - 1].position_m.head<2>())
                  .norm();
  }
  return length;
}

}  // namespace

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
  const environment::PathPlanner* planner =
      legs != nullptr ? legs->task_planner(robot.type) : nullptr;
  for (const int id : task_ids) {
    const Task& task = scenario.tasks[static_cast<std::size_t>(scenario.task_index(id))];
    const motion::TaskPath free_world = motion::plan_task_path(task, robot.type, params, position);
    // The path the agent flies: around the class's obstacles (task_path_environment.hpp);
    // task.cost beyond the free-world length is counted as before.
    const motion::TaskPath path =
        planner != nullptr ? motion::around_obstacles(free_world, *planner) : free_world;
    usage += leg_m(position, path.waypoints.front().position_m);
    usage += planar_length_m(path) + std::max(0.0, task.cost - planar_length_m(free_world));
    position = path.waypoints.back().position_m;
  }
  if (scenario.return_to_start && !task_ids.empty()) {
    usage += leg_m(position, robot.start);
  }
  return usage;
}

}  // namespace tcf::mission

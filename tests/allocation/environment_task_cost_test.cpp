// The allocation's c_j in a world with obstacles: a raster or patrol whose path
// crosses an obstacle is priced along the path around it, the one the agent flies; a task
// whose path nothing blocks keeps its Task::cost.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/environment/robot_class.hpp"
#include "common/motion/task_path_environment.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/environment_legs.hpp"
#include "coordinator/allocation/problem.hpp"

namespace tcf::alloc {
namespace {

Scenario shipped(const std::string& name) {
  return load_scenario(std::filesystem::path(TCF_SOURCE_DIR) / "configs/scenarios" /
                       (name + ".yaml"));
}

TEST(EnvironmentTaskCost, blocked_patrol_and_raster_are_priced_around_the_obstacles) {
  const Scenario s = shipped("campus-detours");
  const AllocationProblem problem(s, {});
  const environment::PathPlanner ugv(s.environment, environment::robot_class(s, RobotType::kBeta));
  const environment::PathPlanner uav(s.environment, environment::robot_class(s, RobotType::kAlpha));
  const Task& patrol = s.tasks[0];
  const Task& raster = s.tasks[1];
  ASSERT_EQ(patrol.cost, 16.0);  // 4 L
  ASSERT_EQ(raster.cost, 24.0);  // L^2 / w_s + L
  const double patrol_m = motion::plan_task_path(patrol, RobotType::kBeta,
                                                 s.params(RobotType::kBeta), patrol.location, &ugv)
                              .length_m();
  // The bed cuts 3 m + 2 x 0.3 of the top edge; going around it below is longer.
  EXPECT_GT(patrol_m, 16.0);
  EXPECT_DOUBLE_EQ(problem.task_cost(0), patrol_m);
  // Only alpha (suitable for C) is in the fleet: its class prices the raster.
  const auto raster_path = motion::plan_task_path(
      raster, RobotType::kAlpha, s.params(RobotType::kAlpha), raster.location, &uav);
  const auto free_path = motion::plan_task_path(raster, RobotType::kAlpha,
                                                s.params(RobotType::kAlpha), raster.location);
  EXPECT_FALSE(motion::same_points(raster_path, free_path));
  EXPECT_DOUBLE_EQ(problem.task_cost(1),
                   raster_path.length_m() + std::max(0.0, raster.cost - free_path.length_m()));
  RecordProperty("patrol_m", std::to_string(patrol_m));
  RecordProperty("raster_m", std::to_string(raster_path.length_m()));
  RecordProperty("raster_waypoints", std::to_string(raster_path.waypoints.size()));
  std::string points;
  for (const auto& w : raster_path.waypoints) {
    points += "(" + std::to_string(w.position_m.x()) + "," + std::to_string(w.position_m.y()) + ")";
  }
  RecordProperty("raster_path", points);
  EXPECT_EQ(problem.task_cost(2), 0.0);
  EXPECT_EQ(problem.task_cost(3), 0.0);
}

TEST(EnvironmentTaskCost, tasks_whose_paths_are_free_keep_their_cost) {
  const Scenario s = shipped("campus");
  const AllocationProblem problem(s, {});
  for (int j = 0; j < problem.task_count(); ++j) {
    EXPECT_EQ(problem.task_cost(j), s.tasks[static_cast<std::size_t>(j)].cost) << s.tasks[j].id;
  }
}

}  // namespace
}  // namespace tcf::alloc

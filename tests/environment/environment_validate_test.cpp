// validate_environment on the shipped environment scenarios: they pass, their task places
// keep 1.5 m from every obstacle that stops a robot that may take the task, and every
// robot's body starts clear; an empty environment is never refused.
#include "common/environment/environment_validate.hpp"

#include <gtest/gtest.h>

#include "common/environment/obstacle_set.hpp"
#include "common/motion/task_waypoints.hpp"
#include "common/scenario/scenario_io.hpp"

namespace tcf::environment {
namespace {

Scenario shipped(const std::string& name) {
  return load_scenario(std::filesystem::path(TCF_SOURCE_DIR) / "configs/scenarios" /
                       (name + ".yaml"));
}

class ShippedEnvironment : public testing::TestWithParam<std::string> {};

TEST_P(ShippedEnvironment, passes_and_keeps_task_places_clear) {
  const Scenario s = shipped(GetParam());
  ASSERT_FALSE(s.environment.empty());
  EXPECT_NO_THROW(validate_environment(s, motion::task_waypoints(s)));
  const auto waypoints = motion::task_waypoints(s);
  int checked = 0;
  for (const Task& task : s.tasks) {
    for (const Robot& robot : s.robots) {
      if (s.suitability_of(robot.type, task.type) < s.min_suitability) continue;
      for (const Eigen::Vector3d& p : waypoints(task, robot)) {
        const ObstacleSet obstacles(s.environment, robot_class(s, robot.type, p.z()));
        EXPECT_GE(obstacles.clearance_m(p.head<2>()), 1.5)
            << "task " << task.id << " robot " << robot.id << " at " << p.transpose();
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedEnvironment,
                         testing::Values("warehouse-shelves", "campus"));

TEST(ValidateEnvironment, the_campus_heights_decide_who_is_blocked) {
  const Scenario s = shipped("campus");
  const RobotClass uav = robot_class(s, RobotType::kAlpha);  // cruise 2 m, radius 0.7 m
  const RobotClass ugv = robot_class(s, RobotType::kBeta);
  const auto& shed = s.environment.obstacles[4];  // 1 m high: 2 >= 1 + 0.7, flown over
  const auto& plaza = s.environment.obstacles[5];
  const auto& bed = s.environment.obstacles[6];
  EXPECT_FALSE(blocks(shed, uav));
  EXPECT_TRUE(blocks(shed, ugv));
  EXPECT_TRUE(blocks(plaza, uav));
  EXPECT_FALSE(blocks(plaza, ugv));
  EXPECT_FALSE(blocks(bed, uav));
  EXPECT_TRUE(blocks(bed, ugv));
  EXPECT_TRUE(blocks(s.environment.obstacles[1], uav));  // the 8 m hall
  EXPECT_FALSE(blocks(s.environment.obstacles[1], robot_class(s, RobotType::kAlpha, 9.0)));
}

TEST(ValidateEnvironment, an_open_plane_scenario_is_never_refused) {
  const Scenario s = shipped("16T-3R");
  ASSERT_TRUE(s.environment.empty());
  EXPECT_NO_THROW(validate_environment(s));
}

}  // namespace
}  // namespace tcf::environment

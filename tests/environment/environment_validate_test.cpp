// validate_environment on the shipped environment scenarios: they pass, their task places
// keep 1.5 m from every obstacle that stops a robot that may take the task, and every
// robot's body starts clear; an empty environment is never refused.
#include "common/environment/environment_validate.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "common/core/error.hpp"
#include "common/environment/free_intervals.hpp"
#include "common/environment/obstacle_set.hpp"
#include "common/environment/path_planner.hpp"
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

// The free-world corners of a path, as validation saw them before paths went around
// obstacles.
std::vector<Eigen::Vector3d> free_world_corners(const Scenario& s, const Task& task,
                                                const Robot& robot) {
  std::vector<Eigen::Vector3d> points;
  for (const auto& w :
       motion::plan_task_path(task, robot.type, s.params(robot.type), robot.start).waypoints) {
    points.push_back(w.position_m);
  }
  return points;
}

TEST(ValidateEnvironment, a_patrol_with_a_corner_in_a_wall_is_accepted_along_its_free_part) {
  // The square (4, 0)-(6, 2) has its corner (6, 2) inside the wall: the path skips it.
  const std::string path = testing::TempDir() + "/patrol_corner_in_wall.yaml";
  std::ofstream(path) << "name: patrol-corner-in-wall\n"
                         "robots: [{id: 0, type: beta, start: [0, 0]}]\n"
                         "tasks:\n"
                         "  - {id: 0, type: D, location: [5, 1], side_m: 2}\n"
                         "obstacles:\n"
                         "  - {vertices: [[5.5, 1.5], [7, 1.5], [7, 3], [5.5, 3]]}\n";
  const Scenario s = load_scenario(path);
  EXPECT_NO_THROW(validate_environment(s, motion::task_waypoints(s)));
  const PathPlanner planner(s.environment, robot_class(s, RobotType::kBeta));
  for (const Eigen::Vector3d& p : motion::task_waypoints(s)(s.tasks[0], s.robots[0])) {
    EXPECT_TRUE(planner.obstacles().free(p.head<2>())) << p.transpose();
  }
  try {
    validate_environment(
        s, [&s](const Task& t, const Robot& r) { return free_world_corners(s, t, r); });
    ADD_FAILURE() << "the free-world corners were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tasks[0]: waypoint 2: inside obstacles[0]"),
              std::string::npos)
        << e.what();
  }
}

TEST(ValidateEnvironment, the_campus_detours_pass_with_every_path_point_free) {
  const Scenario s = shipped("campus-detours");
  EXPECT_NO_THROW(validate_environment(s, motion::task_waypoints(s)));
  const auto waypoints = motion::task_waypoints(s);
  for (const Robot& robot : s.robots) {
    const PathPlanner planner(s.environment, robot_class(s, robot.type));
    for (const Task& task : s.tasks) {
      if (s.suitability_of(robot.type, task.type) < s.min_suitability) continue;
      const auto points = waypoints(task, robot);
      const auto corners = free_world_corners(s, task, robot);
      if (task.type == TaskType::kC || task.type == TaskType::kD) {
        EXPECT_FALSE(points == corners) << task.id << ": the path goes around";
      } else {
        EXPECT_TRUE(points == corners) << task.id;
      }
      for (const Eigen::Vector3d& p : points) {
        EXPECT_TRUE(planner.obstacles().free(p.head<2>())) << task.id << ": " << p.transpose();
      }
    }
  }
}

Scenario bad_case(const std::string& file) {
  return load_scenario(std::filesystem::path(TCF_SOURCE_DIR) / "tests/data/bad" / file);
}

TEST(ValidateEnvironment, a_raster_whose_centre_is_blocked_is_refused_though_its_path_is_free) {
  // Every point of the raster round the tower is free: only the location, where the
  // allocation prices and approaches the task, is out of reach.
  const Scenario s = bad_case("raster_centre_inside.yaml");
  const PathPlanner planner(s.environment, robot_class(s, RobotType::kAlpha));
  const auto points = motion::task_waypoints(s)(s.tasks[0], s.robots[0]);
  EXPECT_GT(points.size(), 10u);
  for (const Eigen::Vector3d& p : points) EXPECT_TRUE(planner.obstacles().free(p.head<2>()));
  EXPECT_EQ(planner.path_length_m(s.robots[0].start.head<2>(), s.tasks[0].location.head<2>()),
            INFINITY);
  EXPECT_THROW(validate_environment(s, motion::task_waypoints(s)), InputError);
}

TEST(ValidateEnvironment, a_patrol_with_every_corner_blocked_keeps_its_free_world_corners) {
  // Its edges have free middles (what the path would patrol without the rule), its corners
  // none: the path stays the free-world square, whose first corner validation refuses.
  const Scenario s = bad_case("patrol_corners_blocked.yaml");
  const PathPlanner planner(s.environment, robot_class(s, RobotType::kBeta));
  const auto points = motion::task_waypoints(s)(s.tasks[0], s.robots[0]);
  EXPECT_EQ(points, free_world_corners(s, s.tasks[0], s.robots[0]));
  ASSERT_EQ(points.size(), 5u);
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    EXPECT_FALSE(planner.snap(points[k].head<2>())) << k;
    EXPECT_EQ(
        free_intervals(planner.obstacles(), points[k].head<2>(), points[k + 1].head<2>()).size(),
        1u)
        << "edge " << k;
  }
}

}  // namespace
}  // namespace tcf::environment

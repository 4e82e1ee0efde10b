// The sim's obstacle clearance monitor: body to blocking obstacle, per robot
// class and, for UAVs, at the altitude they actually fly.
#include "sim/world/obstacle_clearance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/world.hpp"
#include "tests/fleet/uniform_robot_types.hpp"

namespace tcf::sim {
namespace {

// A 1 m x 2 m box with its near face at x = 2.
Obstacle box(Blocks blocks, std::optional<double> height_m) {
  Obstacle o;
  o.vertices = {{2.0, -1.0}, {3.0, -1.0}, {3.0, 1.0}, {2.0, 1.0}};
  o.blocks = blocks;
  o.height_m = height_m;
  return o;
}

Scenario one_robot(RobotType type, const Eigen::Vector3d& start) {
  Scenario s;
  s.name = "one";
  Robot r;
  r.id = 7;
  r.type = type;
  r.start = start;
  s.robots = {r};
  test::use_uniform_robot_types(s);
  return s;
}

TEST(ObstacleClearance, EmptyWorldRecordsNothing) {
  World world(one_robot(RobotType::kBeta, Eigen::Vector3d::Zero()), 0.1);
  world.advance(std::vector<motion::ControlInput>(1));
  const ObstacleClearanceRecord& r = world.obstacle_clearance().record();
  EXPECT_TRUE(std::isinf(r.clearance_m));
  EXPECT_EQ(r.robot, -1);
  EXPECT_EQ(r.step, -1);
}

TEST(ObstacleClearance, GroundRobotApproachingAWall) {
  Scenario s = one_robot(RobotType::kBeta, Eigen::Vector3d::Zero());
  s.environment.obstacles = {box(Blocks::kAll, std::nullopt)};
  World world(s, 1.0);
  EXPECT_NEAR(world.obstacle_clearance().record().clearance_m, 2.0 - 0.16, 1e-12);
  std::vector<motion::ControlInput> inputs(1);
  inputs[0].forward_mps = 0.2;  // faces +x
  for (int k = 0; k < 5; ++k) world.advance(inputs);
  const ObstacleClearanceRecord& r = world.obstacle_clearance().record();
  EXPECT_NEAR(r.clearance_m, 2.0 - 1.0 - 0.16, 1e-12);  // 5 steps of 0.2 m
  EXPECT_EQ(r.robot, 7);
  EXPECT_EQ(r.step, 5);
}

TEST(ObstacleClearance, OverlapIsNegative) {
  // Centre 0.1 m outside the wall: the 0.16 m body overlaps it by 0.06 m.
  Scenario s = one_robot(RobotType::kTau, Eigen::Vector3d(1.9, 0.0, 0.0));
  s.environment.obstacles = {box(Blocks::kGround, 0.1)};
  World world(s, 0.1);
  EXPECT_NEAR(world.obstacle_clearance().record().clearance_m, -0.06, 1e-12);
}

TEST(ObstacleClearance, NoFlyZoneDoesNotStopAGroundRobotNorAFlowerBedAUav) {
  Scenario ground = one_robot(RobotType::kBeta, Eigen::Vector3d(2.5, 0.0, 0.0));
  ground.environment.obstacles = {box(Blocks::kAerial, std::nullopt)};
  EXPECT_TRUE(std::isinf(World(ground, 0.1).obstacle_clearance().record().clearance_m));
  Scenario aerial = one_robot(RobotType::kRho, Eigen::Vector3d(2.5, 0.0, 1.0));
  aerial.environment.obstacles = {box(Blocks::kGround, std::nullopt)};
  EXPECT_TRUE(std::isinf(World(aerial, 0.1).obstacle_clearance().record().clearance_m));
  aerial.environment.obstacles = {box(Blocks::kAerial, std::nullopt)};
  // Inside the zone, 0.5 m from its nearest edge (x = 2 and x = 3).
  EXPECT_NEAR(World(aerial, 0.1).obstacle_clearance().record().clearance_m, -0.5 - 0.16, 1e-12);
}

TEST(ObstacleClearance, UavCountsABuildingOnlyBelowItsHeightPlusRadius) {
  // A 5 m building; the UAV's radius 0.3 m is its vertical clearance: blocked below 5.3 m.
  Scenario s = one_robot(RobotType::kRho, Eigen::Vector3d(2.5, 0.0, 5.5));
  s.environment.obstacles = {box(Blocks::kAll, 5.0), box(Blocks::kAll, 20.0)};
  s.environment.obstacles[1].vertices = {{10.0, 0.0}, {11.0, 0.0}, {11.0, 1.0}, {10.0, 1.0}};
  s.robot_types[static_cast<int>(RobotType::kRho)].max_speed_mps = 1.0;
  World world(s, 1.0);
  // Above the low roof, only the 20 m tower counts: 7.5 m away in x.
  EXPECT_NEAR(world.obstacle_clearance().record().clearance_m, 7.5 - 0.16, 1e-12);
  std::vector<motion::ControlInput> inputs(1);
  inputs[0].vertical_mps = -0.15;  // 5.35 m: still above 5.3
  world.advance(inputs);
  EXPECT_NEAR(world.bodies()[0].state.position_m.z(), 5.35, 1e-12);
  EXPECT_NEAR(world.obstacle_clearance().record().clearance_m, 7.5 - 0.16, 1e-12);
  world.advance(inputs);  // 5.2 m: inside the building's column, 0.5 m from its walls
  const ObstacleClearanceRecord& r = world.obstacle_clearance().record();
  EXPECT_NEAR(r.clearance_m, -0.5 - 0.16, 1e-9);
  EXPECT_EQ(r.step, 2);
}

}  // namespace
}  // namespace tcf::sim

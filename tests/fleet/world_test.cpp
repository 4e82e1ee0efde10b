// The sim's world: kinematic integration in two phases, lost robots held still, the
// separation monitor.
#include "sim/world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/fleet/uniform_robot_types.hpp"

namespace tcf::sim {
namespace {

Scenario two_ground_robots(double gap_m) {
  Scenario s;
  s.name = "two";
  Robot a;
  a.id = 0;
  a.type = RobotType::kBeta;
  Robot b;
  b.id = 5;
  b.type = RobotType::kTau;
  b.start = Eigen::Vector3d(gap_m, 0.0, 0.0);
  b.start_yaw_rad = M_PI;
  s.robots = {a, b};
  test::use_uniform_robot_types(s);
  return s;
}

TEST(World, DifferentialDriveMovesForwardAndCountsPlanarDistance) {
  World world(two_ground_robots(10.0), 0.1);
  std::vector<motion::ControlInput> inputs(2);
  inputs[0].forward_mps = 0.2;  // r0 faces +x
  for (int k = 0; k < 10; ++k) world.advance(inputs);
  EXPECT_EQ(world.step(), 10);
  EXPECT_NEAR(world.time_s(), 1.0, 1e-12);
  EXPECT_NEAR(world.bodies()[0].state.position_m.x(), 0.2, 1e-12);  // 10 * 0.2 * 0.1
  EXPECT_NEAR(world.bodies()[0].travelled_m, 0.2, 1e-12);
  EXPECT_NEAR(world.bodies()[1].state.position_m.x(), 10.0, 1e-12);  // no input
}

TEST(World, InputsAreClampedToTheRobotsLimits) {
  World world(two_ground_robots(10.0), 0.5);
  std::vector<motion::ControlInput> inputs(2);
  inputs[0].forward_mps = 5.0;  // V_max is 0.26
  world.advance(inputs);
  EXPECT_NEAR(world.bodies()[0].state.position_m.x(), 0.13, 1e-12);
}

TEST(World, LostRobotIsHeldStill) {
  World world(two_ground_robots(10.0), 0.1);
  world.set_lost(world.index_of(5));
  std::vector<motion::ControlInput> inputs(2);
  inputs[1].forward_mps = 0.2;
  world.advance(inputs);
  EXPECT_TRUE(world.bodies()[1].lost);
  EXPECT_EQ(world.bodies()[1].state.position_m, Eigen::Vector3d(10.0, 0.0, 0.0));
  EXPECT_EQ(world.index_of(42), -1);
}

TEST(World, SeparationRecordsClosestApproach) {
  // Head-on at 0.2 m/s each, from 2 m apart: after 5 steps of 0.1 s they are 1.8 m apart.
  World world(two_ground_robots(2.0), 0.1);
  std::vector<motion::ControlInput> inputs(2);
  inputs[0].forward_mps = 0.2;
  inputs[1].forward_mps = 0.2;  // r5 faces -x
  for (int k = 0; k < 5; ++k) world.advance(inputs);
  const SeparationRecord& r = world.separation().record();
  EXPECT_NEAR(r.distance_m, 1.8, 1e-12);
  EXPECT_NEAR(r.clearance_m, 1.8 - 2 * 0.16, 1e-12);
  EXPECT_EQ(r.robot_a, 0);
  EXPECT_EQ(r.robot_b, 5);
  EXPECT_EQ(r.step, 5);
}

}  // namespace
}  // namespace tcf::sim

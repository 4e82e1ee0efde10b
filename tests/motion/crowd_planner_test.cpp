// CrowdPlanner: head-on pass, static agent, two-phase determinism, thread independence,
// single-agent compute, and the differential-drive tracking bound.
#include "robot_agent/motion/crowd_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robot_agent/motion/crowd_scenarios.hpp"

namespace tcf::motion {
namespace {

AgentParams a18(Planner planner) {  // Table A.18
  AgentParams a;
  a.planner = planner;
  a.radius_m = 0.21;
  a.max_speed_mps = 0.26;
  a.pref_speed_mps = 0.26;
  a.neighbor_dist_m = 100.0;
  a.max_neighbors = 10;
  a.goal_tolerance_m = 0.05;
  return a;
}

struct PairRun {
  double min_dist = 1e9;
  double max_abs_y = 0.0;
  int steps = -1;
};

PairRun run_pair(CrowdPlanner& p, int steps_max) {
  PairRun r;
  for (int s = 0; s < steps_max; ++s) {
    p.compute_velocities();
    if (p.all_arrived()) {
      r.steps = s;
      break;
    }
    p.apply();
    r.min_dist = std::min(r.min_dist, (p.position(0) - p.position(1)).norm());
    r.max_abs_y = std::max({r.max_abs_y, std::abs(p.position(0).y()), std::abs(p.position(1).y())});
  }
  return r;
}

class BothPlanners : public ::testing::TestWithParam<Planner> {};

TEST_P(BothPlanners, HeadOnAgentsPassWithoutTouching) {
  CrowdPlanner p;
  p.add_agent({-2.0, 0.0}, a18(GetParam()));
  p.add_agent({2.0, 0.0}, a18(GetParam()));
  p.set_goal(0, {2.0, 0.0});
  p.set_goal(1, {-2.0, 0.0});
  const PairRun r = run_pair(p, 400);
  ASSERT_GE(r.steps, 0) << "did not arrive";
  EXPECT_GE(r.steps, 61);       // 4 m at 0.065 m per step is at least 62 steps
  EXPECT_GT(r.min_dist, 0.32);  // bodies (0.16 m each) never touch
  if (GetParam() == Planner::kOrca) {
    EXPECT_GE(r.min_dist, 0.42 - 1e-6);  // inflated radii
  }
  EXPECT_GT(r.max_abs_y, 0.1);  // they went round each other
  EXPECT_LT((p.position(0) - Eigen::Vector2d(2, 0)).norm(), 0.05);
  EXPECT_LT((p.position(1) - Eigen::Vector2d(-2, 0)).norm(), 0.05);
}

TEST_P(BothPlanners, StaticAgentIsAvoided) {
  CrowdPlanner p;
  AgentParams obstacle = a18(GetParam());
  obstacle.cooperative = false;  // never yields; no goal, preferred velocity 0
  p.add_agent({0.0, 0.0}, obstacle);
  p.add_agent({-2.0, 0.0}, a18(GetParam()));
  p.set_goal(1, {2.0, 0.0});
  const PairRun r = run_pair(p, 400);
  ASSERT_GE(r.steps, 0);
  EXPECT_GE(r.min_dist, 0.42 - 1e-6);
  EXPECT_EQ(p.position(0), Eigen::Vector2d(0.0, 0.0));
  EXPECT_LT((p.position(1) - Eigen::Vector2d(2, 0)).norm(), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Planners, BothPlanners, ::testing::Values(Planner::kOrca, Planner::kRvo),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(CrowdPlanner, TwoThreadsGiveBitIdenticalResults) {
  const CrowdScenario s = circle_scenario(64, Planner::kOrca);
  CrowdRunOptions one, two;
  one.record = two.record = true;
  two.threads = 2;
  const CrowdRunResult a = run_crowd(s, one);
  const CrowdRunResult b = run_crowd(s, two);
  ASSERT_TRUE(a.all_arrived);
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t t = 0; t < a.trajectory.size(); ++t) ASSERT_EQ(a.trajectory[t], b.trajectory[t]);
}

TEST(CrowdPlanner, SingleAgentComputeMatchesTheFleetCompute) {
  // What a robot agent does for itself equals what the fleet-wide phase 1 gives it.
  const CrowdScenario s = circle_scenario(30, Planner::kOrca);
  CrowdPlanner fleet(s.crowd), own(s.crowd);
  for (const auto& a : s.agents) {
    fleet.set_goal(fleet.add_agent(a.start_m, a.params), a.goal_m);
    own.set_goal(own.add_agent(a.start_m, a.params), a.goal_m);
  }
  for (int step = 0; step < 120; ++step) {
    fleet.compute_velocities();
    if (step % 20 == 19) {
      for (int id : {0, 7, 29}) EXPECT_EQ(own.compute_velocity(id), fleet.new_velocity(id)) << step;
    }
    fleet.apply();
    for (int id = 0; id < fleet.size(); ++id) {
      own.set_state(id, fleet.position(id), fleet.velocity(id), fleet.yaw(id));
    }
  }
}

TEST(CrowdPlanner, DifferentialDriveStaysWithinTheTrackingBound) {
  // ORCA adaptation: every step the robot's displacement is within E of v_opt dt.
  const CrowdScenario s = table_a22_scenario(2, Planner::kOrca);
  CrowdPlanner p(s.crowd);
  for (const auto& a : s.agents) p.set_goal(p.add_agent(a.start_m, a.params, a.yaw_rad), a.goal_m);
  const double e = s.crowd.ddr_tracking_error_m;
  double worst = 0.0;
  for (int step = 0; step < 200; ++step) {
    p.compute_velocities();
    const Eigen::Vector2d planned0 = p.new_velocity(0) * s.crowd.dt_s;
    const Eigen::Vector2d before0 = p.position(0);
    p.apply();
    worst = std::max(worst, (p.position(0) - before0 - planned0).norm());
  }
  EXPECT_LE(worst, e + 1e-12);
  EXPECT_GT(worst, 0.0);  // the bound is exercised, not vacuous
}

}  // namespace
}  // namespace tcf::motion

// ORCA with static obstacles: RVO2's invariants (no agent inside an obstacle, agents in a
// corridor pass each other, no agent-agent collision) on RVO2's Blocks and Roadmap examples
// and small hand-made cases; obstacles out of range change nothing.
#include <gtest/gtest.h>

#include <vector>

#include "robot_agent/motion/crowd_scenarios.hpp"
#include "robot_agent/motion/obstacle_set.hpp"
#include "robot_agent/motion/rvo2_examples.hpp"

namespace tcf::motion {
namespace {

using V = Eigen::Vector2d;

std::vector<V> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};  // counter-clockwise
}

CrowdAgentSpec agent(const V& start, const V& goal, double radius, Planner planner) {
  CrowdAgentSpec a;
  a.start_m = start;
  a.goal_m = goal;
  a.body_radius_m = radius;
  a.params.planner = planner;
  a.params.radius_m = radius;
  a.params.max_speed_mps = 1.0;
  a.params.pref_speed_mps = 1.0;
  a.params.time_horizon_s = 5.0;
  a.params.time_horizon_obst_s = 5.0;
  a.params.goal_tolerance_m = 0.1;
  return a;
}

// The count pinned below: a change of the planner that alters the Blocks trajectory shows here
// (update it knowingly, and docs/benchmarks/motion.md with it).
constexpr int kBlocksSteps = 2038;

TEST(Rvo2Examples, BlocksEveryoneArrivesWithoutTouchingAgentsOrObstacles) {
  const CrowdRunResult r = run_crowd(blocks_scenario(Planner::kOrca));
  EXPECT_TRUE(r.all_arrived);
  EXPECT_EQ(r.steps, kBlocksSteps);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.obstacle_violations, 0);  // checked for every agent and obstacle at every step
  EXPECT_GE(r.min_obstacle_clearance_m, -1e-6);
  EXPECT_GE(r.min_separation_m, 4.0);  // two radii of 2 m
}

TEST(Rvo2Examples, RoadmapEveryoneArrivesWithoutTouchingAgentsOrObstacles) {
  const CrowdRunResult r = run_crowd(roadmap_scenario(Planner::kOrca));
  EXPECT_TRUE(r.all_arrived);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.obstacle_violations, 0);
  EXPECT_GE(r.min_separation_m, 4.0);
}

TEST(Rvo2Examples, TheSameSeedGivesTheSameRunOnOneOrTwoThreadsAnotherSeedAnotherRun) {
  CrowdRunOptions o;
  o.record = true;
  o.steps_max = 200;
  CrowdScenario s = blocks_scenario(Planner::kOrca);
  const CrowdRunResult a = run_crowd(s, o), b = run_crowd(s, o);
  EXPECT_EQ(a.trajectory, b.trajectory);
  o.threads = 2;  // the parallel step reads the same obstacle partition
  EXPECT_EQ(run_crowd(s, o).trajectory, a.trajectory);
  o.threads = 1;
  s.seed = 2;
  const CrowdRunResult c = run_crowd(s, o);
  EXPECT_NE(a.trajectory, c.trajectory);  // the 1e-4 m/s perturbation is drawn from the seed
}

TEST(Rvo2Examples, ThesisRvoKeepsOutOfTheObstacles) {
  // The sampled RVO knows no obstacles; its velocity is projected onto the obstacle
  // half-planes, so no agent enters one (agent-agent contacts are RVO's own, see
  // docs/benchmarks/motion.md).
  CrowdRunOptions o;
  o.steps_max = 1500;
  const CrowdRunResult r = run_crowd(blocks_scenario(Planner::kRvo), o);
  EXPECT_EQ(r.obstacle_violations, 0);
}

// Two agents of radius 0.5 m meet head-on in a corridor 2.1 m wide (4.2 radii: 5 % more than
// two side by side need; walls 1 m thick, 20 m long).
CrowdScenario corridor(Planner planner) {
  CrowdScenario s;
  s.name = "corridor";
  const double radius = 0.5, half_width = 1.05;
  s.obstacles = {rect(-10, half_width, 10, half_width + 1),
                 rect(-10, -half_width - 1, 10, -half_width)};
  s.agents = {agent({-9, 0}, {9, 0}, radius, planner), agent({9, 0}, {-9, 0}, radius, planner)};
  s.default_steps_max = 400;
  return s;
}

TEST(CrowdObstacles, AgentsInACorridorPassEachOther) {
  for (const Planner planner : {Planner::kOrca}) {
    const CrowdRunResult r = run_crowd(corridor(planner));
    EXPECT_TRUE(r.all_arrived) << to_string(planner);
    EXPECT_EQ(r.collisions, 0);
    EXPECT_EQ(r.obstacle_violations, 0);
    EXPECT_LE(r.max_goal_error_m, 0.1);
    EXPECT_LT(r.steps, 2 * 18 / 0.25);  // no standoff: within twice the straight-line time
  }
}

TEST(CrowdObstacles, AnAgentDrivenAtAWallStopsAtItsRadius) {
  // Goal behind a wall: the agent presses towards it but never closer than its radius.
  for (const Planner planner : {Planner::kOrca, Planner::kRvo}) {
    CrowdScenario s;
    s.obstacles = {{{2, -5}, {2, 5}}};  // a segment
    s.agents = {agent({0, 0.5}, {4, 0}, 0.5, planner)};
    CrowdRunOptions o;
    o.steps_max = 200;
    const CrowdRunResult r = run_crowd(s, o);
    EXPECT_FALSE(r.all_arrived);
    EXPECT_EQ(r.obstacle_violations, 0) << to_string(planner);
    EXPECT_GE(r.min_obstacle_clearance_m, -1e-6);
    EXPECT_LT(r.min_obstacle_clearance_m, 0.05);  // it does get there
  }
}

TEST(CrowdObstacles, ADifferentialDriveAgentKeepsOffTheWallsOfACorridorBend) {
  // ORCA's differential-drive adaptation (heading strip as two more hard half-planes, the
  // obstacle ones after them): an L-shaped bend, goal round the corner; the agent slides
  // along the outer wall and round the corner.
  CrowdScenario s;
  s.obstacles = {rect(-10, 1, 1, 2), rect(-10, -2, 4, -1), rect(1, 1, 2, 10), rect(4, -2, 5, 10)};
  CrowdAgentSpec a = agent({-8, 0}, {3, 8}, 0.4, Planner::kOrca);
  a.params.model = KinematicModel::kDifferentialDrive;
  a.params.max_yaw_rate_radps = 1.82;
  s.agents = {a};
  CrowdRunOptions o;
  o.steps_max = 400;
  const CrowdRunResult r = run_crowd(s, o);
  EXPECT_TRUE(r.all_arrived);
  EXPECT_EQ(r.obstacle_violations, 0);
  EXPECT_GE(r.min_obstacle_clearance_m, -1e-6);
}

TEST(CrowdObstacles, ObstaclesOutOfRangeLeaveTheTrajectoryBitIdentical) {
  CrowdScenario s = circle_scenario(20, Planner::kOrca);
  CrowdRunOptions o;
  o.record = true;
  const CrowdRunResult plain = run_crowd(s, o);
  s.obstacles = {rect(1000, 1000, 1010, 1010)};
  const CrowdRunResult with = run_crowd(s, o);
  EXPECT_EQ(plain.trajectory, with.trajectory);
  EXPECT_EQ(plain.steps, with.steps);
}

TEST(CrowdObstacles, NearbyPolygonsPerStepGiveTheSameVelocityAsAllAtStart) {
  // The agent-process pattern: set_obstacles() with the polygons near the robot, then
  // compute_velocity(own). Same velocity as a planner holding every obstacle.
  const CrowdScenario s = blocks_scenario(Planner::kOrca);
  CrowdPlanner all(s.crowd), near(s.crowd);
  for (const auto& p : s.obstacles) all.add_obstacle(p);
  all.process_obstacles();
  const std::vector<V> probes = {{0, 45}, {-42, 25}, {8, 8}, {25, -8.5}, {-9, -41}};
  for (const V& p : probes) {
    const int ia = all.add_agent(p, s.agents[0].params);
    const int in = near.add_agent(p, s.agents[0].params);
    all.set_preferred_velocity(ia, V(1, 0.3));
    near.set_preferred_velocity(in, V(1, 0.3));
    all.set_state(ia, p, V(-0.5, 1.2), 0.0);
    near.set_state(in, p, V(-0.5, 1.2), 0.0);
    std::vector<std::vector<V>> close;
    for (const auto& poly : s.obstacles) {
      if (polygon_distance(poly, p) < 13.0) close.push_back(poly);  // tau_obst V_max + R = 12
    }
    near.set_obstacles(close);
    const V va = all.compute_velocity(ia), vn = near.compute_velocity(in);
    EXPECT_NEAR((va - vn).norm(), 0.0, 1e-12) << p.transpose();
  }
}

}  // namespace
}  // namespace tcf::motion

// GlobalRoute: a robot driven by ORCA towards the route's targets goes round a
// square in its way, reaches the goal and never enters the inflated square; a robot pushed
// off the path re-plans from where it stands; a free leg has no corner.
#include "robot_agent/motion/global_route.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "robot_agent/motion/crowd_planner.hpp"
#include "robot_agent/motion/waypoint_follower.hpp"

namespace tcf::motion {
namespace {

using V = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

constexpr double kRadiusM = 0.3;

geometry::Polygon square(double half_m) {
  return {{-half_m, -half_m}, {half_m, -half_m}, {half_m, half_m}, {-half_m, half_m}};
}

environment::PathPlanner square_planner() {
  return environment::PathPlanner(environment::ObstacleSet({square(1.0)}, kRadiusM));
}

Waypoint at(double x, double y, double z = 0.0) { return {V3(x, y, z), std::nullopt}; }

TEST(GlobalRoute, FreeLegHasNoCorner) {
  const auto planner = square_planner();
  const GlobalRoute route(planner, V3(-3, 2, 0), at(3, 2));
  EXPECT_TRUE(route.found());
  EXPECT_TRUE(route.corners().empty());
  EXPECT_EQ(route.target().position_m, V3(3, 2, 0));
}

TEST(GlobalRoute, CornersAtTheGoalHeightAndPassedWhenThePastOneIsInSight) {
  const auto planner = square_planner();
  GlobalRoute route(planner, V3(-3, 0, 0.5), at(3, 0, 2.0));
  ASSERT_EQ(route.corners().size(), 2u);  // the two convex corners of one side
  const V first = route.corners()[0];
  EXPECT_NEAR(std::abs(first.y()), 1.0 + kRadiusM, 0.05);
  EXPECT_LT(first.x(), 0.0);
  EXPECT_DOUBLE_EQ(route.target().position_m.z(), 2.0);
  EXPECT_FALSE(route.target().yaw_rad);
  // At the first corner the second is in sight: the route hands out the second.
  route.update(V3(first.x(), first.y(), 1.0));
  ASSERT_EQ(route.corners().size(), 1u);
  // Past the square the goal is in sight: the goal itself.
  route.update(V3(1.5, first.y(), 1.0));
  EXPECT_TRUE(route.corners().empty());
  EXPECT_EQ(route.target().position_m, V3(3, 0, 2.0));
  EXPECT_EQ(route.replans(), 0);
}

TEST(GlobalRoute, PushedOffThePathReplansFromWhereItStands) {
  const auto planner = square_planner();
  GlobalRoute route(planner, V3(-3, 0, 0), at(3, 0));
  ASSERT_FALSE(route.corners().empty());
  const double side = route.corners()[0].y() > 0.0 ? 1.0 : -1.0;  // the side it plans on
  // Pushed to below the square's far side: its next corner is hidden behind the square.
  const V3 pushed(0.0, -side * 1.8, 0.0);
  ASSERT_FALSE(planner.obstacles().segment_free(pushed.head<2>(), route.corners()[0]));
  route.update(pushed);
  EXPECT_EQ(route.replans(), 1);
  ASSERT_TRUE(route.found());
  const V target = route.target().position_m.head<2>();
  EXPECT_TRUE(planner.obstacles().segment_free(pushed.head<2>(), target));
  EXPECT_LT(target.y() * side, 0.0);  // it goes on round the side it was pushed to
  // In sight again, nothing more to plan.
  route.update(pushed);
  EXPECT_EQ(route.replans(), 1);
}

TEST(GlobalRoute, PlannedPathRunsFromTheStartToTheGoalUntilAReplan) {
  const auto planner = square_planner();
  GlobalRoute route(planner, V3(-3, 0, 0), at(3, 0));
  const std::vector<V> first = route.planned();
  ASSERT_EQ(first.size(), route.corners().size() + 2);
  EXPECT_EQ(first.front(), V(-3, 0));
  EXPECT_EQ(first.back(), V(3, 0));
  EXPECT_EQ(std::vector<V>(first.begin() + 1, first.end() - 1), route.corners());
  // Driving along it (the first corner reached) leaves the planned path as it was.
  route.update(V3(first[1].x(), first[1].y(), 0.0));
  EXPECT_LT(route.corners().size(), first.size() - 2);
  EXPECT_EQ(route.planned(), first);
  // Pushed out of sight of its next corner: the re-plan starts where it stands.
  const double side = first[1].y() > 0.0 ? 1.0 : -1.0;
  GlobalRoute pushed_route(planner, V3(-3, 0, 0), at(3, 0));
  const V3 pushed(0.0, -side * 1.8, 0.0);
  pushed_route.update(pushed);
  ASSERT_EQ(pushed_route.replans(), 1);
  EXPECT_EQ(pushed_route.planned().front(), pushed.head<2>());
  EXPECT_EQ(pushed_route.planned().back(), V(3, 0));
}

double remaining_m(const GlobalRoute& route, const V& from) {
  std::vector<V> path{from};
  path.insert(path.end(), route.corners().begin(), route.corners().end());
  path.push_back(route.goal().position_m.head<2>());
  return environment::polyline_length_m(path);
}

// A robot within the pass tolerance of a corner but short of it passes the corner without
// seeing the next, standing inside the outline between the corner's arc and the outline
// over it: its re-plan (the planner links such a point to the corners of the outline that
// holds it) has the next target in sight and a way on no longer than the original route
// from there.
TEST(GlobalRoute, CornerPassedEarlyKeepsTheShortWayRound) {
  const auto planner = square_planner();
  GlobalRoute route(planner, V3(-3, 0, 0), at(3, 0));
  ASSERT_EQ(route.corners().size(), 2u);
  const V c0 = route.corners()[0], c1 = route.corners()[1];
  const V early = c0 + (V(-3, 0) - c0).normalized() * 0.08;  // within 0.1 m, before c0
  const double original_m = (c0 - early).norm() + (c1 - c0).norm() + (V(3, 0) - c1).norm();
  route.update(V3(early.x(), early.y(), 0.0));
  ASSERT_FALSE(route.corners().empty());
  EXPECT_TRUE(planner.obstacles().segment_free(early, route.corners().front()));
  EXPECT_LE(remaining_m(route, early), original_m + 1e-9);
}

// One ORCA agent with the square as a static obstacle drives to the route's targets.
TEST(GlobalRoute, OrcaRobotGoesRoundTheSquareAndNeverEntersItsInflation) {
  const auto planner = square_planner();
  CrowdParams crowd_params;
  crowd_params.dt_s = 0.1;
  CrowdPlanner crowd(crowd_params);
  crowd.add_obstacle(square(1.0));
  crowd.process_obstacles();
  AgentParams agent;
  agent.planner = Planner::kOrca;
  agent.model = KinematicModel::kHolonomic;
  agent.radius_m = kRadiusM;
  agent.max_speed_mps = 0.5;
  agent.pref_speed_mps = 0.5;
  V p(-3.0, 0.01);
  const int self = crowd.add_agent(p, agent, 0.0);
  const Waypoint goal = at(3.0, 0.0);
  GlobalRoute route(planner, V3(p.x(), p.y(), 0.0), goal);
  TaskPath task;
  task.waypoints = {goal, at(3.0, 1.0)};
  const WaypointFollower follower(task, ArrivalTolerance{});
  double flown_m = 0.0, min_clearance_m = 1e9;
  int steps = 0;
  for (; steps < 1000; ++steps) {
    const V3 p3(p.x(), p.y(), 0.0);
    if (follower.reached(goal, {p3, 0.0, V3::Zero()})) break;
    crowd.set_goal(self, route.update(p3).position_m.head<2>());
    const V v = crowd.compute_velocity(self);
    flown_m += v.norm() * crowd_params.dt_s;
    p += v * crowd_params.dt_s;
    crowd.set_state(self, p, v, std::atan2(v.y(), v.x()));
    min_clearance_m = std::min(min_clearance_m, planner.obstacles().clearance_m(p));
  }
  EXPECT_LT(steps, 1000) << "goal not reached";
  EXPECT_GE(min_clearance_m, kRadiusM - 1e-3);  // outside the inflated square
  const double planned_m = environment::polyline_length_m(*planner.plan({-3.0, 0.01}, {3, 0}));
  EXPECT_GT(planned_m, 6.5);  // the straight line is 6 m
  EXPECT_NEAR(flown_m, planned_m, 0.05 * planned_m);
  // ORCA rounds a corner a little inside the polygonal outline, where the corner it heads
  // for can fall out of sight behind the arc: a re-plan there, at most two per corner.
  EXPECT_LE(route.replans(), 4);
  EXPECT_TRUE(route.corners().empty());
}

}  // namespace
}  // namespace tcf::motion

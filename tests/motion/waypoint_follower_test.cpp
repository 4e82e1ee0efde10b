// WaypointFollower: advances through a known path and reports done only at the end.
#include "robot_agent/motion/waypoint_follower.hpp"

#include <gtest/gtest.h>

namespace tcf::motion {
namespace {

RobotState at(double x, double y, double z = 0.0, double yaw = 0.0) {
  RobotState s;
  s.position_m = {x, y, z};
  s.yaw_rad = yaw;
  return s;
}

// A ground robot's follower of the patrol of side 2 m around the origin.
WaypointFollower patrol_follower() {
  TaskPath path;
  path.type = TaskType::kD;
  for (const auto& p : patrol_waypoints({0, 0}, 2.0)) path.waypoints.push_back({p, {}});
  ArrivalTolerance tol;
  tol.check_height = false;
  return WaypointFollower(path, tol);
}

TEST(WaypointFollower, PatrolAdvancesCornerByCorner) {
  WaypointFollower f = patrol_follower();
  EXPECT_EQ(f.index(), 0u);
  EXPECT_FALSE(f.update(at(0, 0)));
  EXPECT_EQ(f.index(), 0u);
  EXPECT_FALSE(f.update(at(-1.05, -0.95, 7.0)));  // at corner 0 (height ignored)
  EXPECT_EQ(f.index(), 1u);
  EXPECT_TRUE(f.target().position_m.isApprox(Eigen::Vector3d(-1, 1, 0)));
  EXPECT_FALSE(f.update(at(-1, 1)));
  EXPECT_FALSE(f.update(at(1, 1)));
  EXPECT_FALSE(f.update(at(1, -1)));
  EXPECT_EQ(f.index(), 4u);
  EXPECT_TRUE(f.update(at(-1, -1)));
  EXPECT_TRUE(f.done());
}

TEST(WaypointFollower, ObservationNeedsHeightAndYaw) {
  TaskPath path;
  path.type = TaskType::kB;
  path.waypoints.push_back({Eigen::Vector3d(1, 1, 1.5), 0.5});
  WaypointFollower f(path, ArrivalTolerance{});
  EXPECT_FALSE(f.update(at(1, 1, 1.0, 0.5)));  // too low (0.5 > 0.15)
  EXPECT_FALSE(f.update(at(1, 1, 1.5, 0.3)));  // yaw off by 0.2 > 0.1
  EXPECT_TRUE(f.update(at(1.05, 1, 1.45, 0.45)));
}

// A robot parked on a patrol corner (the stall of `tcf generate --tasks 400 --robots 100
// --seed 7`): the corner counts as reached once the patroller touches it, within the margin.
TEST(WaypointFollower, CornerUnderAStandingRobotIsReachedNextToIt) {
  WaypointFollower f = patrol_follower();
  ASSERT_TRUE(f.update(at(-1, -1)) == false && f.index() == 1u);  // corner 0 by position
  // Corner 1 is (-1, 1); a robot stands on it, reach 0.6 m, margin 0.1 m.
  const StandingRobot parked{{-1.0, 1.0, 0.0}, 0.6};
  const std::vector<StandingRobot> standing = {parked};
  EXPECT_FALSE(f.update(at(-1, 0.25), standing));  // 0.75 m from it > 0.6 + 0.1
  EXPECT_EQ(f.index(), 1u);
  EXPECT_FALSE(f.update(at(-1, 0.32), standing));  // 0.68 m: touching, corner 1 passed
  EXPECT_EQ(f.index(), 2u);
  // A standing robot beside the corner (0.6 m from it) does not cover it.
  const std::vector<StandingRobot> beside = {{{1.6, 1.0, 0.0}, 0.6}};
  EXPECT_FALSE(f.update(at(1.0, 0.35), beside));
  EXPECT_EQ(f.index(), 2u);
  // Covering in the plane but 2 m above (a UAV over a UGV's corner) does not count either.
  const std::vector<StandingRobot> above = {{{1.0, 1.0, 2.0}, 0.6}};
  EXPECT_FALSE(f.update(at(1.0, 0.35), above));
  EXPECT_EQ(f.index(), 2u);
}

// The no-progress watch: 15 s at 0.1 s steps without getting 0.01 m closer is
// one event; the waypoint counts as reached only when a standing robot is the obstacle.
TEST(WaypointFollower, NoProgressNextToAStandingRobotCountsAsReached) {
  WaypointFollower f = patrol_follower();
  ASSERT_FALSE(f.update(at(-1, -1)));  // corner 0; corner 1 (-1, 1) next
  // A UAV (reach 1.0 m with a UGV) stands 0.95 m from corner 1; ORCA holds the UGV 1.1025 m
  // from it, 0.25 m short of the corner: not touching within the 0.1 m margin.
  const std::vector<StandingRobot> standing = {{{-1.0, 1.95, 0.0}, 1.0}};
  const RobotState held = at(-1.0, 0.75);  // 1.2 m from the UAV
  int first_event = -1;
  for (int k = 0; k < 200 && first_event < 0; ++k) {
    EXPECT_FALSE(f.at_target(held, standing));
    if (f.watch_progress(held, standing, 0.1)) first_event = k;
  }
  EXPECT_GE(first_event, 149);  // 15 s after the first step
  EXPECT_LE(first_event, 151);
  EXPECT_EQ(f.no_progress_events(), 1);
  EXPECT_TRUE(f.at_target(held, standing));
  EXPECT_FALSE(f.update(held, standing));
  EXPECT_EQ(f.index(), 2u);  // on to corner 2, with a fresh watch
  EXPECT_FALSE(f.watch_progress(at(-1.0, 0.8), standing, 0.1));
}

TEST(WaypointFollower, NoProgressWithoutAStandingObstacleIsOnlyCounted) {
  WaypointFollower f = patrol_follower();
  ASSERT_FALSE(f.update(at(-1, -1)));
  const RobotState held = at(-1.0, 0.75);
  const std::vector<StandingRobot> far = {{{3.0, 3.0, 0.0}, 1.0}};  // 4.0 m off corner 1
  int events = 0;
  for (int k = 0; k < 320; ++k) events += f.watch_progress(held, far, 0.1) ? 1 : 0;
  EXPECT_EQ(events, 2);  // one per 15 s
  EXPECT_FALSE(f.at_target(held, far));
  // Getting 0.01 m closer is progress: the watch starts again.
  WaypointFollower g = patrol_follower();
  ASSERT_FALSE(g.update(at(-1, -1)));
  for (int k = 0; k < 300; ++k) {
    EXPECT_FALSE(g.watch_progress(at(-1.0, 0.1 + 0.002 * k), far, 0.1));
  }
}

}  // namespace
}  // namespace tcf::motion

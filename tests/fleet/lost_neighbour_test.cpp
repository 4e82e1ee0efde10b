// A ground robot's goal next to a lost robot (AvoidancePlanner, lost_reach_m). In
// `launch.sh 16T-3R-2UGV --fail 2@413` UAV 2 landed at (-5.352, 3.631), 0.568 m from POI 2,
// whose task 1002 went to UGV 3. Only the bodies (0.3 + 0.16 m) must not meet, but the
// planner kept the UGV at the two inflated radii, (0.7 + 0.3 + 0.05) x 1.05 = 1.10 m, from
// the UAV: the UGV circled the pair for 800 s (55 no-progress events, the goal 0.568 m from
// the UAV counted as free) and the mission stalled at 37/46. The agent's planner, fed the
// Observation the sim sends (no DDS), and the sim's integration of its inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/motion/kinematics.hpp"
#include "common/motion/task_path.hpp"
#include "robot_agent/agent/avoidance_planner.hpp"
#include "robot_agent/motion/waypoint_follower.hpp"
#include "tests/fleet/agent_observation.hpp"

namespace tcf::agent {
namespace {

constexpr double kDt_s = 0.1;

RobotTypeParams ugv() { return {0.3, 0.16, 0.26, 1.82, 0.0, std::nullopt}; }
RobotTypeParams uav() { return {0.7, 0.3, 0.5, 2.5, 2.0, std::nullopt}; }

struct Drive {
  long long steps = -1;  // steps until the goal was reached, -1: not within the limit
  int no_progress_events = 0;
  double min_distance_m = 1e9;  // closest approach of the two centres
};

// UGV (epsilon) from `start` (heading `yaw_rad`) to `goal`, UAV `lost` landed there.
Drive drive_past_lost(const Eigen::Vector2d& start, double yaw_rad, const Eigen::Vector2d& goal,
                      const Eigen::Vector2d& lost_xy, long long max_steps) {
  AvoidancePlanner planner(RobotType::kEpsilon, ugv(), motion::Planner::kOrca, 2.0);
  motion::TaskPath path;
  path.type = TaskType::kF;
  path.waypoints.push_back({{goal.x(), goal.y(), 0.0}, {}});
  motion::ArrivalTolerance tol;
  tol.check_height = false;
  motion::WaypointFollower follower(path, tol);
  motion::RobotState self;
  self.position_m = {start.x(), start.y(), 0.0};
  self.yaw_rad = yaw_rad;
  Neighbour lost;
  lost.id = 2;
  lost.position_m = {lost_xy.x(), lost_xy.y(), 0.0};
  lost.radius_m = uav().radius_m;
  lost.body_radius_m = uav().body_radius_m;
  lost.lost = lost.standing = true;
  // As StatusTaskManager::note_standing() lists it.
  const std::vector<motion::StandingRobot> standing = {
      {lost.position_m, lost_reach_m(lost, ugv().body_radius_m, planner.planning_radius_m())}};
  const motion::KinematicLimits limits = motion::limits_from(ugv());
  Drive out;
  for (long long k = 0; k < max_steps; ++k) {
    out.min_distance_m =
        std::min(out.min_distance_m, (self.position_m - lost.position_m).head<2>().norm());
    if (follower.watch_progress(self, standing, kDt_s)) ++out.no_progress_events;
    if (follower.update(self, standing)) {
      out.steps = k;
      return out;
    }
    planner.compute(observe(k, kDt_s, self, lost), follower.target());
    const motion::ControlInput input = motion::clamp_input(
        motion::KinematicModel::kDifferentialDrive, planner.control_input(), limits);
    self = motion::integrate(motion::KinematicModel::kDifferentialDrive, self, input, kDt_s);
  }
  return out;
}

// Bodies 0.3 + 0.16 m; the UGV's own planning radius 0.3 + 0.05 m is smaller, so the reach is
// the bodies'.
TEST(LostNeighbour, ReachIsTheBodiesOrAtLeastTheOwnPlanningRadius) {
  Neighbour n;
  n.body_radius_m = 0.3;
  EXPECT_DOUBLE_EQ(lost_reach_m(n, 0.16, 0.35), 0.46);
  n.body_radius_m = 0.16;  // a lost UGV: 0.32 m of bodies, but ORCA keeps 0.35 m + 1 mm
  EXPECT_DOUBLE_EQ(lost_reach_m(n, 0.16, 0.35), 0.351);
  AvoidancePlanner planner(RobotType::kEpsilon, ugv(), motion::Planner::kOrca, 2.0);
  EXPECT_DOUBLE_EQ(planner.planning_radius_m(), 0.35);  // differential drive: + 0.05 m
  AvoidancePlanner uav_planner(RobotType::kAlpha, uav(), motion::Planner::kOrca, 2.0);
  EXPECT_DOUBLE_EQ(uav_planner.planning_radius_m(), 0.7);
}

// The mission's case, from UGV 3's state at step 1600 (1.63 m from the goal): it reaches the
// goal by position, with no no-progress event (it circled for good before).
TEST(LostNeighbour, UgvReachesThePoiNextToTheLandedUavOf16T3R2UgvFail2At413) {
  const Drive d =
      drive_past_lost({-3.413, 3.333}, 2.08, {-4.906375, 3.983079}, {-5.352374, 3.631010}, 20000);
  ASSERT_GE(d.steps, 0);
  EXPECT_EQ(d.no_progress_events, 0);
  EXPECT_LT(d.steps, 200);            // 1.63 m at 0.26 m/s is 6.3 s, plus the turn
  EXPECT_GE(d.min_distance_m, 0.46);  // the bodies never met
}

// Goals 0.3-1.0 m from a landed UAV all round it, approached from four sides: every one is
// reached (by position, or next to the UAV when its body covers the goal) within a bound,
// and the bodies never meet.
TEST(LostNeighbour, EveryGoalRoundALandedUavIsReached) {
  const Eigen::Vector2d lost(0.0, 0.0);
  for (int side = 0; side < 4; ++side) {
    const double s = side * std::numbers::pi / 2;
    const Eigen::Vector2d start = 4.0 * Eigen::Vector2d(std::cos(s), std::sin(s));
    for (int a = 0; a < 12; ++a) {
      const double t = a * std::numbers::pi / 6;
      for (const double d_m : {0.3, 0.5, 0.568, 0.7, 1.0}) {
        const Eigen::Vector2d goal = d_m * Eigen::Vector2d(std::cos(t), std::sin(t));
        const Drive d = drive_past_lost(start, s + std::numbers::pi, goal, lost, 20000);
        EXPECT_GE(d.steps, 0) << "side " << side << " angle " << a << " distance " << d_m;
        // 4.7 m at 0.26 m/s is 18 s; round the UAV and at most one stall of 15 s.
        EXPECT_LT(d.steps, 600) << "side " << side << " angle " << a << " distance " << d_m;
        EXPECT_GE(d.min_distance_m, 0.46) << "side " << side << " angle " << a;
      }
    }
  }
}

}  // namespace
}  // namespace tcf::agent

// An idle robot yields to a working one next to it (AvoidancePlanner::yield_velocity).
// `tcf generate --tasks 400 --robots 100 --seed 1`: UAV 80 never took off and stood idle on
// the ground 0.13 m from the centre of UGV 7's patrol (task 64, a 1.511 m square). Two
// agents' AvoidancePlanners, fed the Observation the sim would send (no DDS), and the
// sim's integration of their inputs: the UAV steps aside and the UGV reaches every corner
// by position, with no no-progress event.
#include <gtest/gtest.h>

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

Neighbour as_neighbour(int id, const motion::RobotState& s, const RobotTypeParams& p,
                       bool standing) {
  Neighbour n;
  n.id = id;
  n.position_m = s.position_m;
  n.velocity_mps = s.velocity_mps;
  n.yaw_rad = s.yaw_rad;
  n.radius_m = p.radius_m;
  n.body_radius_m = p.body_radius_m;
  n.standing = standing;
  return n;
}

Observation observe(long long k, const motion::RobotState& self, const Neighbour& other) {
  return agent::observe(k, kDt_s, self, other);
}

TEST(IdleYield, GroundedUavStepsAsideForAPatrol) {
  motion::TaskPath path;
  path.type = TaskType::kD;
  for (const auto& p : motion::patrol_waypoints({0, 0}, 1.511)) path.waypoints.push_back({p, {}});
  motion::ArrivalTolerance tol;
  tol.check_height = false;
  motion::WaypointFollower follower(path, tol);
  motion::RobotState patroller, idle;
  patroller.position_m = path.waypoints.front().position_m;
  patroller.yaw_rad = std::numbers::pi / 2;
  idle.position_m = {-0.051, -0.122, 0.0};  // UAV 80 from the square's centre
  const Eigen::Vector3d idle_start = idle.position_m;
  AvoidancePlanner ugv_planner(RobotType::kEpsilon, ugv(), motion::Planner::kOrca, 2.0);
  AvoidancePlanner uav_planner(RobotType::kAlpha, uav(), motion::Planner::kOrca, 2.0);
  const motion::KinematicLimits ugv_limits = motion::limits_from(ugv());
  const motion::KinematicLimits uav_limits = motion::limits_from(uav());
  int events = 0;
  long long done_step = -1;
  for (long long k = 0; k < 20000 && done_step < 0; ++k) {
    const std::vector<motion::StandingRobot> standing = {{idle.position_m, 1.0}};
    if (follower.watch_progress(patroller, standing, kDt_s)) ++events;
    // Every corner by position: no standing robot passed to update().
    if (follower.update(patroller)) {
      done_step = k;
      break;
    }
    const std::optional<motion::Waypoint> target = follower.target();
    const Eigen::Vector2d v_ugv =
        ugv_planner.compute(observe(k, patroller, as_neighbour(80, idle, uav(), true)), target);
    (void)v_ugv;
    const Eigen::Vector2d v_uav = uav_planner.compute(
        observe(k, idle, as_neighbour(7, patroller, ugv(), false)), std::nullopt, true);
    const motion::ControlInput a = motion::clamp_input(motion::KinematicModel::kDifferentialDrive,
                                                       ugv_planner.control_input(), ugv_limits);
    const motion::ControlInput b = motion::clamp_input(
        motion::KinematicModel::kQuadcopter,
        motion::quadcopter_control(idle, v_uav, idle.position_m.z(), std::nullopt, uav_limits),
        uav_limits);
    patroller = motion::integrate(motion::KinematicModel::kDifferentialDrive, patroller, a, kDt_s);
    idle = motion::integrate(motion::KinematicModel::kQuadcopter, idle, b, kDt_s);
  }
  ASSERT_GE(done_step, 0);
  EXPECT_EQ(events, 0);
  // The patrol (6.04 m at 0.26 m/s: 23 s) with the detours of the yield, well under the
  // 15 s a single stall would add.
  EXPECT_LT(done_step, 600);
  // The UAV moved out of the way, and only as far as needed (within a few metres).
  EXPECT_GT((idle.position_m - idle_start).head<2>().norm(), 0.3);
  EXPECT_LT((idle.position_m - idle_start).head<2>().norm(), 3.0);
  EXPECT_DOUBLE_EQ(idle.position_m.z(), 0.0);
}

// Only a working robot that comes within the two radii plus 0.3 m makes an idle one move;
// a robot waiting for a prerequisite holds its task's pose.
TEST(IdleYield, IdleRobotHoldsWhenNoWorkerIsNear) {
  AvoidancePlanner planner(RobotType::kEpsilon, ugv(), motion::Planner::kOrca, 2.0);
  motion::RobotState self, other;
  other.position_m = {0.95, 0.0, 0.0};  // gap 0.35 m > 0.3 m
  EXPECT_TRUE(
      planner.compute(observe(0, self, as_neighbour(1, other, ugv(), false)), std::nullopt, true)
          .isZero());
  other.position_m = {0.85, 0.0, 0.0};  // gap 0.25 m, but it stands (idle, waiting, lost)
  EXPECT_TRUE(
      planner.compute(observe(1, self, as_neighbour(1, other, ugv(), true)), std::nullopt, true)
          .isZero());
  other.position_m = {0.85, 0.0, 0.0};  // working, but this robot waits for a prerequisite
  EXPECT_TRUE(
      planner.compute(observe(2, self, as_neighbour(1, other, ugv(), false)), std::nullopt, false)
          .isZero());
  // Working and 0.25 m from touching: step straight away from it (-x).
  const Eigen::Vector2d v =
      planner.compute(observe(3, self, as_neighbour(1, other, ugv(), false)), std::nullopt, true);
  EXPECT_LT(v.x(), -0.05);
  EXPECT_NEAR(v.y(), 0.0, 1e-9);
}

}  // namespace
}  // namespace tcf::agent

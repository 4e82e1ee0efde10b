// A robot idle next to a corner of another robot's patrol (the livelocks of
// generated fleets). `tcf generate --tasks 400 --robots 100 --seed 1` ended stalled at
// 397/400: UGV 7 patrolled task 64 (a 1.511 m square) around UAV 80, which never took off
// and stood on the ground 0.13 m from the square's centre, 0.947 m from corner 0. The corner
// lies within the two robots' reach (0.7 + 0.3 m), so it counts as reached next to UAV 80
// (within 0.1 m of touching); but ORCA keeps the differential-drive UGV at
// (0.3 + 0.05 tracking error + 0.7) x 1.05 buffer = 1.1025 m from it, 0.0025 m too far:
// the UGV stopped 0.195 m from the corner for good. Two agents as the robot_agent runs
// them, without DDS: each plans with its own CrowdPlanner that sees the other as a
// holonomic neighbour (AvoidancePlanner), the sim integrates both inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/motion/kinematics.hpp"
#include "common/motion/task_path.hpp"
#include "robot_agent/motion/crowd_planner.hpp"
#include "robot_agent/motion/waypoint_follower.hpp"

namespace tcf::motion {
namespace {

constexpr double kDt_s = 0.1;
constexpr double kRadius_m = 0.3;     // beta/epsilon/tau (configs/robot_types.yaml)
constexpr double kUavRadius_m = 0.7;  // alpha
constexpr double kSpeed_mps = 0.26;
constexpr double kYawRate_radps = 1.82;

// One agent's view: itself (differential drive) and the other robot (holonomic neighbour).
struct AgentView {
  CrowdPlanner crowd{[] {
    CrowdParams p;
    p.dt_s = kDt_s;
    return p;
  }()};
  int self = -1, other = -1;
  AgentView(const RobotState& me, double my_radius_m, const RobotState& them,
            double their_radius_m) {
    AgentParams a;
    a.model = KinematicModel::kDifferentialDrive;
    a.radius_m = my_radius_m;
    a.max_speed_mps = a.pref_speed_mps = kSpeed_mps;
    a.max_yaw_rate_radps = kYawRate_radps;
    a.time_horizon_s = 2.0;
    self = crowd.add_agent(me.position_m.head<2>(), a, me.yaw_rad);
    AgentParams n = a;
    n.model = KinematicModel::kHolonomic;
    n.radius_m = their_radius_m;
    other = crowd.add_agent(them.position_m.head<2>(), n, them.yaw_rad);
  }
  // The input of this step towards `goal` (hold position when null).
  ControlInput plan(const RobotState& me, const RobotState& them, const Eigen::Vector2d* goal) {
    crowd.set_state(self, me.position_m.head<2>(), me.velocity_mps.head<2>(), me.yaw_rad);
    crowd.set_state(other, them.position_m.head<2>(), them.velocity_mps.head<2>(), them.yaw_rad);
    if (goal) {
      crowd.set_goal(self, *goal);
    } else {
      crowd.set_preferred_velocity(self, Eigen::Vector2d::Zero());
    }
    crowd.compute_velocity(self);
    KinematicLimits limits;
    limits.max_speed_mps = kSpeed_mps;
    limits.max_yaw_rate_radps = kYawRate_radps;
    return clamp_input(KinematicModel::kDifferentialDrive, crowd.control_input(self), limits);
  }
};

struct Outcome {
  long long steps = -1;  // steps until the patrol was done, -1: not within the limit
  double travelled_m = 0.0;
  int no_progress_events = 0;
};

// UGV patrols the 1.511 m square around the origin from corner 0, a robot of radius
// `parked_radius_m` stands idle at `parked_m`; `watch`: the agent's no-progress watch.
Outcome patrol_past(const Eigen::Vector2d& parked_m, double parked_radius_m, bool watch,
                    bool parked_moves, long long max_steps) {
  TaskPath path;
  path.type = TaskType::kD;
  for (const auto& p : patrol_waypoints({0, 0}, 1.511)) path.waypoints.push_back({p, {}});
  ArrivalTolerance tol;
  tol.check_height = false;
  WaypointFollower follower(path, tol);
  RobotState patroller, parked;
  patroller.position_m = path.waypoints.front().position_m;
  patroller.yaw_rad = std::numbers::pi / 2;
  parked.position_m = {parked_m.x(), parked_m.y(), 0.0};
  AgentView patroller_view(patroller, kRadius_m, parked, parked_radius_m);
  AgentView parked_view(parked, parked_radius_m, patroller, kRadius_m);
  KinematicLimits limits;
  limits.max_speed_mps = kSpeed_mps;
  limits.max_yaw_rate_radps = kYawRate_radps;
  Outcome out;
  for (long long k = 0; k < max_steps; ++k) {
    const std::vector<StandingRobot> standing = {{parked.position_m, kRadius_m + parked_radius_m}};
    if (watch && follower.watch_progress(patroller, standing, kDt_s)) ++out.no_progress_events;
    if (follower.update(patroller, standing)) {
      out.steps = k;
      return out;
    }
    const Eigen::Vector2d goal = follower.target().position_m.head<2>();
    const ControlInput a = patroller_view.plan(patroller, parked, &goal);
    const ControlInput b = parked_view.plan(parked, patroller, nullptr);
    const RobotState next = integrate(KinematicModel::kDifferentialDrive, patroller, a, kDt_s);
    out.travelled_m += (next.position_m - patroller.position_m).head<2>().norm();
    patroller = next;
    if (parked_moves) parked = integrate(KinematicModel::kDifferentialDrive, parked, b, kDt_s);
  }
  return out;
}

// Seed 1's stall: without the watch the patroller stops short of corner 0 for good; with it
// the corner counts as reached after one stall of 15 s and the patrol ends.
TEST(ParkedRobot, PatrolAroundAGroundedUavCompletes) {
  const Eigen::Vector2d parked(-0.051, -0.122);  // UAV 80 from the square's centre
  const Outcome stuck = patrol_past(parked, kUavRadius_m, false, false, 20000);
  EXPECT_EQ(stuck.steps, -1);  // 2000 s: the livelock
  const Outcome done = patrol_past(parked, kUavRadius_m, true, false, 20000);
  ASSERT_GE(done.steps, 0);
  EXPECT_GE(done.no_progress_events, 1);
  EXPECT_LE(done.no_progress_events, 4);  // at most one per corner
  // The patrol (6.04 m at 0.26 m/s, 23 s) with at most a stall of 15 s per corner.
  EXPECT_LT(done.steps, 1000);
  EXPECT_LT(done.travelled_m, 12.0);
}

// Any idle UGV or UAV (standing still, or moving aside as ORCA makes it) 0.65-0.95 m from
// any corner: the patrol ends within a bound: 23 s of patrol plus at most one stall of 15 s
// per waypoint (5), plus detours: 150 s.
TEST(ParkedRobot, PatrolPastAParkedRobotAlwaysCompletes) {
  const double h = 1.511 / 2;
  const Eigen::Vector2d corners[] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
  for (const bool moves : {false, true}) {
    for (const double radius_m : {kRadius_m, kUavRadius_m}) {
      for (int c = 0; c < 4; ++c) {
        for (int a = 0; a < 12; ++a) {
          for (const double d_m : {0.65, 0.75, 0.95}) {
            const double t = a * std::numbers::pi / 6;
            const Eigen::Vector2d p = corners[c] + d_m * Eigen::Vector2d(std::cos(t), std::sin(t));
            const Outcome o = patrol_past(p, radius_m, true, moves, 20000);
            EXPECT_GE(o.steps, 0) << "radius " << radius_m << " corner " << c << " angle " << a;
            EXPECT_LT(o.steps, 1500) << "radius " << radius_m << " corner " << c << " angle " << a;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace tcf::motion

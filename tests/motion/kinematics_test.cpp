// Hand-computed control-law and integration steps of the kinematic models (Section 4.1).
#include "common/motion/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tcf::motion {
namespace {

constexpr double kPi = std::numbers::pi;

KinematicLimits alpha_limits() {  // Table A.2, type alpha
  KinematicLimits l;
  l.max_speed_mps = 0.5;
  l.max_yaw_rate_radps = 2.5;
  l.max_vertical_speed_mps = 0.5;
  l.vertical_time_s = 1.0;
  return l;
}

TEST(Quadcopter, ControlLawSplitsVelocityByYawError) {
  RobotState s;
  s.yaw_rad = kPi / 2;  // facing +y
  s.position_m = {0, 0, 1.0};
  // v_opt = (0.3, 0.4): v_xy = 0.5, phi_t = atan2(0.4, 0.3), dphi = phi_t - pi/2.
  const ControlInput in = quadcopter_control(s, {0.3, 0.4}, 3.0, 0.0, alpha_limits());
  const double dphi = std::atan2(0.4, 0.3) - kPi / 2;
  EXPECT_NEAR(in.forward_mps, 0.5 * std::cos(dphi), 1e-12);  // = 0.4
  EXPECT_NEAR(in.lateral_mps, 0.5 * std::sin(dphi), 1e-12);  // = -0.3
  EXPECT_NEAR(in.forward_mps, 0.4, 1e-12);
  EXPECT_NEAR(in.lateral_mps, -0.3, 1e-12);
  EXPECT_NEAR(in.vertical_mps, 0.5, 1e-12);                         // |dz| = 2 > v_v dt_v
  EXPECT_NEAR(in.yaw_rate_radps, 2.5 * std::sin(-kPi / 2), 1e-12);  // eq. 4.13: -2.5
}

TEST(Quadcopter, VerticalSpeedIsProportionalNearGoal) {
  const KinematicLimits l = alpha_limits();
  EXPECT_NEAR(vertical_speed(0.2, l), 0.2, 1e-12);  // |dz| <= 0.5: dz / dt_v
  EXPECT_NEAR(vertical_speed(-0.4, l), -0.4, 1e-12);
  EXPECT_NEAR(vertical_speed(-3.0, l), -0.5, 1e-12);
}

TEST(Quadcopter, IntegrationMovesAlongVoptWhateverTheYaw) {
  RobotState s;
  s.yaw_rad = kPi / 2;
  s.position_m = {1, 1, 1};
  const ControlInput in = quadcopter_control(s, {0.3, 0.4}, 3.0, 0.0, alpha_limits());
  const RobotState n = integrate(KinematicModel::kQuadcopter, s, in, 0.25);
  // World velocity equals v_opt (eq. 4.8 with 4.15-4.16): (1 + 0.075, 1 + 0.1, 1 + 0.125).
  EXPECT_NEAR(n.position_m.x(), 1.075, 1e-12);
  EXPECT_NEAR(n.position_m.y(), 1.1, 1e-12);
  EXPECT_NEAR(n.position_m.z(), 1.125, 1e-12);
  EXPECT_NEAR(n.yaw_rad, kPi / 2 - 2.5 * 0.25, 1e-12);
  EXPECT_NEAR(n.velocity_mps.x(), 0.3, 1e-12);
  EXPECT_NEAR(n.velocity_mps.y(), 0.4, 1e-12);
}

TEST(DiffDrive, ControlLawHandComputed) {
  RobotState s;
  s.yaw_rad = 0.0;
  const KinematicLimits l;  // Table A.2 types beta, epsilon, tau: 0.26 m/s, 1.82 rad/s
  // v_opt at 30 degrees with speed 0.2: omega = 1.82 sin(pi/6) = 0.91, v = 0.2 cos(pi/6).
  const Eigen::Vector2d v_opt(0.2 * std::cos(kPi / 6), 0.2 * std::sin(kPi / 6));
  const ControlInput in = diff_drive_control(s, v_opt, l);
  EXPECT_NEAR(in.yaw_rate_radps, 0.91, 1e-12);
  EXPECT_NEAR(in.forward_mps, 0.2 * std::sqrt(3.0) / 2, 1e-12);
  EXPECT_EQ(in.lateral_mps, 0.0);
  const RobotState n = integrate(KinematicModel::kDifferentialDrive, s, in, 0.25);
  EXPECT_NEAR(n.position_m.x(), 0.25 * 0.2 * std::sqrt(3.0) / 2, 1e-12);  // eq. 4.20
  EXPECT_NEAR(n.position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(n.yaw_rad, 0.91 * 0.25, 1e-12);
}

TEST(DiffDrive, SpeedIsCappedAndZeroInputStops) {
  RobotState s;
  s.yaw_rad = kPi;
  const KinematicLimits l;
  const ControlInput in = diff_drive_control(s, {-1.0, 0.0}, l);  // straight ahead, too fast
  EXPECT_NEAR(in.forward_mps, 0.26, 1e-12);
  EXPECT_NEAR(in.yaw_rate_radps, 0.0, 1e-12);
  const ControlInput zero = diff_drive_control(s, {0.0, 0.0}, l);
  EXPECT_EQ(zero.forward_mps, 0.0);
  EXPECT_EQ(zero.yaw_rate_radps, 0.0);
}

TEST(Holonomic, StepIsEquationA22) {
  RobotState s;
  s.position_m = {2, 2, 0};
  KinematicLimits l;
  const ControlInput in = holonomic_control({-0.26, 0.0}, l);
  const RobotState n = integrate(KinematicModel::kHolonomic, s, in, 0.25);
  EXPECT_NEAR(n.position_m.x(), 2 - 0.065, 1e-12);
  EXPECT_NEAR(n.position_m.y(), 2.0, 1e-12);
  const ControlInput fast = holonomic_control({3.0, 4.0}, l);  // clamped to 0.26
  EXPECT_NEAR(std::hypot(fast.forward_mps, fast.lateral_mps), 0.26, 1e-12);
}

TEST(Clamp, LimitsEveryComponent) {
  KinematicLimits l = alpha_limits();
  ControlInput in{3.0, 4.0, 2.0, -9.0};
  const ControlInput q = clamp_input(KinematicModel::kQuadcopter, in, l);
  EXPECT_NEAR(q.forward_mps, 0.3, 1e-12);
  EXPECT_NEAR(q.lateral_mps, 0.4, 1e-12);
  EXPECT_NEAR(q.vertical_mps, 0.5, 1e-12);
  EXPECT_NEAR(q.yaw_rate_radps, -2.5, 1e-12);
  const ControlInput d = clamp_input(KinematicModel::kDifferentialDrive, in, l);
  EXPECT_NEAR(d.forward_mps, 0.5, 1e-12);
  EXPECT_EQ(d.lateral_mps, 0.0);
}

TEST(Quadcopter, DoesNotGoUnderground) {
  RobotState s;
  s.position_m = {0, 0, 0.05};
  const RobotState n = integrate(KinematicModel::kQuadcopter, s, ControlInput{0, 0, -1.0, 0}, 0.25);
  EXPECT_EQ(n.position_m.z(), 0.0);
}

}  // namespace
}  // namespace tcf::motion

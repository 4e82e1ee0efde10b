#include "common/motion/kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "common/geometry/transforms.hpp"

namespace tcf::motion {

namespace {
constexpr double kTinySpeed = 1e-12;
}  // namespace

const char* to_string(KinematicModel model) {
  switch (model) {
    case KinematicModel::kHolonomic:
      return "holonomic";
    case KinematicModel::kQuadcopter:
      return "quadcopter";
    case KinematicModel::kDifferentialDrive:
      return "differential_drive";
  }
  return "?";
}

KinematicModel model_for(RobotType type) {
  return is_aerial(type) ? KinematicModel::kQuadcopter : KinematicModel::kDifferentialDrive;
}

KinematicLimits limits_from(const RobotTypeParams& params) {
  KinematicLimits limits;
  limits.max_speed_mps = params.max_speed_mps;
  limits.max_yaw_rate_radps = params.max_yaw_rate_radps;
  return limits;
}

double vertical_speed(double dz_m, const KinematicLimits& limits) {
  const double vv = limits.max_vertical_speed_mps;
  if (std::abs(dz_m) > vv * limits.vertical_time_s) return dz_m > 0 ? vv : -vv;  // eq. 4.12
  return dz_m / limits.vertical_time_s;
}

ControlInput quadcopter_control(const RobotState& state, const Eigen::Vector2d& v_opt_mps,
                                double goal_z_m, std::optional<double> goal_yaw_rad,
                                const KinematicLimits& limits) {
  ControlInput in;
  const double v_xy = std::min(v_opt_mps.norm(), limits.max_speed_mps);  // eq. 4.14
  const double phi_c = state.yaw_rad;
  if (v_xy > kTinySpeed) {
    const double phi_t = std::atan2(v_opt_mps.y(), v_opt_mps.x());  // eq. 4.11
    const double dphi = phi_t - phi_c;                              // eq. 4.9
    in.forward_mps = v_xy * std::cos(dphi);                         // eq. 4.15
    in.lateral_mps = v_xy * std::sin(dphi);                         // eq. 4.16
    if (!goal_yaw_rad) goal_yaw_rad = phi_t;
  }
  in.vertical_mps = vertical_speed(goal_z_m - state.position_m.z(), limits);  // eq. 4.12
  if (goal_yaw_rad) {
    const double dphi_h = *goal_yaw_rad - phi_c;                       // eq. 4.10
    in.yaw_rate_radps = limits.max_yaw_rate_radps * std::sin(dphi_h);  // eq. 4.13
  }
  return in;
}

ControlInput diff_drive_control(const RobotState& state, const Eigen::Vector2d& v_opt_mps,
                                const KinematicLimits& limits) {
  ControlInput in;
  const double v_d = std::min(v_opt_mps.norm(), limits.max_speed_mps);  // eq. 4.23
  if (v_d <= kTinySpeed) return in;
  const double phi_t = std::atan2(v_opt_mps.y(), v_opt_mps.x());   // eq. 4.21
  const double dphi = phi_t - state.yaw_rad;                       // eq. 4.22
  in.yaw_rate_radps = limits.max_yaw_rate_radps * std::sin(dphi);  // eq. 4.24
  in.forward_mps = v_d * std::cos(dphi);                           // eq. 4.25
  return in;
}

ControlInput holonomic_control(const Eigen::Vector2d& v_opt_mps, const KinematicLimits& limits) {
  ControlInput in;
  const double speed = v_opt_mps.norm();
  const double scale = speed > limits.max_speed_mps ? limits.max_speed_mps / speed : 1.0;
  in.forward_mps = v_opt_mps.x() * scale;
  in.lateral_mps = v_opt_mps.y() * scale;
  return in;
}

ControlInput clamp_input(KinematicModel model, const ControlInput& input,
                         const KinematicLimits& limits) {
  ControlInput out = input;
  const double w = limits.max_yaw_rate_radps;
  out.yaw_rate_radps = std::clamp(input.yaw_rate_radps, -w, w);
  if (model == KinematicModel::kDifferentialDrive) {
    out.forward_mps = std::clamp(input.forward_mps, -limits.max_speed_mps, limits.max_speed_mps);
    out.lateral_mps = 0.0;
    out.vertical_mps = 0.0;
    return out;
  }
  const double speed = std::hypot(input.forward_mps, input.lateral_mps);
  if (speed > limits.max_speed_mps) {
    out.forward_mps *= limits.max_speed_mps / speed;
    out.lateral_mps *= limits.max_speed_mps / speed;
  }
  if (model == KinematicModel::kQuadcopter) {
    const double vv = limits.max_vertical_speed_mps;
    out.vertical_mps = std::clamp(input.vertical_mps, -vv, vv);
  } else {
    out.vertical_mps = 0.0;
    out.yaw_rate_radps = 0.0;
  }
  return out;
}

RobotState integrate(KinematicModel model, const RobotState& state, const ControlInput& input,
                     double dt_s) {
  RobotState next = state;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw_rate = 0.0;
  switch (model) {
    case KinematicModel::kHolonomic:  // eq. A.21
      velocity << input.forward_mps, input.lateral_mps, 0.0;
      break;
    case KinematicModel::kQuadcopter: {  // eq. 4.8
      const Eigen::Vector2d xy = geometry::body_to_world_planar(
          Eigen::Vector2d(input.forward_mps, input.lateral_mps), state.yaw_rad);
      velocity << xy.x(), xy.y(), input.vertical_mps;
      yaw_rate = input.yaw_rate_radps;
      break;
    }
    case KinematicModel::kDifferentialDrive:  // eq. 4.20
      velocity << input.forward_mps * std::cos(state.yaw_rad),
          input.forward_mps * std::sin(state.yaw_rad), 0.0;
      yaw_rate = input.yaw_rate_radps;
      break;
  }
  next.position_m = state.position_m + velocity * dt_s;  // eq. A.22
  if (model == KinematicModel::kQuadcopter && next.position_m.z() < 0.0) {
    next.position_m.z() = 0.0;
    velocity.z() = (next.position_m.z() - state.position_m.z()) / dt_s;
  }
  next.yaw_rad = geometry::wrap_angle(state.yaw_rad + yaw_rate * dt_s);
  next.velocity_mps = velocity;
  next.yaw_rate_radps = yaw_rate;
  return next;
}

}  // namespace tcf::motion

#pragma once
// Kinematic models of thesis Section 4.1: the control laws that turn the planner's
// collision-free velocity v_opt into a control input v_in, and the integration of a control
// input over one time step. The sim integrates with the same functions, so the robot and the
// world agree on the model.
#include <Eigen/Core>
#include <optional>

#include "common/scenario/scenario.hpp"

namespace tcf::motion {

/// Which kinematic model moves a robot.
enum class KinematicModel {
  kHolonomic,         ///< free point in the plane, S-dot = v_opt (eq. A.21, A.22)
  kQuadcopter,        ///< eq. 4.5-4.16 (holonomic in x-y, independent z and yaw)
  kDifferentialDrive  ///< eq. 4.17-4.25 (non-holonomic: forward speed and yaw rate)
};

const char* to_string(KinematicModel model);

/// Quadcopter for aerial robot types, differential drive for ground types.
KinematicModel model_for(RobotType type);

/// Pose and velocity of one robot in the global frame.
struct RobotState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    ///< (x, y, z), m
  double yaw_rad = 0.0;                                    ///< heading phi, (-pi, pi]
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  ///< S-dot (x, y, z), m/s
  double yaw_rate_radps = 0.0;                             ///< phi-dot, rad/s
};

/// Control input v_in, in the body frame RF_r.
/// Quadcopter (eq. 4.7): forward v_x, lateral v_y, vertical v_z, yaw rate omega.
/// Differential drive (eq. 4.19): forward v and yaw rate omega; lateral and vertical are 0.
/// Holonomic point (eq. A.21): forward/lateral are the global x/y velocity.
struct ControlInput {
  double forward_mps = 0.0;     ///< v_x or v, m/s
  double lateral_mps = 0.0;     ///< v_y, m/s (quadcopter, holonomic)
  double vertical_mps = 0.0;    ///< v_z, m/s (quadcopter)
  double yaw_rate_radps = 0.0;  ///< omega, rad/s
};

/// Limits of the control laws.
struct KinematicLimits {
  double max_speed_mps = 0.26;          ///< V_max, horizontal speed bound, > 0 (Table A.2)
  double max_yaw_rate_radps = 1.82;     ///< omega_max, > 0 (Table A.2)
  double max_vertical_speed_mps = 0.5;  ///< v_v of eq. 4.12, > 0 (the thesis gives no value)
  double vertical_time_s = 1.0;         ///< Delta t_v of eq. 4.12, > 0 (no thesis value)
};

/// Limits of a robot type (Table A.2); vertical limits keep their defaults.
KinematicLimits limits_from(const RobotTypeParams& params);

/// Quadcopter control law (eq. 4.9-4.16). v_opt is the planner's global x-y velocity;
/// goal_z_m the desired height z_d; goal_yaw_rad the desired yaw phi_d (eq. 4.10); without
/// it the quadcopter turns towards its direction of travel phi_t (eq. 4.11), or holds its
/// yaw when v_opt is zero.
ControlInput quadcopter_control(const RobotState& state, const Eigen::Vector2d& v_opt_mps,
                                double goal_z_m, std::optional<double> goal_yaw_rad,
                                const KinematicLimits& limits);

/// Vertical speed by proportional control (eq. 4.12).
double vertical_speed(double dz_m, const KinematicLimits& limits);

/// Differential-drive control law (eq. 4.21-4.25): omega = omega_max sin(dphi),
/// v = v_d cos(dphi), dphi = atan2(v_opt) - phi_c. v_opt = 0 gives v = omega = 0.
ControlInput diff_drive_control(const RobotState& state, const Eigen::Vector2d& v_opt_mps,
                                const KinematicLimits& limits);

/// Holonomic point (eq. A.21): the input is v_opt itself, clamped to V_max.
ControlInput holonomic_control(const Eigen::Vector2d& v_opt_mps, const KinematicLimits& limits);

/// Clamps an input to the limits of the model (what a robot's motor controller would do).
ControlInput clamp_input(KinematicModel model, const ControlInput& input,
                         const KinematicLimits& limits);

/// One forward-Euler step S(t+dt) = S(t) + S-dot dt (eq. A.22) with S-dot from eq. 4.8
/// (quadcopter), eq. 4.20 (differential drive) or eq. A.21 (holonomic), evaluated at the
/// state at the start of the step; yaw is wrapped to (-pi, pi]. A quadcopter does not go
/// below z = 0; ground robots keep their z. The returned velocity is the S-dot applied.
RobotState integrate(KinematicModel model, const RobotState& state, const ControlInput& input,
                     double dt_s);

}  // namespace tcf::motion

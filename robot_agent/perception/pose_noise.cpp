#include "robot_agent/perception/pose_noise.hpp"

#include <cmath>

namespace tcf::perception {

BodyPose perturbed(BodyPose pose, const PoseNoise& noise, Rng& rng) {
  if (!noise.enabled()) return pose;
  for (int k = 0; k < 3; ++k) pose.position_m[k] += noise.position_m * standard_normal(rng);
  pose.roll_rad += noise.angle_rad * standard_normal(rng);
  pose.pitch_rad += noise.angle_rad * standard_normal(rng);
  pose.yaw_rad += noise.angle_rad * standard_normal(rng);
  return pose;
}

BodyPose PoseErrorProcess::believed(BodyPose truth, double time_s, Rng& rng) {
  if (!model_.enabled()) return truth;
  const double sigma_b[6] = {model_.position_bias_m,   model_.position_bias_m,
                             model_.position_bias_m,   model_.attitude_bias_rad,
                             model_.attitude_bias_rad, model_.attitude_bias_rad};
  const double a = started_ ? std::exp(-std::max(0.0, time_s - last_time_s_) / model_.bias_time_s)
                            : 0.0;  // the first frame draws the steady state
  const double drive = std::sqrt(1.0 - a * a);
  for (int k = 0; k < 6; ++k) bias_[k] = a * bias_[k] + sigma_b[k] * drive * standard_normal(rng);
  started_ = true;
  last_time_s_ = time_s;
  double white[6];
  for (int k = 0; k < 6; ++k) {
    white[k] = (k < 3 ? model_.position_white_m : model_.attitude_white_rad) * standard_normal(rng);
  }
  for (int k = 0; k < 3; ++k) truth.position_m[k] += bias_[k] + white[k];
  truth.roll_rad += bias_[3] + white[3];
  truth.pitch_rad += bias_[4] + white[4];
  truth.yaw_rad += bias_[5] + white[5];
  return truth;
}

PoseErrorModel pose_error_model(const PoseNoise& flags, const PoseErrorModel& scenario) {
  if (!flags.enabled()) return scenario;
  PoseErrorModel m;
  m.position_white_m = flags.position_m;
  m.attitude_white_rad = flags.angle_rad;
  return m;
}

}  // namespace tcf::perception

#include "robot_agent/perception/pose_noise.hpp"

namespace tcf::perception {

BodyPose perturbed(BodyPose pose, const PoseNoise& noise, Rng& rng) {
  if (!noise.enabled()) return pose;
  for (int k = 0; k < 3; ++k) pose.position_m[k] += noise.position_m * standard_normal(rng);
  pose.roll_rad += noise.angle_rad * standard_normal(rng);
  pose.pitch_rad += noise.angle_rad * standard_normal(rng);
  pose.yaw_rad += noise.angle_rad * standard_normal(rng);
  return pose;
}

}  // namespace tcf::perception

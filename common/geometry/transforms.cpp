#include "common/geometry/transforms.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tcf::geometry {

Pose6 pose_from_array(const std::array<double, 6>& xyzrpy) {
  Pose6 pose;
  for (int i = 0; i < 6; ++i) pose[i] = xyzrpy[static_cast<std::size_t>(i)];
  return pose;
}

Eigen::Matrix3d rotation_rpy(double roll_rad, double pitch_rad, double yaw_rad) {
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  Eigen::Matrix3d r;
  // eq. 4.1, element by element.
  r << cp * cy, sr * sp * cy - cr * sy, cr * sp * cy + sr * sy,  //
      cp * sy, sr * sp * sy + cr * cy, cr * sp * sy - sr * cy,   //
      -sp, sr * cp, cr * cp;
  return r;
}

Eigen::Matrix4d HT(const Pose6& pose) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = rotation_rpy(pose[3], pose[4], pose[5]);
  t.topRightCorner<3, 1>() = pose.head<3>();
  return t;
}

Eigen::Vector3d P(const Eigen::Matrix4d& transform) { return transform.topRightCorner<3, 1>(); }

Eigen::Matrix3d R(const Eigen::Matrix4d& transform) { return transform.topLeftCorner<3, 3>(); }

Eigen::Matrix4d inverse(const Eigen::Matrix4d& transform) {
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  const Eigen::Matrix3d rt = R(transform).transpose();
  inv.topLeftCorner<3, 3>() = rt;
  inv.topRightCorner<3, 1>() = -rt * P(transform);
  return inv;
}

Eigen::Matrix4d body_in_global(const Pose6& init_pose_global, const Pose6& pose_in_init) {
  return HT(init_pose_global) * HT(pose_in_init);  // eq. 4.4
}

Pose6 pose_of(const Eigen::Matrix4d& transform) {
  const Eigen::Matrix3d r = R(transform);
  Pose6 pose;
  pose.head<3>() = P(transform);
  // From eq. 4.1: r20 = -sin(pitch), r21 = sin(roll) cos(pitch), r22 = cos(roll) cos(pitch),
  // r10 = cos(pitch) sin(yaw), r00 = cos(pitch) cos(yaw).
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  pose[3] = std::atan2(r(2, 1), r(2, 2));
  pose[4] = pitch;
  pose[5] = std::atan2(r(1, 0), r(0, 0));
  return pose;
}

Eigen::Vector3d to_parent(const Eigen::Matrix4d& transform, const Eigen::Vector3d& point) {
  return R(transform) * point + P(transform);
}

Eigen::Vector3d to_child(const Eigen::Matrix4d& transform, const Eigen::Vector3d& point) {
  return R(transform).transpose() * (point - P(transform));
}

Eigen::Vector2d body_to_world_planar(const Eigen::Vector2d& body_velocity, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * body_velocity.x() - s * body_velocity.y(),
          s * body_velocity.x() + c * body_velocity.y()};
}

Eigen::Vector2d world_to_body_planar(const Eigen::Vector2d& world_velocity, double yaw_rad) {
  return body_to_world_planar(world_velocity, -yaw_rad);
}

double wrap_angle(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

}  // namespace tcf::geometry

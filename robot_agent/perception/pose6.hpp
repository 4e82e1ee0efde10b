#pragma once
// Homogeneous transform from a pose [x y z roll pitch yaw] (thesis eq. 4.1):
// R = Rz(yaw) * Ry(pitch) * Rx(roll), translation (x, y, z).
// Kept inside perception until common/geometry/transforms.hpp lands; same convention.
#include <Eigen/Geometry>
#include <array>

namespace tcf::perception {

/// HT(S) of eq. 4.1 for S = [x y z roll pitch yaw] (m, rad).
inline Eigen::Isometry3d ht_from_pose6(const std::array<double, 6>& s) {
  Eigen::Isometry3d h = Eigen::Isometry3d::Identity();
  h.linear() = (Eigen::AngleAxisd(s[5], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(s[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(s[3], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  h.translation() = Eigen::Vector3d(s[0], s[1], s[2]);
  return h;
}

/// A robot body pose in the world frame: position (m) and roll, pitch, yaw (rad).
struct BodyPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

/// ^G H_r of eq. 4.4 from a body pose.
inline Eigen::Isometry3d ht_from_body_pose(const BodyPose& pose) {
  return ht_from_pose6({pose.position_m.x(), pose.position_m.y(), pose.position_m.z(),
                        pose.roll_rad, pose.pitch_rad, pose.yaw_rad});
}

}  // namespace tcf::perception

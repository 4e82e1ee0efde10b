#pragma once
// Poses for perception: HT(S) of eq. 4.1 (common/geometry) as an Eigen isometry, and the
// body pose a camera frame is taken from.
#include <Eigen/Geometry>
#include <array>

#include "common/geometry/transforms.hpp"

namespace tcf::perception {

/// HT(S) of eq. 4.1 for S = [x y z roll pitch yaw] (m, rad), R = Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Isometry3d ht_from_pose6(const std::array<double, 6>& s) {
  return Eigen::Isometry3d(geometry::HT(geometry::pose_from_array(s)));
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

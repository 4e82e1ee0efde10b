#pragma once
// Homogeneous transforms between the global frame RF_G, a robot's initialization frame RF_L
// and its body frame RF_r (thesis Section 4.1, eq. 4.1-4.4, Figure 4.1).
//
// A pose is S = [x y z roll pitch yaw] (m, rad): roll theta about x, pitch varphi about y,
// yaw phi about z, composed as R = Rz(yaw) Ry(pitch) Rx(roll) (eq. 4.1). Frames are x
// forwards, y left, z up. All functions are pure; angles are radians.
#include <Eigen/Core>
#include <array>

namespace tcf::geometry {

/// Pose [x y z roll pitch yaw] in metres and radians (eq. 4.2, 4.3).
using Pose6 = Eigen::Matrix<double, 6, 1>;

/// Pose from the array layout used in configs (e.g. CameraConfig::body_to_link).
Pose6 pose_from_array(const std::array<double, 6>& xyzrpy);

/// Rotation R = Rz(yaw) Ry(pitch) Rx(roll), the upper-left block of eq. 4.1.
Eigen::Matrix3d rotation_rpy(double roll_rad, double pitch_rad, double yaw_rad);

/// HT(S): the homogeneous transformation to pose S (eq. 4.1).
Eigen::Matrix4d HT(const Pose6& pose);

/// P(HT): the translation part of a homogeneous transform (eq. 4.1).
Eigen::Vector3d P(const Eigen::Matrix4d& transform);

/// R(HT): the rotation part of a homogeneous transform (eq. 4.1).
Eigen::Matrix3d R(const Eigen::Matrix4d& transform);

/// Inverse of a rigid transform: [R^T, -R^T p; 0 1].
Eigen::Matrix4d inverse(const Eigen::Matrix4d& transform);

/// ^G H_r = ^G H_L ^L H_r: a robot's body pose in the global frame (eq. 4.4).
Eigen::Matrix4d body_in_global(const Pose6& init_pose_global, const Pose6& pose_in_init);

/// The pose S whose HT(S) equals `transform` (roll/pitch/yaw extracted, pitch in
/// [-pi/2, pi/2]); inverse of HT for |pitch| < pi/2.
Pose6 pose_of(const Eigen::Matrix4d& transform);

/// Point given in the frame `transform` maps to (e.g. body) expressed in the parent frame
/// (e.g. global): p_parent = R p + t.
Eigen::Vector3d to_parent(const Eigen::Matrix4d& transform, const Eigen::Vector3d& point);

/// Point given in the parent frame expressed in the frame of `transform`:
/// p_child = R^T (p - t).
Eigen::Vector3d to_child(const Eigen::Matrix4d& transform, const Eigen::Vector3d& point);

/// Planar body-frame velocity (forward v_x, lateral v_y) rotated by yaw into the global
/// frame: [v_x cos(yaw) - v_y sin(yaw), v_x sin(yaw) + v_y cos(yaw)]. This is the x-y part
/// of eq. 4.8 written consistently with the rotation of eq. 4.1 (the printed 4.8 has a sign
/// slip in the first row).
Eigen::Vector2d body_to_world_planar(const Eigen::Vector2d& body_velocity, double yaw_rad);

/// Inverse of body_to_world_planar.
Eigen::Vector2d world_to_body_planar(const Eigen::Vector2d& world_velocity, double yaw_rad);

/// Angle wrapped to (-pi, pi].
double wrap_angle(double angle_rad);

}  // namespace tcf::geometry

#pragma once
// Pinhole camera fixed to a robot body (thesis 4.3.1). Pixel coordinates follow the
// AprilTag library: origin at the top-left corner of the image, x right, y down, and
// pixel (i, j) covers [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5).
#include <Eigen/Geometry>
#include <optional>

#include "common/perception/pose6.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::perception {

/// ^r H_CI = HT(^r S_CL) * HT(^CL S_CI) (eq. A.24-A.26): body frame to camera image frame.
Eigen::Isometry3d body_to_image(const CameraConfig& camera);

/// ^G H_CI = ^G H_r * ^r H_CL * ^CL H_CI (eq. 4.37, 4.38): the camera image frame in the
/// world, given the body pose ^G H_r.
Eigen::Isometry3d camera_pose_in_world(const Eigen::Isometry3d& world_from_body,
                                       const CameraConfig& camera);
Eigen::Isometry3d camera_pose_in_world(const BodyPose& body, const CameraConfig& camera);

/// Unit direction p_poi^cam from the camera to pixel (u, v), in the image frame (eq. 4.39).
Eigen::Vector3d ray_from_pixel(const CameraConfig& camera, const Eigen::Vector2d& pixel);

/// Pixel of a world point, or nothing if it lies at or behind the image plane
/// (z_CI <= min_depth_m). `world_from_camera` is ^G H_CI.
std::optional<Eigen::Vector2d> project_to_pixel(const CameraConfig& camera,
                                                const Eigen::Isometry3d& world_from_camera,
                                                const Eigen::Vector3d& world_point,
                                                double min_depth_m = 1e-6);

/// Whether the camera's lens has any distortion (CameraConfig::distortion not all 0).
bool has_distortion(const CameraConfig& camera);

/// Where the lens puts the point whose pinhole pixel is `ideal_px` (Brown-Conrady, OpenCV's
/// model: x_d = x (1 + k1 r^2 + k2 r^4) + 2 p1 x y + p2 (r^2 + 2 x^2), y likewise, in
/// normalised coordinates x = (u - C_x) / f).
Eigen::Vector2d distort_pixel(const CameraConfig& camera, const Eigen::Vector2d& ideal_px);

/// The inverse of distort_pixel by Newton's method (to ~1e-12 px); valid where the lens does not
/// fold back (the scenario reader checks that over the image).
Eigen::Vector2d undistort_pixel(const CameraConfig& camera, const Eigen::Vector2d& distorted_px);

/// Angle between the optical axis and straight down (rad) when the body is level:
/// the camera tilt of Fig. 4.6a is pi/2 - alpha, so this is alpha.
double optical_axis_angle_from_nadir_rad(const CameraConfig& camera);

/// Angular field of view along the image's vertical axis (rad), the theta of eq. 4.27.
double vertical_fov_rad(const CameraConfig& camera);

/// Checks a camera's values (sizes > 0, focal > 0, finite numbers); throws InputError
/// naming `what`.
void validate_camera(const CameraConfig& camera, const std::string& what);

}  // namespace tcf::perception

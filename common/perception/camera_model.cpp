#include "common/perception/camera_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/core/error.hpp"

namespace tcf::perception {

Eigen::Isometry3d body_to_image(const CameraConfig& camera) {
  return ht_from_pose6(camera.body_to_link) * ht_from_pose6(camera.link_to_image);  // eq. A.26
}

Eigen::Isometry3d camera_pose_in_world(const Eigen::Isometry3d& world_from_body,
                                       const CameraConfig& camera) {
  return world_from_body * body_to_image(camera);  // eq. 4.37
}

Eigen::Isometry3d camera_pose_in_world(const BodyPose& body, const CameraConfig& camera) {
  return camera_pose_in_world(ht_from_body_pose(body), camera);
}

Eigen::Vector3d ray_from_pixel(const CameraConfig& camera, const Eigen::Vector2d& pixel) {
  // eq. 4.39
  return Eigen::Vector3d(pixel.x() - camera.cx_px, pixel.y() - camera.cy_px, camera.focal_px)
      .normalized();
}

std::optional<Eigen::Vector2d> project_to_pixel(const CameraConfig& camera,
                                                const Eigen::Isometry3d& world_from_camera,
                                                const Eigen::Vector3d& world_point,
                                                double min_depth_m) {
  const Eigen::Vector3d p = world_from_camera.inverse() * world_point;
  if (p.z() <= min_depth_m) return std::nullopt;
  return Eigen::Vector2d(camera.cx_px + camera.focal_px * p.x() / p.z(),
                         camera.cy_px + camera.focal_px * p.y() / p.z());
}

bool has_distortion(const CameraConfig& camera) {
  for (double k : camera.distortion) {
    if (k != 0.0) return true;
  }
  return false;
}

namespace {
Eigen::Vector2d distort_normalised(const std::array<double, 4>& d, const Eigen::Vector2d& p) {
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  const double radial = 1.0 + d[0] * r2 + d[1] * r2 * r2;
  return {x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x),
          y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y};
}
}  // namespace

Eigen::Vector2d distort_pixel(const CameraConfig& camera, const Eigen::Vector2d& ideal_px) {
  const Eigen::Vector2d c(camera.cx_px, camera.cy_px);
  return c +
         camera.focal_px * distort_normalised(camera.distortion, (ideal_px - c) / camera.focal_px);
}

Eigen::Vector2d undistort_pixel(const CameraConfig& camera, const Eigen::Vector2d& distorted_px) {
  const Eigen::Vector2d c(camera.cx_px, camera.cy_px);
  const Eigen::Vector2d target = (distorted_px - c) / camera.focal_px;
  const auto& d = camera.distortion;
  Eigen::Vector2d p = target;
  // Newton's method on distort(p) = target with the model's analytic Jacobian: a handful of
  // steps reach 1e-15 where the lens does not fold back.
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d residual = distort_normalised(d, p) - target;
    if (residual.norm() < 1e-15) break;
    const double x = p.x(), y = p.y(), r2 = x * x + y * y;
    const double radial = 1.0 + d[0] * r2 + d[1] * r2 * r2;
    const double dradial = 2.0 * d[0] + 4.0 * d[1] * r2;  // d(radial)/dx = dradial * x
    Eigen::Matrix2d j;
    j << radial + x * x * dradial + 2.0 * d[2] * y + 6.0 * d[3] * x,
        x * y * dradial + 2.0 * d[2] * x + 2.0 * d[3] * y,
        x * y * dradial + 2.0 * d[2] * x + 2.0 * d[3] * y,
        radial + y * y * dradial + 6.0 * d[2] * y + 2.0 * d[3] * x;
    p -= j.inverse() * residual;
  }
  return c + camera.focal_px * p;
}

double optical_axis_angle_from_nadir_rad(const CameraConfig& camera) {
  const Eigen::Vector3d axis = body_to_image(camera).linear().col(2);
  return std::acos(std::clamp(-axis.z(), -1.0, 1.0));
}

double vertical_fov_rad(const CameraConfig& camera) {
  return 2.0 * std::atan(0.5 * camera.height_px / camera.focal_px);
}

void validate_camera(const CameraConfig& camera, const std::string& what) {
  auto fail = [&](const std::string& reason) { throw InputError(what + ": " + reason); };
  if (camera.width_px <= 0 || camera.height_px <= 0) fail("image size must be > 0");
  if (!(camera.focal_px > 0.0) || !std::isfinite(camera.focal_px)) fail("focal_px must be > 0");
  if (!std::isfinite(camera.cx_px) || !std::isfinite(camera.cy_px)) {
    fail("principal point must be finite");
  }
  for (double v : camera.body_to_link) {
    if (!std::isfinite(v)) fail("body_to_link must be finite");
  }
  for (double v : camera.link_to_image) {
    if (!std::isfinite(v)) fail("link_to_image must be finite");
  }
  if (camera.period_steps < 1) fail("period_steps must be >= 1");
}

}  // namespace tcf::perception

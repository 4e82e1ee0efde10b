#include "robot_agent/perception/localization.hpp"

#include <cmath>
#include <vector>

#include "common/perception/camera_model.hpp"
#include "robot_agent/perception/calib3d.hpp"

namespace tcf::perception {

Eigen::Vector3d world_ray(const CameraConfig& camera, const Eigen::Isometry3d& world_from_camera,
                          const Eigen::Vector2d& pixel) {
  return world_from_camera.linear() * ray_from_pixel(camera, pixel);  // eq. 4.40
}

double size_based_range_m(const CameraConfig& camera, const TagDetection& detection,
                          double tag_size_m) {
  const auto& c = detection.corners_px;
  const double diagonal_px = 0.5 * ((c[0] - c[2]).norm() + (c[1] - c[3]).norm());
  const double diagonal_m = std::sqrt(2.0) * tag_size_m;
  return diagonal_m * camera.focal_px / diagonal_px;  // eq. 4.44
}

std::optional<Eigen::Vector3d> tag_center_in_camera(const CameraConfig& camera,
                                                    const TagDetection& detection,
                                                    double tag_size_m) {
  // The library's corners p[0..3] are the ideal tag's (-1, 1), (1, 1), (1, -1), (-1, -1):
  // exactly the order SOLVEPNP_IPPE_SQUARE wants. Both use the same pixel convention.
  const double h = 0.5 * tag_size_m;
  const std::vector<cv::Point3d> object = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  std::vector<cv::Point2d> image;
  for (const auto& c : detection.corners_px) image.emplace_back(c.x(), c.y());
  const cv::Matx33d k(camera.focal_px, 0, camera.cx_px, 0, camera.focal_px, camera.cy_px, 0, 0, 1);
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(object, image, k, cv::noArray(), rvec, tvec, false,
                    calib3d::kSolvePnpIppeSquare)) {
    return std::nullopt;
  }
  return Eigen::Vector3d(tvec[0], tvec[1], tvec[2]);
}

std::optional<RawObservation> localize(const CameraConfig& camera,
                                       const Eigen::Isometry3d& world_from_camera,
                                       const TagDetection& detection,
                                       const LocalizationParams& params) {
  const Eigen::Vector3d origin = world_from_camera.translation();  // ^G P_CI, eq. 4.38
  const Eigen::Vector3d dir = world_ray(camera, world_from_camera, detection.center_px);
  double k = 0.0;
  if (params.method == RangeMethod::kGroundPlane) {
    if (-dir.z() < params.min_ray_down) return std::nullopt;
    k = (params.ground_z_m - origin.z()) / dir.z();  // eq. 4.42 (plane z = ground_z_m)
  } else if (params.method == RangeMethod::kTagSize) {
    k = size_based_range_m(camera, detection, params.tag_size_m);
  }
  Eigen::Vector3d position = origin + k * dir;  // eq. 4.41, 4.43 / 4.45
  if (params.method == RangeMethod::kTagPose) {
    const auto center = tag_center_in_camera(camera, detection, params.tag_size_m);
    if (!center) return std::nullopt;
    k = center->norm();
    position = world_from_camera * *center;
  }
  if (!(k > 0.0) || k > params.max_range_m) return std::nullopt;
  RawObservation obs;
  obs.tag_id = detection.tag_id;
  obs.position_m = position;
  obs.camera_m = origin;
  obs.range_m = k;
  return obs;
}

}  // namespace tcf::perception

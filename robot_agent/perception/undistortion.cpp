#include "robot_agent/perception/undistortion.hpp"

#include <Eigen/Geometry>

#include "robot_agent/perception/calib3d.hpp"

namespace tcf::perception {

std::vector<Eigen::Vector2d> undistort_points(const CameraConfig& camera,
                                              const std::vector<Eigen::Vector2d>& distorted_px) {
  std::vector<cv::Point2d> in, out;
  for (const auto& p : distorted_px) in.emplace_back(p.x(), p.y());
  if (in.empty()) return {};
  const cv::Matx33d k(camera.focal_px, 0, camera.cx_px, 0, camera.focal_px, camera.cy_px, 0, 0, 1);
  const cv::Vec4d d(camera.distortion[0], camera.distortion[1], camera.distortion[2],
                    camera.distortion[3]);
  cv::undistortPoints(
      in, out, k, d, cv::noArray(), k,
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  std::vector<Eigen::Vector2d> result;
  result.reserve(out.size());
  for (const auto& p : out) result.emplace_back(p.x, p.y);
  return result;
}

TagDetection undistorted(const CameraConfig& camera, const TagDetection& detection) {
  TagDetection d = detection;
  const auto corners = undistort_points(
      camera, {d.corners_px[0], d.corners_px[1], d.corners_px[2], d.corners_px[3]});
  for (int k = 0; k < 4; ++k) d.corners_px[k] = corners[k];
  // Diagonals 0-2 and 1-3 as homogeneous lines; their cross product is the crossing.
  const auto h = [](const Eigen::Vector2d& p) { return Eigen::Vector3d(p.x(), p.y(), 1.0); };
  const Eigen::Vector3d crossing =
      h(corners[0]).cross(h(corners[2])).cross(h(corners[1]).cross(h(corners[3])));
  if (std::abs(crossing.z()) > 1e-12) d.center_px = crossing.head<2>() / crossing.z();
  return d;
}

}  // namespace tcf::perception

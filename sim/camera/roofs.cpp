#include "sim/camera/roofs.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/perception/camera_model.hpp"

namespace tcf::sim {
namespace {

constexpr int kShiftBits = 4;          // fillPoly's sub-pixel precision: 1/16 px
constexpr double kMaxPx = 1e6;         // far beyond any frame, small enough for int
constexpr double kBelowCameraM = 0.1;  // how far under the camera a high roof is cut
constexpr double kMinDepthM = 0.05;    // project_to_pixel's near plane

// The face's corners in fillPoly's fixed-point pixels (pixel centres at i + 0.5 in ours,
// at i in OpenCV's), or nothing if one is behind the camera.
std::optional<std::vector<cv::Point>> project_face(const CameraConfig& camera,
                                                   const Eigen::Isometry3d& world_from_camera,
                                                   const std::vector<Eigen::Vector3d>& corners) {
  std::vector<cv::Point> points;
  points.reserve(corners.size());
  for (const Eigen::Vector3d& corner : corners) {
    const auto px = perception::project_to_pixel(camera, world_from_camera, corner, kMinDepthM);
    if (!px) return std::nullopt;
    const double scale = 1 << kShiftBits;
    points.emplace_back(
        static_cast<int>(std::lround(std::clamp(px->x() - 0.5, -kMaxPx, kMaxPx) * scale)),
        static_cast<int>(std::lround(std::clamp(px->y() - 0.5, -kMaxPx, kMaxPx) * scale)));
  }
  return points;
}

void fill(cv::Mat& canvas, const std::vector<cv::Point>& points, double gray) {
  const std::vector<std::vector<cv::Point>> polygons{points};
  cv::fillPoly(canvas, polygons, cv::Scalar(std::clamp(gray, 0.0, 255.0)), cv::LINE_AA, kShiftBits);
}

}  // namespace

std::vector<Roof> roofs_of(const Environment& environment) {
  std::vector<Roof> roofs;
  for (const Obstacle& obstacle : environment.obstacles) {
    if (stands_above_ground(obstacle)) roofs.push_back({obstacle.vertices, obstacle.height_m});
  }
  return roofs;
}

void draw_roofs(cv::Mat& canvas, const CameraConfig& camera,
                const Eigen::Isometry3d& world_from_camera, const std::vector<Roof>& roofs,
                double roof_gray, double wall_gray) {
  const double ceiling_m = world_from_camera.translation().z() - kBelowCameraM;
  for (const Roof& roof : roofs) {
    const double top_m = std::min(roof.top_m.value_or(ceiling_m), ceiling_m);
    if (!(top_m > 0.0)) continue;  // the camera is on or under the roof: nothing sensible
    const std::size_t n = roof.footprint.size();
    // Walls first: the roof covers whatever of them it hides.
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = roof.footprint[i];
      const Eigen::Vector2d& b = roof.footprint[(i + 1) % n];
      const auto face = project_face(
          camera, world_from_camera,
          {{a.x(), a.y(), 0.0}, {b.x(), b.y(), 0.0}, {b.x(), b.y(), top_m}, {a.x(), a.y(), top_m}});
      if (face) fill(canvas, *face, wall_gray);
    }
    std::vector<Eigen::Vector3d> top;
    top.reserve(n);
    for (const Eigen::Vector2d& v : roof.footprint) top.emplace_back(v.x(), v.y(), top_m);
    if (const auto face = project_face(camera, world_from_camera, top)) {
      fill(canvas, *face, roof_gray);
    }
  }
}

}  // namespace tcf::sim

#pragma once
// Obstacles seen by the synthetic camera: every obstacle that stands above the
// ground (stands_above_ground) is drawn as a solid prism, its walls and then its roof at
// its height, filled grey over the ground and the tags, so a tag under a roof is hidden.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "common/geometry/polygon.hpp"
#include "common/scenario/environment.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::sim {

struct Roof {
  geometry::Polygon footprint;  ///< world frame, m
  std::optional<double> top_m;  ///< roof height, m; absent: unbounded
};

/// The roofs of the environment's physical obstacles, in scenario order.
std::vector<Roof> roofs_of(const Environment& environment);

/// Paints each roof's walls (wall_gray) and top (roof_gray) into the pinhole canvas seen
/// from `world_from_camera` (^G H_CI). An unbounded or higher roof is cut 0.1 m below the
/// camera; a face with a corner behind the camera is left out.
void draw_roofs(cv::Mat& canvas, const CameraConfig& camera,
                const Eigen::Isometry3d& world_from_camera, const std::vector<Roof>& roofs,
                double roof_gray, double wall_gray);

}  // namespace tcf::sim

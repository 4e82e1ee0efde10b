#pragma once
// Raw POI position estimates from one detection (thesis 4.3.2): the ray from the pixel
// (eq. 4.39) rotated into the world (eq. 4.40), then either intersected with the ground
// plane (eq. 4.41-4.43) or scaled by the size-based range (eq. 4.44-4.45).
#include <Eigen/Geometry>
#include <optional>

#include "common/perception/poi_estimate.hpp"
#include "common/scenario/scenario.hpp"
#include "robot_agent/perception/tag_detector.hpp"

namespace tcf::perception {

/// How the range k along the ray is found.
enum class RangeMethod {
  kGroundPlane,  ///< k = -z_CI / dz (eq. 4.42), target on the plane z = ground_z_m
  kTagSize,      ///< k = L_r f / L_p from the tag's diagonals (eq. 4.44, Fig. 4.13)
  /// Beyond the thesis: the tag's full pose from its four corners and known side length
  /// (planar PnP, IPPE); no flat-ground assumption and no foreshortening error.
  kTagPose,
};

struct LocalizationParams {
  RangeMethod method = RangeMethod::kGroundPlane;  ///< see RangeMethod
  double ground_z_m = 0.0;     ///< height of the ground plane (m), for kGroundPlane
  double tag_size_m = 0.5;     ///< L_r: black-border side length (m), kTagSize/kTagPose, > 0
  double min_ray_down = 0.05;  ///< reject rays with -dz below this (near-horizon), (0, 1]
  double max_range_m = 60.0;   ///< reject estimates farther than this from the camera, > 0
};

/// World direction p_poi^G = ^G R_CI * p_poi^cam (eq. 4.40) of a pixel.
Eigen::Vector3d world_ray(const CameraConfig& camera, const Eigen::Isometry3d& world_from_camera,
                          const Eigen::Vector2d& pixel);

/// Range k along the unit ray by eq. 4.44: L_r = sqrt(2) * side (the diagonal of
/// Fig. 4.13), L_p = mean pixel length of the two diagonals.
double size_based_range_m(const CameraConfig& camera, const TagDetection& detection,
                          double tag_size_m);

/// Tag centre in the camera image frame (m) from its corners and side length (IPPE).
std::optional<Eigen::Vector3d> tag_center_in_camera(const CameraConfig& camera,
                                                    const TagDetection& detection,
                                                    double tag_size_m);

/// Raw estimate of one detection, or nothing if the ray misses (near-horizon, too far,
/// ground behind the camera).
std::optional<RawObservation> localize(const CameraConfig& camera,
                                       const Eigen::Isometry3d& world_from_camera,
                                       const TagDetection& detection,
                                       const LocalizationParams& params);

}  // namespace tcf::perception

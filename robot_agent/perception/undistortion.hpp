#pragma once
// Undistortion of detected tags with the camera's lens calibration (the sensing model's lens): the
// detector runs on the distorted frame, as on a real camera, and the localiser works on pinhole
// pixels, so the corners are undistorted (OpenCV cv::undistortPoints) and the centre is
// recomputed from them.
#include <Eigen/Core>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "robot_agent/perception/tag_detector.hpp"

namespace tcf::perception {

/// Pinhole pixels of distorted pixels (Brown-Conrady [k1 k2 p1 p2] of camera.distortion),
/// iterated to 1e-12 (OpenCV's default 5 iterations leave ~1e-3 px at the corners of a wide
/// lens).
std::vector<Eigen::Vector2d> undistort_points(const CameraConfig& camera,
                                              const std::vector<Eigen::Vector2d>& distorted_px);

/// The detection with undistorted corners and, as centre, the intersection of the undistorted
/// quad's diagonals (the image of the square's centre under a homography).
TagDetection undistorted(const CameraConfig& camera, const TagDetection& detection);

}  // namespace tcf::perception

#pragma once
// Motion blur of a frame (the sensing model's exposure): during the exposure the camera moves from
// one pose to another, so each world point sweeps a segment of the image. The blur is the average
// of the image over that sweep: a line kernel per region, exact for a translating camera over flat
// ground and, per tag, to first order for any motion (the kernel of the tag's own centre).
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "common/scenario/scenario.hpp"

namespace tcf::sim {

/// The camera at the start and at the end of the exposure (^G H_CI of each).
struct ExposurePoses {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
};

/// How far (px, pinhole image of `camera`) `world_point` moves in the image during the
/// exposure: its pixel at the end minus its pixel at the start; zero if it is behind the
/// camera at either. For a downward camera at height h moving at v for T seconds this is
/// f v T / h: the speed times the exposure over the ground size of a pixel.
Eigen::Vector2d blur_displacement_px(const CameraConfig& camera, const ExposurePoses& exposure,
                                     const Eigen::Vector3d& world_point);

/// Normalised CV_32F line kernel of one displacement: the segment from -d/2 to d/2 about the
/// kernel's centre, sampled at the midpoints of
/// slices of at most 1/4 px and splatted bilinearly (sums to 1). Odd size,
/// 2 ceil(|d| / 2) + 3 on each side.
cv::Mat line_kernel(const Eigen::Vector2d& displacement_px);

/// Blurs `image` (CV_8UC1) in place with the kernel of `displacement_px`; nothing when the
/// displacement is under kMinBlurPx.
void blur_along(cv::Mat& image, const Eigen::Vector2d& displacement_px);

/// Displacements shorter than this (px) are not blurred (their kernel is a single tap).
inline constexpr double kMinBlurPx = 0.05;

}  // namespace tcf::sim

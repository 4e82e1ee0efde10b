#pragma once
// CameraRenderer: the sim's synthetic pinhole camera (issue: aerial observation). Renders
// the textured ground plane z = 0 as a camera at a given pose sees it, with every POI
// drawn as its tag36h11 marker of known side length at its pose (the tag's corners are
// projected and its bitmap warped onto them), as an 8-bit gray image. Optional seeded
// blur and noise.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "common/core/rng.hpp"
#include "common/perception/pose6.hpp"
#include "common/scenario/scenario.hpp"
#include "sim/camera/ground_texture.hpp"

namespace tcf::sim {

struct RenderParams {
  GroundTextureParams ground;      ///< ground texture
  std::uint64_t texture_seed = 1;  ///< seed of the ground texture
  double sky_gray = 200.0;         ///< intensity where a ray misses the ground, [0, 255]
  double tag_black_gray = 25.0;    ///< intensity of black tag cells, [0, 255]
  double tag_white_gray = 230.0;   ///< intensity of white tag cells, [0, 255]
  int supersample = 4;             ///< tag edges are rendered at this factor and averaged, 1..8
  double blur_sigma_px = 0.0;      ///< Gaussian blur of the whole frame (px), >= 0; 0 = off
  double noise_sigma_gray = 0.0;   ///< additive Gaussian noise (gray levels), >= 0; 0 = off
};

class CameraRenderer {
 public:
  /// Throws InputError for an invalid camera, std::invalid_argument for bad params, and
  /// std::out_of_range for a POI whose tag id is not in tag36h11.
  CameraRenderer(const CameraConfig& camera, std::vector<Poi> pois,
                 const RenderParams& params = {});

  /// The frame seen from `world_from_camera` (^G H_CI, eq. 4.38). `noise_rng` drives the
  /// image noise when noise_sigma_gray > 0 (required then).
  cv::Mat render(const Eigen::Isometry3d& world_from_camera, Rng* noise_rng = nullptr) const;
  /// Same, from the body pose and the camera's extrinsics (eq. 4.37).
  cv::Mat render(const perception::BodyPose& body, Rng* noise_rng = nullptr) const;

  /// Whether any part of any marker may appear in the frame seen from this pose (a corner
  /// or the centre projects inside the image).
  bool any_poi_in_view(const Eigen::Isometry3d& world_from_camera) const;

  /// Ids of the POIs whose whole marker lies inside the frame seen from this pose.
  std::vector<int> visible_pois(const Eigen::Isometry3d& world_from_camera) const;

  const CameraConfig& camera() const { return camera_; }
  const std::vector<Poi>& pois() const { return pois_; }

 private:
  void draw_ground(cv::Mat& image, const Eigen::Isometry3d& world_from_camera) const;
  void draw_tag(cv::Mat& image, const Eigen::Isometry3d& world_from_camera, std::size_t i) const;
  /// The 4 outer corners (white border included) of POI i's bitmap, world frame, in bitmap
  /// order: top-left, top-right, bottom-right, bottom-left.
  std::array<Eigen::Vector3d, 4> bitmap_corners(std::size_t i, double extent_cells) const;

  CameraConfig camera_;
  std::vector<Poi> pois_;
  RenderParams params_;
  GroundTexture ground_;
  cv::Mat tiled_texture_;         ///< ground_.tile repeated 2 x 2
  std::vector<cv::Mat> bitmaps_;  ///< CV_32FC2 (gray level, 1) per POI
};

}  // namespace tcf::sim

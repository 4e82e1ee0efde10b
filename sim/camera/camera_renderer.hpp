#pragma once
// CameraRenderer: the sim's synthetic pinhole camera (issue: aerial observation). Renders
// the textured ground plane z = 0 as a camera at a given pose sees it, with every POI
// drawn as its tag36h11 marker of known side length at its pose (the tag's corners are
// projected and its bitmap warped onto them), as an 8-bit gray image. Obstacles that stand
// above the ground (set_environment) are drawn over them as grey prisms (roofs.hpp). The sensing
// model (common/scenario/sensing.hpp) adds, in the order light meets them: motion blur over the
// exposure, the lens's distortion (camera.distortion), the exposure's gain, and seeded sensor
// noise.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "common/core/rng.hpp"
#include "common/perception/pose6.hpp"
#include "common/scenario/scenario.hpp"
#include "sim/camera/ground_texture.hpp"
#include "sim/camera/lens_map.hpp"
#include "sim/camera/motion_blur.hpp"
#include "sim/camera/roofs.hpp"

namespace tcf::sim {

struct RenderParams {
  GroundTextureParams ground;      ///< ground texture
  std::uint64_t texture_seed = 1;  ///< seed of the ground texture
  double sky_gray = 200.0;         ///< intensity where a ray misses the ground, [0, 255]
  double tag_black_gray = 25.0;    ///< intensity of black tag cells, [0, 255]
  double tag_white_gray = 230.0;   ///< intensity of white tag cells, [0, 255]
  double roof_gray = 150.0;        ///< intensity of an obstacle's roof, [0, 255]
  double wall_gray = 105.0;        ///< intensity of an obstacle's walls, [0, 255]
  int supersample = 4;             ///< tag edges are rendered at this factor and averaged, 1..8
  double blur_sigma_px = 0.0;      ///< Gaussian blur of the whole frame (px), >= 0; 0 = off
  double noise_sigma_gray = 0.0;   ///< additive Gaussian noise (gray levels), >= 0; 0 = off
  /// Exposure time (s), >= 0: the body's motion over it blurs the frame; 0 = off.
  double exposure_s = 0.0;
  /// Per-frame change of the exposure (auto-exposure hunting, light): the frame is scaled
  /// by exp(N(0, sigma)), >= 0; 0 = off.
  double exposure_gain_sigma = 0.0;
};

/// The body's velocity during the exposure (world frame), for motion blur.
struct BodyMotion {
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  double yaw_rate_radps = 0.0;
};

class CameraRenderer {
 public:
  /// Throws InputError for an invalid camera, std::invalid_argument for bad params, and
  /// std::out_of_range for a POI whose tag id is not in tag36h11.
  CameraRenderer(const CameraConfig& camera, std::vector<Poi> pois,
                 const RenderParams& params = {});

  /// The obstacles of `environment` that stand above the ground hide the tags under them
  /// in every later frame (none by default, as in an empty world).
  void set_environment(const Environment& environment) { roofs_ = roofs_of(environment); }

  /// The frame seen from `world_from_camera` (^G H_CI, eq. 4.38) at mid-exposure; blurred
  /// by the camera's motion when `exposure` is given. `noise_rng` drives the gain and the
  /// image noise when exposure_gain_sigma or noise_sigma_gray > 0 (required then).
  cv::Mat render(const Eigen::Isometry3d& world_from_camera, Rng* noise_rng = nullptr,
                 const ExposurePoses* exposure = nullptr) const;
  /// Same, from the body pose and the camera's extrinsics (eq. 4.37), and with the motion
  /// blur of `motion` over params.exposure_s.
  cv::Mat render(const perception::BodyPose& body, Rng* noise_rng = nullptr,
                 const BodyMotion& motion = {}) const;
  /// The camera at the start and the end of the exposure of a body at `body` (mid-exposure)
  /// moving with `motion`.
  ExposurePoses exposure_poses(const perception::BodyPose& body, const BodyMotion& motion) const;

  /// Whether any part of any marker may appear in the frame seen from this pose (a corner
  /// or the centre projects inside the image).
  bool any_poi_in_view(const Eigen::Isometry3d& world_from_camera) const;

  /// Ids of the POIs whose whole marker lies inside the frame seen from this pose.
  std::vector<int> visible_pois(const Eigen::Isometry3d& world_from_camera) const;

  const CameraConfig& camera() const { return camera_; }
  const RenderParams& params() const { return params_; }
  const std::vector<Poi>& pois() const { return pois_; }

 private:
  void draw_ground(cv::Mat& image, const Eigen::Isometry3d& world_from_camera) const;
  void draw_tag(cv::Mat& image, const Eigen::Isometry3d& world_from_camera, std::size_t i) const;
  /// Motion blur of the canvas: the ground by the kernel of the point on the optical axis,
  /// each tag's neighbourhood by its centre's kernel.
  void blur_motion(cv::Mat& canvas, const Eigen::Isometry3d& world_from_camera,
                   const ExposurePoses& exposure) const;
  /// The 4 outer corners (white border included) of POI i's bitmap, world frame, in bitmap
  /// order: top-left, top-right, bottom-right, bottom-left.
  std::array<Eigen::Vector3d, 4> bitmap_corners(std::size_t i, double extent_cells) const;

  CameraConfig camera_;
  LensMap lens_;  ///< the pinhole canvas (lens_.canvas()) and its distortion
  std::vector<Poi> pois_;
  RenderParams params_;
  GroundTexture ground_;
  cv::Mat tiled_texture_;         ///< ground_.tile repeated 2 x 2
  std::vector<cv::Mat> bitmaps_;  ///< CV_32FC2 (gray level, 1) per POI
  std::vector<Roof> roofs_;       ///< physical obstacles, drawn over the tags
};

}  // namespace tcf::sim

#pragma once
// AprilTag detection (tag36h11) with the apriltag library: decoded id, centre and corners
// in pixels (thesis 4.3.2). One detector per thread; not copyable.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

namespace tcf::perception {

/// Detector settings, passed to the apriltag library.
struct TagDetectorParams {
  double quad_decimate = 2.0;       ///< quad search on an image decimated by this factor, >= 1
  double quad_sigma = 0.0;          ///< Gaussian blur (px) before segmentation, >= 0 (0.8 if noisy)
  bool refine_edges = true;         ///< snap quad edges to gradients (recommended with decimation)
  double decode_sharpening = 0.25;  ///< sharpening of decoded samples, >= 0
  int max_hamming = 1;              ///< accept codes with at most this many corrected bits, 0..2
  int threads = 1;                  ///< worker threads, >= 1
};

/// One detected tag. Pixel coordinates as in camera_model.hpp.
struct TagDetection {
  int tag_id = -1;                            ///< decoded tag36h11 id
  Eigen::Vector2d center_px{0.0, 0.0};        ///< perspective-correct centre (homography)
  std::array<Eigen::Vector2d, 4> corners_px;  ///< counter-clockwise, as the library gives them
  int hamming = 0;                            ///< corrected bits
  double decision_margin = 0.0;               ///< decode quality, larger is better
};

class TagDetector {
 public:
  explicit TagDetector(const TagDetectorParams& params = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /// Detects tags in an 8-bit single-channel image (throws std::invalid_argument otherwise).
  std::vector<TagDetection> detect(const cv::Mat& gray) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcf::perception

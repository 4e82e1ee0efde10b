#pragma once
// The lens of the sim's camera (the sensing model's lens): the renderer draws the pinhole image on
// a canvas large enough to hold every ray the distorted image sees, then resamples it through the
// Brown-Conrady model (camera_model.hpp distort/undistort), so the frame shows the lens's
// distortion as a real one does. Built once per camera; without distortion it is the
// identity and costs nothing.
#include <opencv2/core.hpp>

#include "common/scenario/scenario.hpp"

namespace tcf::sim {

class LensMap {
 public:
  /// Throws std::invalid_argument when the lens needs a canvas over 3x the image per side.
  explicit LensMap(const CameraConfig& camera);

  /// The pinhole camera to draw with: the image's intrinsics (distortion 0), widened to the
  /// canvas and with the principal point shifted into it; the camera itself without distortion.
  const CameraConfig& canvas() const { return canvas_; }
  bool identity() const { return identity_; }

  /// The distorted frame (the camera's size) from a frame drawn with canvas(); the canvas
  /// itself when identity().
  cv::Mat apply(const cv::Mat& canvas_image) const;

 private:
  CameraConfig canvas_;
  bool identity_ = true;
  cv::Mat map_;  // CV_32FC2: output pixel -> canvas position (OpenCV pixel indices)
};

}  // namespace tcf::sim

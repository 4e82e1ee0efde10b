#include "sim/camera/lens_map.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "common/perception/camera_model.hpp"

namespace tcf::sim {

LensMap::LensMap(const CameraConfig& camera) : canvas_(camera) {
  canvas_.distortion = {};
  if (!perception::has_distortion(camera)) return;
  identity_ = false;
  // Pinhole position of every output pixel centre (our convention: (i + 0.5, j + 0.5)).
  cv::Mat ideal(camera.height_px, camera.width_px, CV_32FC2);
  double min_x = 0, min_y = 0, max_x = camera.width_px, max_y = camera.height_px;
  for (int j = 0; j < camera.height_px; ++j) {
    auto* row = ideal.ptr<cv::Vec2f>(j);
    for (int i = 0; i < camera.width_px; ++i) {
      const Eigen::Vector2d p = perception::undistort_pixel(camera, {i + 0.5, j + 0.5});
      row[i] = cv::Vec2f(static_cast<float>(p.x()), static_cast<float>(p.y()));
      min_x = std::min(min_x, p.x());
      min_y = std::min(min_y, p.y());
      max_x = std::max(max_x, p.x());
      max_y = std::max(max_y, p.y());
    }
  }
  // Two pixels of margin for the bilinear resampling.
  const int off_x = static_cast<int>(std::ceil(-min_x)) + 2;
  const int off_y = static_cast<int>(std::ceil(-min_y)) + 2;
  canvas_.width_px = static_cast<int>(std::ceil(max_x)) + 2 + off_x;
  canvas_.height_px = static_cast<int>(std::ceil(max_y)) + 2 + off_y;
  if (canvas_.width_px > 3 * camera.width_px || canvas_.height_px > 3 * camera.height_px) {
    throw std::invalid_argument("lens distortion too strong for the renderer");
  }
  canvas_.cx_px = camera.cx_px + off_x;
  canvas_.cy_px = camera.cy_px + off_y;
  // To OpenCV's pixel indices of the canvas (centre of pixel k at k).
  // Float maps: the fixed-point ones would move sample positions by up to 1/64 px.
  map_ = ideal + cv::Scalar(off_x - 0.5, off_y - 0.5);
}

cv::Mat LensMap::apply(const cv::Mat& canvas_image) const {
  if (identity_) return canvas_image;
  cv::Mat out;
  cv::remap(canvas_image, out, map_, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

}  // namespace tcf::sim

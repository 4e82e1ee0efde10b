#include "sim/camera/motion_blur.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/perception/camera_model.hpp"

namespace tcf::sim {

Eigen::Vector2d blur_displacement_px(const CameraConfig& camera, const ExposurePoses& exposure,
                                     const Eigen::Vector3d& world_point) {
  const auto a = perception::project_to_pixel(camera, exposure.start, world_point, 0.05);
  const auto b = perception::project_to_pixel(camera, exposure.end, world_point, 0.05);
  if (!a || !b) return Eigen::Vector2d::Zero();
  return *b - *a;
}

cv::Mat line_kernel(const Eigen::Vector2d& displacement_px) {
  const double length = displacement_px.norm();
  const int half = static_cast<int>(std::ceil(0.5 * length)) + 1;
  const int size = 2 * half + 1;
  cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
  // The exposure as a uniform sweep: samples at the midpoints of equal time slices.
  const int samples = std::max(2, static_cast<int>(std::ceil(4.0 * length)));
  for (int s = 0; s < samples; ++s) {
    const double t = (s + 0.5) / samples - 0.5;  // in (-1/2, 1/2)
    const double x = half + t * displacement_px.x(), y = half + t * displacement_px.y();
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    kernel.at<float>(y0, x0) += static_cast<float>((1 - fx) * (1 - fy));
    kernel.at<float>(y0, x0 + 1) += static_cast<float>(fx * (1 - fy));
    kernel.at<float>(y0 + 1, x0) += static_cast<float>((1 - fx) * fy);
    kernel.at<float>(y0 + 1, x0 + 1) += static_cast<float>(fx * fy);
  }
  kernel /= cv::sum(kernel)[0];
  return kernel;
}

void blur_along(cv::Mat& image, const Eigen::Vector2d& displacement_px) {
  if (displacement_px.norm() < kMinBlurPx) return;
  cv::filter2D(image, image, -1, line_kernel(displacement_px), cv::Point(-1, -1), 0,
               cv::BORDER_REPLICATE);
}

}  // namespace tcf::sim

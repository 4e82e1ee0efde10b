#include "sim/camera/preview_image.hpp"

#include <cstdint>
#include <stdexcept>

namespace tcf::sim {

cv::Mat half_resolution(const cv::Mat& mono8) {
  if (mono8.type() != CV_8UC1) throw std::invalid_argument("half_resolution: not a mono8 image");
  cv::Mat half(mono8.rows / 2, mono8.cols / 2, CV_8UC1);
  for (int y = 0; y < half.rows; ++y) {
    const std::uint8_t* top = mono8.ptr<std::uint8_t>(2 * y);
    const std::uint8_t* bottom = mono8.ptr<std::uint8_t>(2 * y + 1);
    std::uint8_t* out = half.ptr<std::uint8_t>(y);
    for (int x = 0; x < half.cols; ++x) {
      const unsigned sum = top[2 * x] + top[2 * x + 1] + bottom[2 * x] + bottom[2 * x + 1];
      out[x] = static_cast<std::uint8_t>((sum + 2) / 4);
    }
  }
  return half;
}

}  // namespace tcf::sim

#pragma once
// The camera preview (r<id>/camera/preview): a UAV frame at half resolution, for views that
// only show it (the dashboard's recording and Foxglove), so that the full 640 x 480 frame
// travels to its agent alone. A 2 x 2 box filter: exact integer arithmetic, the same bytes
// on every machine (the recording is deterministic).
#include <opencv2/core.hpp>

namespace tcf::sim {

/// `mono8` (CV_8UC1) at half its size, floor(cols / 2) x floor(rows / 2): each pixel the
/// mean of a 2 x 2 block, rounded half up ((a + b + c + d + 2) / 4). An odd last row or
/// column is dropped. Throws std::invalid_argument unless the image is CV_8UC1.
cv::Mat half_resolution(const cv::Mat& mono8);

}  // namespace tcf::sim

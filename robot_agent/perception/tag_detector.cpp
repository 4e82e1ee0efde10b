#include "robot_agent/perception/tag_detector.hpp"

#include <stdexcept>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

namespace tcf::perception {

struct TagDetector::Impl {
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
  int max_hamming = 1;
};

TagDetector::TagDetector(const TagDetectorParams& params) : impl_(std::make_unique<Impl>()) {
  if (params.quad_decimate < 1.0 || params.quad_sigma < 0.0 || params.threads < 1 ||
      params.max_hamming < 0 || params.max_hamming > 2 || params.decode_sharpening < 0.0) {
    throw std::invalid_argument("TagDetectorParams out of range");
  }
  impl_->family = tag36h11_create();
  impl_->detector = apriltag_detector_create();
  // The library precomputes its decode table for this many corrected bits.
  apriltag_detector_add_family_bits(impl_->detector, impl_->family, params.max_hamming);
  impl_->detector->quad_decimate = static_cast<float>(params.quad_decimate);
  impl_->detector->quad_sigma = static_cast<float>(params.quad_sigma);
  impl_->detector->refine_edges = params.refine_edges;
  impl_->detector->decode_sharpening = params.decode_sharpening;
  impl_->detector->nthreads = params.threads;
  impl_->max_hamming = params.max_hamming;
}

TagDetector::~TagDetector() {
  apriltag_detector_destroy(impl_->detector);
  tag36h11_destroy(impl_->family);
}

std::vector<TagDetection> TagDetector::detect(const cv::Mat& gray) const {
  if (gray.empty() || gray.type() != CV_8UC1) {
    throw std::invalid_argument("TagDetector::detect needs a non-empty CV_8UC1 image");
  }
  cv::Mat contiguous = gray.isContinuous() ? gray : gray.clone();
  image_u8_t image{contiguous.cols, contiguous.rows, static_cast<int32_t>(contiguous.step[0]),
                   contiguous.data};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &image);
  std::vector<TagDetection> out;
  out.reserve(static_cast<std::size_t>(zarray_size(found)));
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    if (det->hamming > impl_->max_hamming) continue;
    TagDetection d;
    d.tag_id = det->id;
    d.center_px = Eigen::Vector2d(det->c[0], det->c[1]);
    for (int k = 0; k < 4; ++k) d.corners_px[k] = Eigen::Vector2d(det->p[k][0], det->p[k][1]);
    d.hamming = det->hamming;
    d.decision_margin = det->decision_margin;
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  return out;
}

}  // namespace tcf::perception

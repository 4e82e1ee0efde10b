#include "sim/camera/tag_bitmap.hpp"

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

namespace tcf::sim {
namespace {

struct FamilyDeleter {
  void operator()(apriltag_family_t* f) const { tag36h11_destroy(f); }
};

const apriltag_family_t& family() {
  static const std::unique_ptr<apriltag_family_t, FamilyDeleter> f(tag36h11_create());
  return *f;
}

}  // namespace

const TagFamilyLayout& tag36h11_layout() {
  static const TagFamilyLayout layout = [] {
    const apriltag_family_t& f = family();
    return TagFamilyLayout{f.total_width, f.width_at_border, static_cast<int>(f.ncodes)};
  }();
  return layout;
}

cv::Mat tag36h11_bitmap(int tag_id) {
  const apriltag_family_t& f = family();
  if (tag_id < 0 || tag_id >= static_cast<int>(f.ncodes)) {
    throw std::out_of_range("tag36h11 has no tag id " + std::to_string(tag_id));
  }
  // Black inside the white ring: the white ring is the outermost cell row/column when the
  // border is not reversed (tag36h11), the black square is width_at_border cells across.
  cv::Mat bitmap(f.total_width, f.total_width, CV_8UC1, cv::Scalar(255));
  const int border_start = (f.total_width - f.width_at_border) / 2;
  bitmap(cv::Rect(border_start, border_start, f.width_at_border, f.width_at_border))
      .setTo(f.reversed_border ? 255 : 0);
  const std::uint64_t code = f.codes[tag_id];
  for (std::uint32_t i = 0; i < f.nbits; ++i) {
    const bool white = (code >> (f.nbits - 1 - i)) & 1u;
    bitmap.at<std::uint8_t>(border_start + static_cast<int>(f.bit_y[i]),
                            border_start + static_cast<int>(f.bit_x[i])) = white ? 255 : 0;
  }
  return bitmap;
}

}  // namespace tcf::sim

#pragma once
// tag36h11 marker bitmaps generated from the apriltag library's family codes
// (tag36h11_create()), not from image files.
#include <opencv2/core.hpp>

namespace tcf::sim {

/// Geometry of the tag36h11 family, in cells.
struct TagFamilyLayout {
  int total_width = 10;     ///< cells across the bitmap, white outer border included
  int width_at_border = 8;  ///< cells across the black border (the tag's side length)
  int codes = 0;            ///< number of codes (valid ids are 0 .. codes-1)
};

/// Layout of tag36h11 read from the library.
const TagFamilyLayout& tag36h11_layout();

/// The total_width x total_width bitmap of tag `tag_id` (CV_8UC1, 0 black, 255 white), one
/// pixel per cell, laid out as the library's detector decodes it: bit i of the nbits-bit
/// code (most significant first) is white at cell (bit_x[i], bit_y[i]) inside the black
/// border. Throws std::out_of_range for an id outside the family.
cv::Mat tag36h11_bitmap(int tag_id);

}  // namespace tcf::sim

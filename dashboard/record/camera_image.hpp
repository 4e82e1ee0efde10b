#pragma once
// UAV camera frames for Foxglove's Image panel: a mono8 frame as JPEG (libjpeg), carried as
// sensor_msgs/msg/CompressedImage in CDR (a `ros2idl` schema; as json the bytes would be
// base64, a third larger). Deterministic: the same pixels give the same bytes.
#include <cstdint>
#include <string>

namespace tcf::dash {

/// JPEG of a width x height 8-bit gray image (row-major), quality in 1..100.
std::string encode_jpeg_gray(const std::uint8_t* pixels, int width, int height, int quality);

/// The ros2idl schema of sensor_msgs/msg/CompressedImage (with std_msgs Header and
/// builtin_interfaces Time).
std::string compressed_image_schema();

/// CDR (XCDR1 little endian, with its encapsulation header) of a CompressedImage.
std::string compressed_image_cdr(std::uint64_t stamp_ns, const std::string& frame_id,
                                 const std::string& format, const std::string& data);

}  // namespace tcf::dash

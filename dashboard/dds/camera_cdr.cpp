#include "dashboard/dds/camera_cdr.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <bit>
#include <cstring>
#include <vector>

#include "common/dds/messages.hpp"
#include "dashboard/dds/cdr.hpp"

namespace tcf::dash {
namespace {

/// XCDR1 reader over the payload after the encapsulation header: offsets and alignment
/// count from the payload's start; every read checks the end first.
class Xcdr1 {
 public:
  explicit Xcdr1(std::string_view payload) : data_(payload) {}

  template <class T>
  bool read(T& value) {
    if (!align(sizeof(T)) || data_.size() - at_ < sizeof(T)) return false;
    std::memcpy(&value, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  /// uint32 length then that many bytes; the view points into the payload.
  bool bytes(std::string_view& out) {
    std::uint32_t n = 0;
    if (!read(n) || data_.size() - at_ < n) return false;
    out = data_.substr(at_, n);
    at_ += n;
    return true;
  }

 private:
  bool align(std::size_t a) {
    const std::size_t to = (at_ + a - 1) / a * a;
    if (to > data_.size()) return false;
    at_ = to;
    return true;
  }
  std::string_view data_;
  std::size_t at_ = 0;
};

}  // namespace

std::optional<CameraFrameView> camera_frame_in_place(std::string_view cdr,
                                                     std::shared_ptr<const void> owner) {
  // CDR_LE (0x0001 big-endian on the wire), options ignored; a little-endian host reads it.
  static_assert(std::endian::native == std::endian::little, "the fast path reads LE in place");
  if (cdr.size() < 4 || cdr[0] != 0 || cdr[1] != 1) return std::nullopt;
  Xcdr1 in(cdr.substr(4));
  CameraFrameView f;
  std::int32_t robot = 0, width = 0, height = 0;
  std::int64_t step = 0;
  std::string_view encoding, pixels;
  double pose[6];  // camera_pose: x, y, z, roll, pitch, yaw (not recorded)
  bool ok =
      in.read(robot) && in.read(step) && in.read(width) && in.read(height) && in.bytes(encoding);
  for (double& p : pose) ok = ok && in.read(p);
  ok = ok && in.bytes(pixels);
  // A CDR string carries its terminating NUL in its length.
  if (!ok || encoding.empty() || encoding.back() != '\0') return std::nullopt;
  f.robot_id = robot;
  f.step = step;
  f.width = width;
  f.height = height;
  f.encoding = std::string(encoding.substr(0, encoding.size() - 1));
  f.pixels = std::shared_ptr<const std::uint8_t>(
      std::move(owner), reinterpret_cast<const std::uint8_t*>(pixels.data()));
  f.pixel_bytes = pixels.size();
  return f;
}

std::optional<CameraFrameView> camera_frame_decoded(std::string_view cdr) {
  tcf_msg_CameraFrame sample{};
  const dds_topic_descriptor_t* descriptor = dds::MessageTraits<tcf_msg_CameraFrame>::descriptor();
  if (!deserialise_cdr(cdr, descriptor, &sample)) return std::nullopt;
  CameraFrameView f;
  f.robot_id = sample.robot_id;
  f.step = sample.step;
  f.width = sample.width;
  f.height = sample.height;
  f.encoding = sample.encoding != nullptr ? sample.encoding : "";
  auto pixels = std::make_shared<std::vector<std::uint8_t>>(
      sample.pixels._buffer, sample.pixels._buffer + sample.pixels._length);
  f.pixel_bytes = pixels->size();
  f.pixels = std::shared_ptr<const std::uint8_t>(pixels, pixels->data());
  dds_stream_free_sample(&sample, descriptor->m_ops);
  return f;
}

bool is_mono8_frame(const CameraFrameView& frame) {
  return frame.encoding == "mono8" && frame.width > 0 && frame.height > 0 &&
         frame.pixel_bytes ==
             static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height);
}

}  // namespace tcf::dash

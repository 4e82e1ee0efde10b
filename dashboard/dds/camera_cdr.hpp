#pragma once
// A UAV camera frame (tcf::msg::CameraFrame) read where it lies in its serialised CDR, so
// the recording dashboard hands the pixels on without deserialising them (a 640 x 480 frame
// is 300 KB: Cyclone's copy into a sample, then the encoder's own, were a quarter of the
// recording dashboard's CPU). The fast path reads XCDR1 little endian, what TCF's own
// writers send; any other encoding goes through Cyclone's validating deserialiser.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace tcf::dash {

/// The fields the recording keeps: who, which step, the size and encoding, the pixels.
struct CameraFrameView {
  int robot_id = 0;
  long long step = 0;
  int width = 0, height = 0;
  std::string encoding;
  /// Row-major pixel bytes; whoever holds this pointer keeps them alive (a received
  /// sample's serialised data, or a decoded copy).
  std::shared_ptr<const std::uint8_t> pixels;
  std::size_t pixel_bytes = 0;
};

/// Reads `cdr` (with its 4-byte encapsulation header); the pixels stay in `cdr`'s memory,
/// kept alive by `owner`. nullopt when it is not XCDR1 little endian or a length runs past
/// the end.
std::optional<CameraFrameView> camera_frame_in_place(std::string_view cdr,
                                                     std::shared_ptr<const void> owner);

/// Any encoding: decoded by Cyclone (every length checked), the pixels copied. nullopt when
/// malformed.
std::optional<CameraFrameView> camera_frame_decoded(std::string_view cdr);

/// A mono8 frame whose pixel count is width x height: what the recorder encodes.
bool is_mono8_frame(const CameraFrameView& frame);

}  // namespace tcf::dash

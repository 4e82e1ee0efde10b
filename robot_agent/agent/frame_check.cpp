#include "robot_agent/agent/frame_check.hpp"

#include <cstring>

#include "common/dds/finite.hpp"

namespace tcf::agent {

std::optional<std::string> check_camera_frame(const tcf_msg_CameraFrame& frame,
                                              const FrameExpectation& expected) {
  if (frame.robot_id != expected.robot_id) return std::string("addressed to another robot");
  if (frame.encoding == nullptr || std::strcmp(frame.encoding, "mono8") != 0) {
    return std::string("encoding is not mono8");
  }
  if (frame.width != expected.width_px || frame.height != expected.height_px) {
    return std::string("image size differs from the camera's");
  }
  // Both sizes equal the camera's (> 0, a few thousand at most): the product cannot overflow.
  if (frame.pixels._length !=
          static_cast<std::uint32_t>(frame.width) * static_cast<std::uint32_t>(frame.height) ||
      (frame.pixels._length > 0 && frame.pixels._buffer == nullptr)) {
    return std::string("pixel count is not width * height");
  }
  if (!dds::finite(frame.camera_pose)) return std::string("non-finite camera pose");
  return std::nullopt;
}

}  // namespace tcf::agent

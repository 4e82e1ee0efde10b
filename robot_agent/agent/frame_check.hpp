#pragma once
// Validation of one r<i>/camera/image sample, pure (no DDS call) so that libFuzzer drives
// it: a frame for this robot, of its camera's size, mono8, with as many pixels as width x
// height and a finite body pose (the agent localises tags from it, eq. 4.37).
#include <optional>
#include <string>

#include "idl/perception.h"

namespace tcf::agent {

/// What the agent expects of a frame: its robot id and its camera's image size.
struct FrameExpectation {
  int robot_id = 0;
  int width_px = 640;   ///< > 0
  int height_px = 480;  ///< > 0
};

/// Why the frame is rejected, or nullopt when it is valid.
std::optional<std::string> check_camera_frame(const tcf_msg_CameraFrame& frame,
                                              const FrameExpectation& expected);

}  // namespace tcf::agent

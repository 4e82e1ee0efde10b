// check_camera_frame: a valid 4 x 3 frame, and one case per rejection reason.
#include "robot_agent/agent/frame_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "common/dds/sequence.hpp"

namespace tcf::agent {
namespace {

struct Frame {
  std::vector<std::uint8_t> pixels = std::vector<std::uint8_t>(12, 7);
  tcf_msg_CameraFrame msg{};
  Frame() {
    msg.robot_id = 2;
    msg.width = 4;
    msg.height = 3;
    msg.encoding = const_cast<char*>("mono8");
    msg.camera_pose.z = 2.0;
    dds::borrow(msg.pixels, pixels);
  }
};

const FrameExpectation kCamera{2, 4, 3};

TEST(FrameCheck, ValidFrameIsAccepted) {
  Frame f;
  EXPECT_EQ(check_camera_frame(f.msg, kCamera).value_or(""), "");
}

TEST(FrameCheck, EachMalformedFieldIsNamed) {
  const std::vector<std::pair<std::function<void(tcf_msg_CameraFrame&)>, std::string>> cases = {
      {[](auto& m) { m.robot_id = 3; }, "addressed to another robot"},
      {[](auto& m) { m.encoding = const_cast<char*>("rgb8"); }, "encoding is not mono8"},
      {[](auto& m) { m.encoding = nullptr; }, "encoding is not mono8"},
      {[](auto& m) { m.width = 640; }, "image size differs from the camera's"},
      {[](auto& m) { m.height = -3; }, "image size differs from the camera's"},
      {[](auto& m) { m.pixels._length = 11; }, "pixel count is not width * height"},
      {[](auto& m) { m.camera_pose.yaw = NAN; }, "non-finite camera pose"},
      {[](auto& m) { m.camera_pose.x = INFINITY; }, "non-finite camera pose"}};
  for (const auto& [mutate, reason] : cases) {
    Frame f;
    mutate(f.msg);
    EXPECT_EQ(check_camera_frame(f.msg, kCamera).value_or("accepted"), reason);
  }
}

}  // namespace
}  // namespace tcf::agent

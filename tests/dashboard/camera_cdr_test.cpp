// Camera frames read in place from their CDR (dashboard/dds/camera_cdr.hpp): the fields
// and pixels of a frame serialised by Cyclone itself, the same through the validating
// decoder; every truncation is refused, not read past; XCDR2 takes the decoder.
#include "dashboard/dds/camera_cdr.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "dashboard/dds/cdr.hpp"

namespace tcf::dash {
namespace {

std::string frame_cdr(std::vector<std::uint8_t>& pixels, const char* encoding) {
  tcf_msg_CameraFrame f{};
  f.robot_id = 7;
  f.step = 123456789012LL;
  f.width = 4;
  f.height = 3;
  f.encoding = const_cast<char*>(encoding);
  f.camera_pose.x = 1.5;
  f.camera_pose.yaw = -0.5;
  f.pixels._buffer = pixels.data();
  f.pixels._length = static_cast<std::uint32_t>(pixels.size());
  f.pixels._maximum = f.pixels._length;
  return to_cdr(f);
}

std::vector<std::uint8_t> ramp(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(17 * i + 3);
  return v;
}

void expect_frame(const CameraFrameView& f, const std::vector<std::uint8_t>& pixels) {
  EXPECT_EQ(f.robot_id, 7);
  EXPECT_EQ(f.step, 123456789012LL);
  EXPECT_EQ(f.width, 4);
  EXPECT_EQ(f.height, 3);
  EXPECT_EQ(f.encoding, "mono8");
  ASSERT_EQ(f.pixel_bytes, pixels.size());
  EXPECT_EQ(std::memcmp(f.pixels.get(), pixels.data(), pixels.size()), 0);
  EXPECT_TRUE(is_mono8_frame(f));
}

TEST(CameraCdr, InPlaceReadsCycloneSerialisedFrame) {
  auto pixels = ramp(12);
  const std::string cdr = frame_cdr(pixels, "mono8");
  auto owner = std::make_shared<std::string>(cdr);
  const auto f = camera_frame_in_place(*owner, owner);
  ASSERT_TRUE(f.has_value());
  expect_frame(*f, pixels);
  // The pixels point into the serialised bytes (no copy) and keep them alive.
  EXPECT_GE(reinterpret_cast<const char*>(f->pixels.get()), owner->data());
  EXPECT_LT(reinterpret_cast<const char*>(f->pixels.get()), owner->data() + owner->size());
  EXPECT_EQ(owner.use_count(), 2);
}

TEST(CameraCdr, DecodedEqualsInPlace) {
  auto pixels = ramp(12);
  const auto f = camera_frame_decoded(frame_cdr(pixels, "mono8"));
  ASSERT_TRUE(f.has_value());
  expect_frame(*f, pixels);
}

TEST(CameraCdr, EveryTruncationIsRefused) {
  auto pixels = ramp(12);
  const std::string cdr = frame_cdr(pixels, "mono8");
  for (std::size_t n = 0; n < cdr.size(); ++n) {
    const std::string cut = cdr.substr(0, n);
    EXPECT_FALSE(camera_frame_in_place(cut, nullptr).has_value()) << n << " bytes";
    EXPECT_FALSE(camera_frame_decoded(cut).has_value()) << n << " bytes";
  }
}

TEST(CameraCdr, WrongSizeOrEncodingIsNotMono8) {
  auto pixels = ramp(11);  // 4 x 3 needs 12
  const std::string short_frame = frame_cdr(pixels, "mono8");
  auto f = camera_frame_in_place(short_frame, nullptr);
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(is_mono8_frame(*f));
  auto full = ramp(12);
  const std::string rgb = frame_cdr(full, "rgb8");
  f = camera_frame_in_place(rgb, nullptr);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->encoding, "rgb8");
  EXPECT_FALSE(is_mono8_frame(*f));
}

TEST(CameraCdr, BigEndianHeaderTakesTheDecoder) {
  auto pixels = ramp(12);
  std::string cdr = frame_cdr(pixels, "mono8");
  cdr[1] = 0;  // CDR_BE: the payload would be read byte-swapped, so not in place
  EXPECT_FALSE(camera_frame_in_place(cdr, nullptr).has_value());
}

}  // namespace
}  // namespace tcf::dash

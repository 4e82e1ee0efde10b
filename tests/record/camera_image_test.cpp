// Camera frames for MCAP: the CompressedImage CDR layout by hand (XCDR1, 4-byte alignment
// after the encapsulation header), and JPEG output that names the frame's size.
#include "dashboard/record/camera_image.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace tcf::dash {
namespace {

TEST(CompressedImageCdr, LayoutByHand) {
  const std::string cdr = compressed_image_cdr(1'500'000'000ull, "r1", "jpeg", "ab");
  const std::string expected(
      "\x00\x01\x00\x00"          // CDR_LE
      "\x01\x00\x00\x00"          // sec 1
      "\x00\x65\xCD\x1D"          // nanosec 500000000
      "\x03\x00\x00\x00r1\x00"    // frame_id "r1" with NUL
      "\x00"                      // pad to 16
      "\x05\x00\x00\x00jpeg\x00"  // format
      "\x00\x00\x00"              // pad to 28
      "\x02\x00\x00\x00"
      "ab",
      38);
  EXPECT_EQ(cdr, expected);
}

TEST(CompressedImageSchema, RootTypeFirst) {
  const std::string schema = compressed_image_schema();
  EXPECT_EQ(schema.rfind("module sensor_msgs {\nmodule msg {\nstruct CompressedImage {", 0), 0u);
  EXPECT_NE(schema.find("struct Header"), std::string::npos);
  EXPECT_NE(schema.find("struct Time"), std::string::npos);
}

TEST(EncodeJpegGray, WholeFileWithTheFrameSize) {
  const int width = 40, height = 24;
  std::vector<std::uint8_t> pixels(width * height);
  for (int i = 0; i < width * height; ++i) pixels[i] = static_cast<std::uint8_t>(i * 7);
  const std::string jpeg = encode_jpeg_gray(pixels.data(), width, height, 50);
  ASSERT_GT(jpeg.size(), 100u);
  EXPECT_EQ(static_cast<unsigned char>(jpeg[0]), 0xFF);
  EXPECT_EQ(static_cast<unsigned char>(jpeg[1]), 0xD8);  // SOI
  EXPECT_EQ(static_cast<unsigned char>(jpeg[jpeg.size() - 2]), 0xFF);
  EXPECT_EQ(static_cast<unsigned char>(jpeg.back()), 0xD9);  // EOI
  // Baseline SOF0: length, precision 8, height, width (big endian), 1 component.
  const auto sof = jpeg.find("\xFF\xC0");
  ASSERT_NE(sof, std::string::npos);
  auto be16 = [&](std::size_t at) {
    return static_cast<unsigned char>(jpeg[at]) * 256 + static_cast<unsigned char>(jpeg[at + 1]);
  };
  EXPECT_EQ(static_cast<unsigned char>(jpeg[sof + 4]), 8);
  EXPECT_EQ(be16(sof + 5), height);
  EXPECT_EQ(be16(sof + 7), width);
  EXPECT_EQ(static_cast<unsigned char>(jpeg[sof + 9]), 1);
  EXPECT_EQ(encode_jpeg_gray(pixels.data(), width, height, 50), jpeg);  // deterministic
  EXPECT_LT(encode_jpeg_gray(pixels.data(), width, height, 10).size(), jpeg.size());
}

}  // namespace
}  // namespace tcf::dash

// The camera preview's 2 x 2 box filter, on hand-computed blocks.
#include "sim/camera/preview_image.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tcf::sim {
namespace {

TEST(PreviewImage, EachPixelIsItsBlocksMeanRoundedHalfUp) {
  // Blocks: {0,0,0,1} -> 1/4 -> 0; {0,0,1,1} -> 2/4 -> 1 (half up); {10,20,30,40} -> 25;
  // {255 x 4} -> 255 (no overflow); {1,2,2,2} -> 7/4 = 1.75 -> 2; {0,0,0,2} -> 0.5 -> 1.
  const std::uint8_t pixels[4][6] = {
      {0, 0, 0, 0, 10, 20},
      {0, 1, 1, 1, 30, 40},
      {255, 255, 1, 2, 0, 0},
      {255, 255, 2, 2, 0, 2},
  };
  const cv::Mat image(4, 6, CV_8UC1, const_cast<std::uint8_t*>(&pixels[0][0]));
  const cv::Mat half = half_resolution(image);
  ASSERT_EQ(half.rows, 2);
  ASSERT_EQ(half.cols, 3);
  EXPECT_EQ(half.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(half.at<std::uint8_t>(0, 1), 1);
  EXPECT_EQ(half.at<std::uint8_t>(0, 2), 25);
  EXPECT_EQ(half.at<std::uint8_t>(1, 0), 255);
  EXPECT_EQ(half.at<std::uint8_t>(1, 1), 2);
  EXPECT_EQ(half.at<std::uint8_t>(1, 2), 1);
  EXPECT_TRUE(half.isContinuous());
}

TEST(PreviewImage, OddLastRowAndColumnAreDroppedAndFullFramesHalve) {
  cv::Mat odd(5, 7, CV_8UC1, cv::Scalar(9));
  odd.row(4).setTo(200);  // dropped: would raise the last row's mean
  odd.col(6).setTo(200);
  const cv::Mat half = half_resolution(odd);
  ASSERT_EQ(half.rows, 2);
  ASSERT_EQ(half.cols, 3);
  EXPECT_EQ(cv::countNonZero(half != 9), 0);
  const cv::Mat frame(480, 640, CV_8UC1, cv::Scalar(77));
  const cv::Mat preview = half_resolution(frame);
  EXPECT_EQ(preview.cols, 320);
  EXPECT_EQ(preview.rows, 240);
  EXPECT_EQ(cv::countNonZero(preview != 77), 0);
}

TEST(PreviewImage, OnlyMono8) {
  EXPECT_THROW(half_resolution(cv::Mat(4, 4, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(half_resolution(cv::Mat(4, 4, CV_16UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace tcf::sim

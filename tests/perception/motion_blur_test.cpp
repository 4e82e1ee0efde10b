// Motion blur of the sim's camera: the sweep of a point during the exposure and its line kernel.
#include "sim/camera/motion_blur.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/perception/camera_model.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "tests/perception/test_cameras.hpp"

namespace tcf::sim {
namespace {

using perception::BodyPose;

TEST(MotionBlur, KernelLengthIsSpeedTimesExposureOverPixelSize) {
  // Camera 2 m above the ground (body at 2.05 m), f = 320 px: a pixel covers 2 / 320 m, so
  // 0.5 m/s for 8 ms sweeps 0.004 m = 0.64 px.
  const CameraConfig c = perception::testing::down_camera();
  RenderParams rp;
  rp.exposure_s = 0.008;
  const CameraRenderer renderer(c, {}, rp);
  const BodyPose body{{0.0, 0.0, 2.05}, 0.0, 0.0, 0.0};
  const ExposurePoses e = renderer.exposure_poses(body, {{0.5, 0.0, 0.0}, 0.0});
  const Eigen::Vector2d d = blur_displacement_px(c, e, {0.3, -0.2, 0.0});
  EXPECT_NEAR(d.norm(), 0.5 * 0.008 / (2.0 / 320.0), 1e-9);
  // Flying forward sweeps the ground along the image's columns only (the image's y axis is
  // the body's x axis for this camera).
  EXPECT_NEAR(std::abs(d.y()), 0.64, 1e-9);
  EXPECT_NEAR(d.x(), 0.0, 1e-9);
  // Yawing at 2 rad/s: a point r px from the axis moves r * omega * T (here 160 px).
  const ExposurePoses yaw = renderer.exposure_poses(body, {{0.0, 0.0, 0.0}, 2.0});
  const Eigen::Vector3d point =
      perception::camera_pose_in_world(body, c) * Eigen::Vector3d(160.0 / 320.0 * 2.0, 0.0, 2.0);
  EXPECT_NEAR(blur_displacement_px(c, yaw, point).norm(), 160.0 * 2.0 * 0.008, 1e-3);
}

TEST(MotionBlur, LineKernelSumsToOneWithTheSegmentsSpread) {
  // A uniform segment of length L has variance L^2 / 12 along it, plus the bilinear splat's
  // own f (1 - f) <= 1/4 px^2; across it nothing for an axis-aligned sweep.
  const double length = 6.0;
  const cv::Mat k = line_kernel({length, 0.0});
  EXPECT_EQ(k.rows % 2, 1);
  EXPECT_NEAR(cv::sum(k)[0], 1.0, 1e-6);
  const int c = k.cols / 2;
  double mean = 0, var = 0, across = 0;
  for (int y = 0; y < k.rows; ++y) {
    for (int x = 0; x < k.cols; ++x) {
      mean += k.at<float>(y, x) * (x - c);
      var += k.at<float>(y, x) * (x - c) * (x - c);
      across += k.at<float>(y, x) * (y - c) * (y - c);
    }
  }
  EXPECT_NEAR(mean, 0.0, 1e-6);
  EXPECT_GE(var, length * length / 12.0 - 0.01);
  EXPECT_LE(var, length * length / 12.0 + 0.25);
  EXPECT_NEAR(across, 0.0, 1e-9);
}

TEST(MotionBlur, FastYawSmearsTheTagsEdgesHoverDoesNot) {
  // The gradient energy of a tag falls when the UAV yaws fast during a 8 ms exposure.
  const CameraConfig c = perception::testing::down_camera();
  RenderParams rp;
  rp.exposure_s = 0.008;
  const CameraRenderer renderer(c, {{1, 3, {0.6, 0.3, 0.0}, 0.4, 0.0}}, rp);
  const BodyPose body{{0.0, 0.0, 2.05}, 0.0, 0.0, 0.0};
  auto sharpness = [&](const BodyMotion& m) {
    cv::Mat img = renderer.render(body, nullptr, m), gx;
    cv::Sobel(img, gx, CV_32F, 1, 0);
    return cv::norm(gx);
  };
  const double still = sharpness({}), yawing = sharpness({{0, 0, 0}, 2.5});
  EXPECT_LT(yawing, 0.8 * still);
}

}  // namespace
}  // namespace tcf::sim

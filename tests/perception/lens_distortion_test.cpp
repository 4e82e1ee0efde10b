// The lens of the sensing model: Brown-Conrady distortion, its inverse (ours and OpenCV's), the
// sim's distorted frames, and the localiser's undistortion.
#include <gtest/gtest.h>

#include "common/perception/camera_model.hpp"
#include "robot_agent/perception/poi_localizer.hpp"
#include "robot_agent/perception/undistortion.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "tests/perception/test_cameras.hpp"

namespace tcf::perception {
namespace {

CameraConfig lens_camera() {
  CameraConfig c = testing::down_camera();
  c.distortion = SensingModel{}.lens;
  return c;
}

TEST(LensDistortion, HandCheckedPoint) {
  // f = 320, c = (320, 240); pixel (480, 240) is x = 0.5, y = 0: r^2 = 0.25, so
  // x_d = 0.5 (1 + k1 0.25 + k2 0.0625) + p2 (0.25 + 0.5) with k1 -0.25, k2 0.07, p2 -0.0005.
  const CameraConfig c = lens_camera();
  const double xd = 0.5 * (1 - 0.25 * 0.25 + 0.07 * 0.0625) - 0.0005 * 0.75;
  const double yd = 0.001 * 0.25;  // p1 (r^2 + 2 y^2)
  const Eigen::Vector2d d = distort_pixel(c, {480.0, 240.0});
  EXPECT_NEAR(d.x(), 320.0 + 320.0 * xd, 1e-9);
  EXPECT_NEAR(d.y(), 240.0 + 320.0 * yd, 1e-9);
}

TEST(LensDistortion, DistortedThenUndistortedReturnsWithinAMicroPixel) {
  const CameraConfig c = lens_camera();
  std::vector<Eigen::Vector2d> ideal, distorted;
  for (double u = -40; u <= 680; u += 40) {
    for (double v = -30; v <= 510; v += 30) {
      ideal.emplace_back(u, v);
      distorted.push_back(distort_pixel(c, {u, v}));
    }
  }
  const std::vector<Eigen::Vector2d> cv_back = undistort_points(c, distorted);
  double worst_ours = 0, worst_cv = 0;
  for (std::size_t i = 0; i < ideal.size(); ++i) {
    worst_ours = std::max(worst_ours, (undistort_pixel(c, distorted[i]) - ideal[i]).norm());
    worst_cv = std::max(worst_cv, (cv_back[i] - ideal[i]).norm());
  }
  EXPECT_LT(worst_ours, 1e-6);
  EXPECT_LT(worst_cv, 1e-6);
  // The corner moves a lot: the lens matters (|d - u| of pixel (0, 0) is tens of pixels).
  EXPECT_GT((distort_pixel(c, {0.0, 0.0}) - Eigen::Vector2d(0.0, 0.0)).norm(), 30.0);
}

TEST(LensDistortion, UndistortingTheDetectionRemovesTheLensError) {
  // A tag near the image corner, where the lens shifts it most: localised within 1 cm with
  // undistortion, and off by far more without it.
  const CameraConfig c = lens_camera();
  const Poi poi{1, 5, {1.1, -0.8, 0.0}, 0.4, 0.2};
  const BodyPose body{{0.0, 0.0, 2.05}, 0.0, 0.0, 0.0};  // camera at 2 m
  sim::RenderParams rp;
  const sim::CameraRenderer renderer(c, {poi}, rp);
  const cv::Mat frame = renderer.render(body);
  double error[2] = {0, 0};
  for (const bool undistort : {true, false}) {
    PoiLocalizerParams params;
    params.undistort = undistort;
    PoiLocalizer localizer(c, params);
    const auto seen = localizer.process(frame, body);
    ASSERT_EQ(seen.size(), 1u) << undistort;
    error[undistort ? 0 : 1] = (seen[0].position_m - poi.position).head<2>().norm();
  }
  EXPECT_LT(error[0], 0.01);
  EXPECT_GT(error[1], 0.1);
}

}  // namespace
}  // namespace tcf::perception

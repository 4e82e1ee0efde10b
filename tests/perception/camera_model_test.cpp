// Camera geometry: eq. 4.36-4.39, A.24-A.26, projection / back-projection round trip.
#include "common/perception/camera_model.hpp"

#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "robot_agent/perception/localization.hpp"
#include "tests/perception/test_cameras.hpp"

namespace tcf::perception {
namespace {

using testing::down_camera;
using testing::kPi;
using testing::rb5_camera;

TEST(CameraModel, Rb5TrackingCameraLooks45DegreesDownAndForward) {
  // ^rH_CI = HT(A.24) HT(A.25): optical axis z_CI = (cos 45, 0, -sin 45) in the body,
  // image x = body -y (right), image y = forward-down, origin (0.087, 0, -0.001).
  const Eigen::Isometry3d h = body_to_image(rb5_camera());
  const double s = std::sqrt(0.5);
  EXPECT_TRUE(h.linear().col(2).isApprox(Eigen::Vector3d(s, 0, -s), 1e-12));
  EXPECT_TRUE(h.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  EXPECT_TRUE(h.linear().col(1).isApprox(Eigen::Vector3d(-s, 0, -s), 1e-12));
  EXPECT_TRUE(h.translation().isApprox(Eigen::Vector3d(0.087, 0, -0.001), 1e-12));
  EXPECT_NEAR(optical_axis_angle_from_nadir_rad(rb5_camera()), kPi / 4, 1e-12);
  EXPECT_NEAR(optical_axis_angle_from_nadir_rad(down_camera()), 0.0, 1e-7);
}

TEST(CameraModel, CameraPoseComposesBodyPoseAndExtrinsics) {
  // eq. 4.37: UAV at (1, 2, 3) with yaw 90 deg: the RB5 camera sits 0.087 m along +y.
  BodyPose body;
  body.position_m = {1.0, 2.0, 3.0};
  body.yaw_rad = kPi / 2;
  const Eigen::Isometry3d cam = camera_pose_in_world(body, rb5_camera());
  EXPECT_TRUE(cam.translation().isApprox(Eigen::Vector3d(1.0, 2.087, 2.999), 1e-12));
  const double s = std::sqrt(0.5);
  EXPECT_TRUE(cam.linear().col(2).isApprox(Eigen::Vector3d(0, s, -s), 1e-12));
}

TEST(CameraModel, RayFromPixelIsEquation439) {
  const CameraConfig c = down_camera();
  const Eigen::Vector3d d = ray_from_pixel(c, {320.0 + 30.0, 240.0 - 40.0});
  EXPECT_TRUE(d.isApprox(Eigen::Vector3d(30, -40, 320).normalized(), 1e-15));
  EXPECT_NEAR(d.norm(), 1.0, 1e-15);
}

TEST(CameraModel, StraightDownCameraSeesTheGroundPointBelowAtThePrincipalPoint) {
  BodyPose body;
  body.position_m = {4.0, -1.0, 2.05};
  const Eigen::Isometry3d cam = camera_pose_in_world(body, down_camera());
  const auto px = project_to_pixel(down_camera(), cam, {4.0, -1.0, 0.0});
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), 320.0, 1e-9);
  EXPECT_NEAR(px->y(), 240.0, 1e-9);
  // 1 m forward (+x, yaw 0) appears f * 1 / 2 = 160 px up the image; 1 m left, 160 px left.
  const auto fwd = project_to_pixel(down_camera(), cam, {5.0, -1.0, 0.0});
  const auto left = project_to_pixel(down_camera(), cam, {4.0, 0.0, 0.0});
  EXPECT_NEAR(fwd->y(), 80.0, 1e-9);
  EXPECT_NEAR(left->x(), 160.0, 1e-9);
}

TEST(CameraModel, ProjectionAndBackProjectionRoundTrip) {
  // Pixel -> ray (4.39, 4.40) -> ground point (4.43) -> pixel, for both cameras and
  // several poses; and ground point -> pixel -> ground point.
  for (const CameraConfig& c : {down_camera(), rb5_camera()}) {
    for (double yaw : {0.0, 0.7, -2.5}) {
      BodyPose body;
      body.position_m = {1.5, -0.5, 1.7};
      body.yaw_rad = yaw;
      body.roll_rad = 0.05;
      body.pitch_rad = 0.08;  // slightly nose down: every pixel sees the ground
      const Eigen::Isometry3d cam = camera_pose_in_world(body, c);
      for (double u : {0.5, 100.0, 320.0, 639.5}) {
        for (double v : {0.5, 240.0, 479.5}) {
          TagDetection d;
          d.center_px = {u, v};
          const auto obs = localize(c, cam, d, LocalizationParams{});
          ASSERT_TRUE(obs) << u << " " << v;
          EXPECT_NEAR(obs->position_m.z(), 0.0, 1e-12);
          const auto back = project_to_pixel(c, cam, obs->position_m);
          ASSERT_TRUE(back);
          EXPECT_NEAR(back->x(), u, 1e-8);
          EXPECT_NEAR(back->y(), v, 1e-8);
          // And the other way: the ground point re-localises to itself.
          d.center_px = *back;
          const auto again = localize(c, cam, d, LocalizationParams{});
          EXPECT_LT((again->position_m - obs->position_m).norm(), 1e-9);
        }
      }
    }
  }
}

TEST(CameraModel, PointsBehindTheCameraDoNotProject) {
  const Eigen::Isometry3d cam = camera_pose_in_world(BodyPose{{0, 0, 2}, 0, 0, 0}, down_camera());
  EXPECT_FALSE(project_to_pixel(down_camera(), cam, {0, 0, 5}));
}

TEST(CameraModel, InvalidCameraIsRejected) {
  CameraConfig c = down_camera();
  c.focal_px = 0.0;
  EXPECT_THROW(validate_camera(c, "cam"), InputError);
}

}  // namespace
}  // namespace tcf::perception

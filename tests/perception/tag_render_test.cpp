// Marker bitmaps from the family codes, and single tags rendered at known poses detected
// and localised within 1 cm from a straight-down and the 45 deg RB5 camera.
#include <gtest/gtest.h>

#include <cstdlib>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

#include "common/perception/camera_model.hpp"
#include "robot_agent/perception/poi_localizer.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "sim/camera/tag_bitmap.hpp"
#include "tests/perception/test_cameras.hpp"

namespace tcf::perception {
namespace {

using testing::down_camera;
using testing::kPi;
using testing::rb5_camera;

TEST(TagBitmap, MatchesTheLibrarysOwnRendering) {
  // apriltag_to_image() draws a code the library's way; ours must be identical.
  apriltag_family_t* family = tag36h11_create();
  for (int id : {0, 1, 7, 42, 300, 586}) {
    image_u8_t* ref = apriltag_to_image(family, id);
    const cv::Mat ours = sim::tag36h11_bitmap(id);
    ASSERT_EQ(ours.cols, ref->width);
    ASSERT_EQ(ours.rows, ref->height);
    for (int r = 0; r < ref->height; ++r) {
      for (int c = 0; c < ref->width; ++c) {
        EXPECT_EQ(ours.at<std::uint8_t>(r, c), ref->buf[r * ref->stride + c]) << id;
      }
    }
    free(ref->buf);  // image_u8_destroy is not exported by the shared library
    free(ref);
  }
  tag36h11_destroy(family);
  EXPECT_EQ(sim::tag36h11_layout().codes, 587);
  EXPECT_EQ(sim::tag36h11_layout().width_at_border, 8);
  EXPECT_THROW(sim::tag36h11_bitmap(587), std::out_of_range);
}

struct SingleTagCase {
  CameraConfig camera;
  BodyPose body;
  Poi poi;
};

void expect_localised(const SingleTagCase& c, RangeMethod method, double tolerance_m) {
  const sim::CameraRenderer renderer(c.camera, {c.poi});
  const Eigen::Isometry3d cam = camera_pose_in_world(c.body, c.camera);
  ASSERT_EQ(renderer.visible_pois(cam), std::vector<int>{c.poi.id});
  PoiLocalizerParams params;
  params.localization.method = method;
  params.localization.tag_size_m = c.poi.size_m;
  PoiLocalizer localizer(c.camera, params);
  const auto obs = localizer.process(renderer.render(cam), cam);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].tag_id, c.poi.tag_id);
  EXPECT_LT((obs[0].position_m - c.poi.position).norm(), tolerance_m)
      << obs[0].position_m.transpose();
}

TEST(SingleTag, StraightDownCameraLocalisesWithin1cm) {
  for (double yaw : {0.0, 0.4, 2.0}) {
    SingleTagCase c{down_camera(), BodyPose{{0.3, -0.2, 2.5}, 0, 0, yaw},
                    Poi{1, 17, {1.05, 0.4, 0.0}, 0.5, 0.9}};
    expect_localised(c, RangeMethod::kGroundPlane, 0.01);  // eq. 4.43
    expect_localised(c, RangeMethod::kTagPose, 0.01);
  }
}

TEST(SingleTag, TiltedRb5CameraLocalisesWithin1cm) {
  // RB5 camera at 1 m, tag 1 m ahead of the camera on the ground (r = h tan 45 deg).
  for (double tag_yaw : {0.0, 1.0, -2.2}) {
    SingleTagCase c{rb5_camera(), BodyPose{{-1.087, 0.1, 1.001}, 0, 0, 0.0},
                    Poi{2, 5, {0.0, 0.05, 0.0}, 0.2, tag_yaw}};
    expect_localised(c, RangeMethod::kGroundPlane, 0.01);
    expect_localised(c, RangeMethod::kTagPose, 0.01);
  }
}

TEST(SingleTag, SizeBasedRangeIsExactOnlyForAFrontoParallelTag) {
  // eq. 4.44-4.45: a tag centred under a straight-down camera is parallel to the image
  // plane, so L_p = f L_r / k and the estimate is good (no flat-ground assumption).
  SingleTagCase centred{down_camera(), BodyPose{{0.0, 0.0, 2.05}, 0, 0, 0},
                        Poi{3, 9, {0.0, 0.0, 0.0}, 0.5, 0.3}};
  expect_localised(centred, RangeMethod::kTagSize, 0.01);
  // Seen at 45 deg the tag is foreshortened, L_p shrinks and eq. 4.44 overestimates k.
  SingleTagCase tilted{rb5_camera(), BodyPose{{-1.087, 0.0, 1.001}, 0, 0, 0},
                       Poi{4, 9, {0.0, 0.0, 0.0}, 0.2, 0.0}};
  const sim::CameraRenderer renderer(tilted.camera, {tilted.poi});
  const Eigen::Isometry3d cam = camera_pose_in_world(tilted.body, tilted.camera);
  PoiLocalizerParams params;
  params.localization.method = RangeMethod::kTagSize;
  params.localization.tag_size_m = 0.2;
  PoiLocalizer localizer(tilted.camera, params);
  const auto obs = localizer.process(renderer.render(cam), cam);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_GT(obs[0].range_m, std::sqrt(2.0) * 1.05);  // true range is sqrt(2) m
}

TEST(Renderer, SameSeedSameNoisyFrame) {
  sim::RenderParams rp;
  rp.noise_sigma_gray = 6.0;
  rp.blur_sigma_px = 0.7;
  const sim::CameraRenderer renderer(down_camera(), {Poi{1, 3, {0, 0, 0}, 0.5, 0}}, rp);
  const Eigen::Isometry3d cam = camera_pose_in_world(BodyPose{{0, 0, 2}, 0, 0, 0}, down_camera());
  Rng a(5), b(5), c(6);
  const cv::Mat fa = renderer.render(cam, &a), fb = renderer.render(cam, &b);
  const cv::Mat fc = renderer.render(cam, &c);
  EXPECT_EQ(cv::norm(fa, fb, cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(fa, fc, cv::NORM_L1), 0.0);
  EXPECT_EQ(fa.type(), CV_8UC1);
  EXPECT_EQ(fa.cols, 640);
  EXPECT_EQ(fa.rows, 480);
  EXPECT_THROW(renderer.render(cam), std::invalid_argument);  // noise needs an Rng
}

TEST(Renderer, EmptyGroundHasNoDetections) {
  const sim::CameraRenderer renderer(rb5_camera(), {});
  PoiLocalizer localizer(rb5_camera());
  for (double yaw : {0.0, 1.0, 2.0, 3.0}) {
    const Eigen::Isometry3d cam =
        camera_pose_in_world(BodyPose{{yaw, 0, 1.0}, 0, 0, yaw}, rb5_camera());
    EXPECT_TRUE(localizer.process(renderer.render(cam), cam).empty());
  }
}

}  // namespace
}  // namespace tcf::perception

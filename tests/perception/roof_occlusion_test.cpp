// The synthetic camera draws obstacles standing above the ground: a tag under a
// roof is not found; the same frame without the roof, with the roof beside the tag, or with
// only a no-fly zone or a flat flower bed over it finds it.
#include <gtest/gtest.h>

#include "common/perception/camera_model.hpp"
#include "robot_agent/perception/poi_localizer.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "tests/perception/test_cameras.hpp"

namespace tcf::perception {
namespace {

// A straight-down camera 4 m up over a 0.5 m tag at the origin (about 40 px wide).
const BodyPose kBody{{0.0, 0.0, 4.0}, 0, 0, 0.3};
const Poi kTag{1, 17, {0.0, 0.0, 0.0}, 0.5, 0.2};

Obstacle square(double x0, double x1, Blocks blocks, std::optional<double> height_m) {
  Obstacle o;
  o.vertices = {{x0, -1.0}, {x1, -1.0}, {x1, 1.0}, {x0, 1.0}};
  o.blocks = blocks;
  o.height_m = height_m;
  return o;
}

std::size_t tags_found(const std::vector<Obstacle>& obstacles) {
  const CameraConfig camera = testing::down_camera();
  sim::CameraRenderer renderer(camera, {kTag});
  Environment environment;
  environment.obstacles = obstacles;
  renderer.set_environment(environment);
  const Eigen::Isometry3d pose = camera_pose_in_world(kBody, camera);
  PoiLocalizerParams params;
  params.localization.tag_size_m = kTag.size_m;
  PoiLocalizer localizer(camera, params);
  return localizer.process(renderer.render(pose), pose).size();
}

TEST(RoofOcclusion, ATagUnderARoofIsNotFound) {
  ASSERT_EQ(tags_found({}), 1u);
  EXPECT_EQ(tags_found({square(-1.0, 1.0, Blocks::kAll, 2.0)}), 0u);           // a 2 m shed
  EXPECT_EQ(tags_found({square(-1.0, 1.0, Blocks::kAll, std::nullopt)}), 0u);  // unbounded
  EXPECT_EQ(tags_found({square(-1.0, 1.0, Blocks::kGround, 0.5)}), 0u);        // a 0.5 m crate
}

TEST(RoofOcclusion, OnlyWhatCoversTheTagHidesIt) {
  EXPECT_EQ(tags_found({square(1.5, 2.5, Blocks::kAll, 2.0)}), 1u);  // beside the tag
  // Not physical, or flat: drawn nowhere in the frame.
  EXPECT_EQ(tags_found({square(-1.0, 1.0, Blocks::kAerial, 3.0)}), 1u);           // no-fly zone
  EXPECT_EQ(tags_found({square(-1.0, 1.0, Blocks::kGround, std::nullopt)}), 1u);  // flower bed
  EXPECT_EQ(tags_found({square(-1.0, 1.0, Blocks::kAll, 0.0)}), 1u);  // a 0 m line on the ground
}

TEST(RoofOcclusion, RoofIsGreyAtItsHeight) {
  // Seen straight down, a 2 m roof 1.95 m below a 320 px lens spans 2 m * 320 / 1.95 px:
  // the frame's centre is roof grey, a pixel beyond the roof's image is ground.
  const CameraConfig camera = testing::down_camera();
  sim::RenderParams params;
  params.roof_gray = 140.0;
  sim::CameraRenderer renderer(camera, {}, params);
  Environment environment;
  environment.obstacles = {square(-1.0, 1.0, Blocks::kAll, 2.0)};
  renderer.set_environment(environment);
  const BodyPose straight{{0.0, 0.0, 4.0}, 0, 0, 0.0};
  const cv::Mat frame = renderer.render(camera_pose_in_world(straight, camera));
  EXPECT_EQ(frame.at<std::uint8_t>(240, 320), 140);
  const double half_px = 1.0 * camera.focal_px / (4.0 - 0.05 - 2.0);  // 164 px
  EXPECT_EQ(frame.at<std::uint8_t>(240, static_cast<int>(320 + half_px - 3)), 140);
  EXPECT_NE(frame.at<std::uint8_t>(240, static_cast<int>(320 + half_px + 3)), 140);
}

}  // namespace
}  // namespace tcf::perception

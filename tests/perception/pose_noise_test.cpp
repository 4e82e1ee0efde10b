// The pose error model of the localiser (robot_agent/perception/pose_noise.hpp).
#include "robot_agent/perception/pose_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tcf::perception {
namespace {

TEST(PoseNoise, OffLeavesThePoseAndTheGeneratorUntouched) {
  Rng rng(5), untouched(5);
  const BodyPose pose{{1.0, 2.0, 3.0}, 0.1, 0.2, 0.3};
  const BodyPose out = perturbed(pose, PoseNoise{}, rng);
  EXPECT_EQ(out.position_m, pose.position_m);
  EXPECT_EQ(out.yaw_rad, pose.yaw_rad);
  EXPECT_EQ(rng(), untouched());  // no draw was taken
}

TEST(PoseNoise, ErrorsHaveTheGivenStandardDeviationAndNoBias) {
  Rng rng(42);
  const PoseNoise noise{0.05, 0.02};
  const int n = 20000;
  double sum_x = 0.0, sq_x = 0.0, sq_z = 0.0, sq_yaw = 0.0;
  for (int i = 0; i < n; ++i) {
    const BodyPose p = perturbed(BodyPose{}, noise, rng);
    sum_x += p.position_m.x();
    sq_x += p.position_m.x() * p.position_m.x();
    sq_z += p.position_m.z() * p.position_m.z();
    sq_yaw += p.yaw_rad * p.yaw_rad;
  }
  // Standard error of a sample standard deviation: sigma / sqrt(2 n) = 0.5 %; allow 3 %.
  EXPECT_NEAR(std::sqrt(sq_x / n), 0.05, 0.0015);
  EXPECT_NEAR(std::sqrt(sq_z / n), 0.05, 0.0015);
  EXPECT_NEAR(std::sqrt(sq_yaw / n), 0.02, 0.0006);
  EXPECT_NEAR(sum_x / n, 0.0, 0.002);  // 5 standard errors of the mean
}

TEST(PoseNoise, SameSeedSameDraws) {
  Rng a(9), b(9);
  const PoseNoise noise{0.1, 0.01};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(perturbed(BodyPose{}, noise, a).position_m,
              perturbed(BodyPose{}, noise, b).position_m);
  }
}

}  // namespace
}  // namespace tcf::perception

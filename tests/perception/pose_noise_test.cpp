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

namespace tcf::perception {
namespace {

// The VIO-like model: bias b_k = a b_{k-1} + sigma_b sqrt(1 - a^2) n_k, a = exp(-dt / tau).
TEST(PoseErrorProcess, OffDrawsNothing) {
  Rng rng(5), untouched(5);
  PoseErrorProcess off{PoseErrorModel{}};
  const BodyPose pose{{1.0, 2.0, 3.0}, 0.1, 0.2, 0.3};
  EXPECT_EQ(off.believed(pose, 0.0, rng).position_m, pose.position_m);
  EXPECT_EQ(rng(), untouched());
}

TEST(PoseErrorProcess, BiasKeepsItsVarianceAndDecorrelatesOverTau) {
  // 4000 seeded UAVs, each with its own process: the bias at t = 0 and t = tau has the
  // steady-state sigma_b, and corr(b(0), b(tau)) = exp(-1) = 0.368 (here sampled in 10 steps
  // of tau / 10, which composes to the same a^10 = exp(-1)).
  PoseErrorModel m;
  m.position_bias_m = 0.03;
  m.attitude_bias_rad = 0.004;
  m.bias_time_s = 20.0;
  const int n = 4000;
  double s0 = 0, s1 = 0, s01 = 0, yaw_sq = 0;
  for (int i = 0; i < n; ++i) {
    Rng rng(1000 + i);
    PoseErrorProcess p(m);
    p.believed(BodyPose{}, 0.0, rng);
    const double b0 = p.bias()[0];
    for (int k = 1; k <= 10; ++k) p.believed(BodyPose{}, 2.0 * k, rng);
    const double b1 = p.bias()[0];
    s0 += b0 * b0;
    s1 += b1 * b1;
    s01 += b0 * b1;
    yaw_sq += p.bias()[5] * p.bias()[5];
  }
  // Sample sigma within 3 standard errors (sigma / sqrt(2 n) = 1.1 %).
  EXPECT_NEAR(std::sqrt(s0 / n), 0.03, 0.001);
  EXPECT_NEAR(std::sqrt(s1 / n), 0.03, 0.001);
  EXPECT_NEAR(std::sqrt(yaw_sq / n), 0.004, 0.00014);
  // Correlation within 3 standard errors ((1 - rho^2) / sqrt(n) = 0.014).
  EXPECT_NEAR(s01 / std::sqrt(s0 * s1), std::exp(-1.0), 0.045);
}

TEST(PoseErrorProcess, BiasDriftsSlowlyWhileWhiteNoiseDoesNot) {
  // Frames 0.5 s apart with tau = 30 s: the bias moves by sigma_b sqrt(2 (1 - a)) = 0.18
  // sigma_b per frame; the believed pose minus the bias is the white noise sigma_w.
  PoseErrorModel m;
  m.position_white_m = 0.005;
  m.position_bias_m = 0.025;
  m.bias_time_s = 30.0;
  Rng rng(77);
  PoseErrorProcess p(m);
  const int n = 20000;
  double step_sq = 0, white_sq = 0, previous = 0;
  for (int k = 0; k < n; ++k) {
    const BodyPose b = p.believed(BodyPose{}, 0.5 * k, rng);
    if (k > 0) step_sq += (p.bias()[1] - previous) * (p.bias()[1] - previous);
    previous = p.bias()[1];
    white_sq += std::pow(b.position_m.y() - p.bias()[1], 2);
  }
  const double a = std::exp(-0.5 / 30.0);
  EXPECT_NEAR(std::sqrt(step_sq / (n - 1)), 0.025 * std::sqrt(2.0 * (1.0 - a)), 0.0002);
  EXPECT_NEAR(std::sqrt(white_sq / n), 0.005, 0.00015);
}

TEST(PoseErrorProcess, TheAgentsFlagsReplaceTheScenariosModel) {
  const PoseErrorModel scenario = SensingModel{}.pose;
  EXPECT_EQ(pose_error_model(PoseNoise{}, scenario), scenario);
  const PoseErrorModel flags = pose_error_model(PoseNoise{0.05, 0.02}, scenario);
  EXPECT_EQ(flags.position_white_m, 0.05);
  EXPECT_EQ(flags.attitude_white_rad, 0.02);
  EXPECT_EQ(flags.position_bias_m, 0.0);
}

}  // namespace
}  // namespace tcf::perception

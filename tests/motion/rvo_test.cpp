// The thesis's sampled RVO (Appendix A3.2): cone test, time to collision and the selection
// rules A.15 / A.16, against hand-computed values and brute force over the same candidates.
#include "robot_agent/motion/rvo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace tcf::motion {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector2d polar(double speed, double angle) {
  return {speed * std::cos(angle), speed * std::sin(angle)};
}

// Candidates of eq. A.9 as RvoParams describes them (plus the ideal velocity).
std::vector<Eigen::Vector2d> candidates(const Eigen::Vector2d& ideal, double vmax,
                                        const RvoParams& p) {
  std::vector<Eigen::Vector2d> c;
  if (p.include_ideal)
    c.push_back(ideal.norm() > vmax ? Eigen::Vector2d(ideal.normalized() * vmax) : ideal);
  for (int m = 0; m <= p.speed_steps; ++m) {
    const double speed = p.min_speed_mps + (vmax - p.min_speed_mps) * m / p.speed_steps;
    if (speed <= 0) {
      c.emplace_back(0, 0);
      continue;
    }
    for (int h = 0; h * p.angle_step_rad < 2 * kPi - 1e-12; ++h)
      c.push_back(polar(speed, h * p.angle_step_rad));
  }
  return c;
}

TEST(Rvo, ConeBoundariesFollowEquationA7) {
  // Neighbour 1 m ahead, 2R = 0.5: theta_R = asin(0.5) = 30 degrees (eq. A.7).
  const RvoNeighbor k{{1.0, 0.0}, {0.0, 0.0}, 0.5};
  EXPECT_TRUE(in_rvo(polar(0.2, 29.0 * kPi / 180), k));
  EXPECT_FALSE(in_rvo(polar(0.2, 31.0 * kPi / 180), k));
  EXPECT_TRUE(in_rvo(polar(0.2, -29.0 * kPi / 180), k));
  EXPECT_FALSE(in_rvo({-0.2, 0.0}, k));  // moving away
  // The apex shifts the cone (A.12): with apex (0, 0.1), v = (0.2, 0.1) points straight at k.
  const RvoNeighbor shifted{{1.0, 0.0}, {0.0, 0.1}, 0.5};
  EXPECT_TRUE(in_rvo({0.2, 0.1}, shifted));
  EXPECT_FALSE(in_rvo({0.2, 0.0}, {{1.0, 0.0}, {0.0, 0.2}, 0.5}));  // d = (0.2, -0.2): 45 deg
  // Standing still relative to the apex: safe unless already overlapping.
  EXPECT_FALSE(in_rvo({0.0, 0.0}, k));
  EXPECT_TRUE(in_rvo({0.0, 0.0}, {{0.3, 0.0}, {0.0, 0.0}, 0.5}));
}

TEST(Rvo, TimeToCollisionEquationA18) {
  const RvoNeighbor k{{2.0, 0.0}, {0.0, 0.0}, 1.0};
  EXPECT_NEAR(time_to_collision({1.0, 0.0}, k), 1.0, 1e-12);  // (2 - 1) / 1
  EXPECT_NEAR(time_to_collision({0.5, 0.0}, k), 2.0, 1e-12);
  // 20 degrees off the centre line: |d cos phi1| - |2R cos phi2|, sin phi2 = d sin phi1 / 2R.
  const double a = 20.0 * kPi / 180;
  const double expect = 2 * std::cos(a) - std::sqrt(1 - 4 * std::sin(a) * std::sin(a));
  EXPECT_NEAR(time_to_collision(polar(1.0, a), k), expect, 1e-12);
  EXPECT_NEAR(time_to_collision({1.0, 0.0}, {{0.5, 0.0}, {0, 0}, 1.0}), 1e-6, 1e-15);  // overlap
}

TEST(Rvo, FreeRobotTakesTheIdealVelocity) {
  const RvoParams p;
  const RvoResult r = rvo_velocity({0.2, -0.1}, 0.26, {}, p);
  EXPECT_TRUE(r.suitable);
  EXPECT_NEAR(r.velocity_mps.x(), 0.2, 1e-15);
  EXPECT_NEAR(r.velocity_mps.y(), -0.1, 1e-15);
  RvoParams sampled_only = p;
  sampled_only.include_ideal = false;
  // v_id = (0.26, 0) is the sample M = V_max, phi = 0 itself.
  const RvoResult s = rvo_velocity({0.26, 0.0}, 0.26, {}, sampled_only);
  EXPECT_NEAR(s.velocity_mps.x(), 0.26, 1e-15);
  EXPECT_NEAR(s.velocity_mps.y(), 0.0, 1e-15);
}

TEST(Rvo, PicksTheSuitableCandidateClosestToIdeal) {
  // Head-on neighbour (A.15): brute force over the same candidate set.
  const RvoParams p;
  const Eigen::Vector2d ideal(0.26, 0.0);
  const std::vector<RvoNeighbor> ks{{{1.0, 0.05}, {0.0, 0.0}, 0.42},
                                    {{0.4, -0.9}, {0.05, 0.1}, 0.42}};
  const RvoResult r = rvo_velocity(ideal, 0.26, ks, p);
  ASSERT_TRUE(r.suitable);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& v : candidates(ideal, 0.26, p)) {
    bool ok = true;
    for (const auto& k : ks) ok = ok && !in_rvo(v, k);
    if (ok) best = std::min(best, (v - ideal).norm());
  }
  for (const auto& k : ks) EXPECT_FALSE(in_rvo(r.velocity_mps, k));
  EXPECT_NEAR((r.velocity_mps - ideal).norm(), best, 1e-15);
  EXPECT_GT(best, 0.0);  // the ideal velocity itself was unsuitable
}

TEST(Rvo, FallbackMinimisesVelocitySelectionFactor) {
  // Eight robots closing in from all sides: no candidate is collision-free (A.16-A.20).
  RvoParams p;
  p.include_ideal = false;
  std::vector<RvoNeighbor> ks;
  for (int j = 0; j < 8; ++j) {
    const Eigen::Vector2d dir = polar(1.0, j * kPi / 4);
    ks.push_back({0.6 * dir, -0.13 * dir, 0.42});  // apex 0.5 (v_i + v_k) with v_i = 0
  }
  const Eigen::Vector2d ideal(0.26, 0.0);
  const auto cands = candidates(ideal, 0.26, p);
  double best_vsf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_v;
  for (const auto& v : cands) {
    double tc = std::numeric_limits<double>::infinity();
    for (const auto& k : ks) {
      if (in_rvo(v, k)) tc = std::min(tc, time_to_collision(v, k));
    }
    ASSERT_LT(tc, std::numeric_limits<double>::infinity()) << "a candidate is suitable";
    const double vsf = p.collision_weight_m / tc + (v - ideal).norm();  // eq. A.17
    if (vsf < best_vsf) {
      best_vsf = vsf;
      best_v = v;
    }
  }
  const RvoResult r = rvo_velocity(ideal, 0.26, ks, p);
  EXPECT_FALSE(r.suitable);
  EXPECT_NEAR(r.velocity_mps.x(), best_v.x(), 1e-15);
  EXPECT_NEAR(r.velocity_mps.y(), best_v.y(), 1e-15);
}

}  // namespace
}  // namespace tcf::motion

// ORCA's linear programs and half-planes against hand-computed cases and the ORCA guarantee.
#include "robot_agent/motion/linear_program.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/core/rng.hpp"
#include "robot_agent/motion/orca.hpp"

namespace tcf::motion {
namespace {

// Half-plane v.x <= c (permitted side to the left of direction (0, 1) through (c, 0)).
HalfPlane x_at_most(double c) { return {{c, 0.0}, {0.0, 1.0}}; }
// Half-plane v.y <= c.
HalfPlane y_at_most(double c) { return {{0.0, c}, {-1.0, 0.0}}; }
// Half-plane v.x >= c.
HalfPlane x_at_least(double c) { return {{c, 0.0}, {0.0, -1.0}}; }

double violation(const HalfPlane& h, const Eigen::Vector2d& v) {
  return det2(h.direction, h.point - v);
}

TEST(LinearProgram, DiscOnlyClampsToMaxSpeed) {
  std::vector<HalfPlane> scratch;
  const Eigen::Vector2d v = solve_velocity({}, 0, 1.0, {3.0, 4.0}, 0.0, scratch);
  EXPECT_NEAR(v.x(), 0.6, 1e-12);
  EXPECT_NEAR(v.y(), 0.8, 1e-12);
}

TEST(LinearProgram, ClosestPointOfTwoHalfPlanes) {
  std::vector<HalfPlane> scratch;
  const std::vector<HalfPlane> lines{x_at_most(0.5), y_at_most(-0.2)};
  const Eigen::Vector2d v = solve_velocity(lines, 0, 2.0, {1.0, 1.0}, 0.0, scratch);
  EXPECT_NEAR(v.x(), 0.5, 1e-12);
  EXPECT_NEAR(v.y(), -0.2, 1e-12);
  EXPECT_LE(violation(lines[0], v), 1e-12);
}

TEST(LinearProgram, InfeasibleFallsBackToLeastViolation) {
  // v.x <= -1 and v.x >= 1 cannot both hold: the 3-D program balances them at v.x = 0,
  // violating each by exactly 1.
  std::vector<HalfPlane> scratch;
  const std::vector<HalfPlane> lines{x_at_most(-1.0), x_at_least(1.0)};
  Eigen::Vector2d v;
  EXPECT_EQ(solve_lp2(lines, 2.0, {0.3, 0.0}, false, v), 1u);
  v = solve_velocity(lines, 0, 2.0, {0.3, 0.0}, 0.0, scratch);
  EXPECT_NEAR(v.x(), 0.0, 1e-9);
  EXPECT_NEAR(violation(lines[0], v), 1.0, 1e-9);
  EXPECT_NEAR(violation(lines[1], v), 1.0, 1e-9);
}

TEST(LinearProgram, HardHalfPlanesAreKeptInTheFallback) {
  // Hard: v.x <= -1. Soft: v.x >= 1. The fallback keeps the hard one exactly.
  std::vector<HalfPlane> scratch;
  const std::vector<HalfPlane> lines{x_at_most(-1.0), x_at_least(1.0)};
  const Eigen::Vector2d v = solve_velocity(lines, 1, 2.0, {0.0, 0.0}, 0.0, scratch);
  EXPECT_LE(violation(lines[0], v), 1e-9);
  EXPECT_NEAR(v.x(), -1.0, 1e-9);
}

TEST(Orca, HeadOnHalfPlaneHandComputed) {
  // p = (10, 0), v_i = (1, 0), v_j = (-1, 0), r = 3, tau = 10: w = (2,0) - (1,0) = (1,0) lies
  // on the axis, so the right leg is taken: d = (-0.1 sqrt(91), 0.3), u = (v.d) d - v =
  // (-0.18, -0.06 sqrt(91)); the line passes through v_i + u / 2.
  OrcaNeighbor nb{{10.0, 0.0}, {2.0, 0.0}, 3.0, 0.5};
  const HalfPlane h = orca_half_plane(nb, {1.0, 0.0}, 0.1, 4.0);
  const double s91 = std::sqrt(91.0);
  EXPECT_NEAR(h.direction.x(), -0.1 * s91, 1e-12);
  EXPECT_NEAR(h.direction.y(), 0.3, 1e-12);
  EXPECT_NEAR(h.point.x(), 1.0 - 0.09, 1e-12);
  EXPECT_NEAR(h.point.y(), -0.03 * s91, 1e-12);
}

TEST(Orca, CutOffCircleHandComputed) {
  // p = (10, 0), relative velocity 0, r = 3, tau = 10: the cut-off disc is centred at (1, 0)
  // with radius 0.3; v = 0 is 1 from its centre, so u = (0.3 - 1) (-1, 0) = (0.7, 0).
  OrcaNeighbor nb{{10.0, 0.0}, {0.0, 0.0}, 3.0, 0.5};
  const HalfPlane h = orca_half_plane(nb, {0.0, 0.0}, 0.1, 4.0);
  EXPECT_NEAR(h.point.x(), 0.35, 1e-12);
  EXPECT_NEAR(h.point.y(), 0.0, 1e-12);
  EXPECT_NEAR(h.direction.x(), 0.0, 1e-12);
  EXPECT_NEAR(h.direction.y(), 1.0, 1e-12);  // permitted: v.x <= 0.35
}

// Minimum distance over [0, tau] of two discs moving with constant velocities.
double min_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double tau) {
  const double t = std::clamp(-p.dot(v) / std::max(v.squaredNorm(), 1e-300), 0.0, tau);
  return (p + v * t).norm();
}

TEST(Orca, ReciprocalHalfPlanesGuaranteeNoCollisionWithinTau) {
  // Property: whatever velocities two agents pick inside their own ORCA half-planes, they
  // stay at least r apart for tau (seeded random cases).
  Rng rng(2024);
  const double r = 1.0, tau = 5.0;
  int checked = 0;
  for (int c = 0; c < 2000; ++c) {
    const Eigen::Vector2d pi(0, 0);
    const Eigen::Vector2d pj(6 * uniform01(rng) - 3, 6 * uniform01(rng) - 3);
    if ((pj - pi).norm() <= r + 1e-3) continue;
    const Eigen::Vector2d vi(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1);
    const Eigen::Vector2d vj(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1);
    const HalfPlane hi = orca_half_plane({pj - pi, vi - vj, r, 0.5}, vi, 1 / tau, 4.0);
    const HalfPlane hj = orca_half_plane({pi - pj, vj - vi, r, 0.5}, vj, 1 / tau, 4.0);
    const Eigen::Vector2d ni(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1);
    const Eigen::Vector2d nj(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1);
    if (violation(hi, ni) > 0 || violation(hj, nj) > 0) continue;
    EXPECT_GE(min_distance(pj - pi, nj - ni, tau), r - 1e-9) << c;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(Orca, StepBarrierBoundsTheClosingSpeed) {
  // Gap 1 m, dt 0.25, equal shares: each of a cooperative pair may close at 0.5 / 0.25 = 2 m/s.
  HalfPlane h;
  ASSERT_TRUE(step_barrier({4.0, 0.0}, 3.0, {0, 0}, true, 0.5, 0.25, 5.0, h));
  EXPECT_NEAR(h.point.x(), (1.0 - 1e-6) / 0.5, 1e-12);  // 1e-6 m rounding margin
  EXPECT_LE(violation(h, {1.99, 3.0}), 0.0);            // sideways motion is free
  EXPECT_GT(violation(h, {2.01, 0.0}), 0.0);
  EXPECT_LE(violation(h, {-5.0, 3.0}), 0.0);
  EXPECT_FALSE(step_barrier({4.0, 0.0}, 3.0, {0, 0}, true, 0.5, 0.25, 1.5, h));  // cannot bind
  // A neighbour that does not yield and comes at 1 m/s leaves 1 / 0.25 - 1 = 3 m/s.
  ASSERT_TRUE(step_barrier({4.0, 0.0}, 3.0, {-1.0, 0}, false, 1.0, 0.25, 5.0, h));
  EXPECT_NEAR(h.point.x(), -1.0 + (1.0 - 1e-6) / 0.25, 1e-9);
}

}  // namespace
}  // namespace tcf::motion

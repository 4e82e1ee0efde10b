// Homogeneous transforms of eq. 4.1-4.4, checked against hand-computed values.
#include "common/geometry/transforms.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace tcf::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Transforms, YawOnlyRotatesForwardIntoGlobalY) {
  Pose6 s;
  s << 1.0, 2.0, 3.0, 0.0, 0.0, kPi / 2;
  const Eigen::Matrix4d t = HT(s);
  // Body x axis (forwards) points along global +y; a point 1 m ahead is at (1, 3, 3).
  const Eigen::Vector3d p = to_parent(t, Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
  EXPECT_NEAR(p.z(), 3.0, 1e-12);
  EXPECT_TRUE(P(t).isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(Transforms, MatchesEquation41ElementByElement) {
  const double roll = 0.3, pitch = -0.4, yaw = 1.1;
  Pose6 s;
  s << 0, 0, 0, roll, pitch, yaw;
  const Eigen::Matrix3d r = R(HT(s));
  // Rz(yaw) Ry(pitch) Rx(roll) built from elementary rotations.
  const Eigen::Matrix3d expect = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
  EXPECT_TRUE(r.isApprox(expect, 1e-12));
  EXPECT_NEAR(r(2, 0), -std::sin(pitch), 1e-12);
  EXPECT_NEAR(r(2, 1), std::sin(roll) * std::cos(pitch), 1e-12);
}

TEST(Transforms, PitchNinetyDegreesPointsCameraDown) {
  // A camera link pitched by pi/2 has its x axis (optical axis) along global -z.
  Pose6 s;
  s << 0, 0, 0, 0, kPi / 2, 0;
  const Eigen::Vector3d axis = R(HT(s)) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(axis.z(), -1.0, 1e-12);
}

TEST(Transforms, ComposeInverseAndPoseRoundTrip) {
  Pose6 init, body;
  init << 1, -2, 0, 0, 0, kPi / 4;                           // eq. 4.2
  body << 2, 0, 1.5, 0.1, -0.2, 0.5;                         // eq. 4.3
  const Eigen::Matrix4d g_h_r = body_in_global(init, body);  // eq. 4.4
  EXPECT_TRUE((inverse(g_h_r) * g_h_r).isApprox(Eigen::Matrix4d::Identity(), 1e-12));
  // Body position: init origin + Rz(pi/4) (2, 0, 1.5).
  EXPECT_NEAR(P(g_h_r).x(), 1 + 2 * std::cos(kPi / 4), 1e-12);
  EXPECT_NEAR(P(g_h_r).y(), -2 + 2 * std::sin(kPi / 4), 1e-12);
  EXPECT_NEAR(P(g_h_r).z(), 1.5, 1e-12);
  const Pose6 back = pose_of(HT(body));
  EXPECT_TRUE(back.isApprox(body, 1e-12));
  const Eigen::Vector3d q(0.3, 0.7, -1.0);
  EXPECT_TRUE(to_child(g_h_r, to_parent(g_h_r, q)).isApprox(q, 1e-12));
}

TEST(Transforms, PlanarVelocityAndWrap) {
  const Eigen::Vector2d w = body_to_world_planar({1.0, 0.0}, kPi / 2);
  EXPECT_NEAR(w.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.y(), 1.0, 1e-12);
  const Eigen::Vector2d b = world_to_body_planar(w, kPi / 2);
  EXPECT_NEAR(b.x(), 1.0, 1e-12);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
}

}  // namespace
}  // namespace tcf::geometry

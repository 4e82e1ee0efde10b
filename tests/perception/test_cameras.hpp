#pragma once
// Cameras used across the perception tests.
#include <numbers>

#include "common/scenario/scenario.hpp"

namespace tcf::perception::testing {

constexpr double kPi = std::numbers::pi;

/// Straight-down 640x480 camera, f = 320 px, 5 cm below the body origin.
inline CameraConfig down_camera() {
  CameraConfig c;
  c.focal_px = 320.0;
  c.body_to_link = {0.0, 0.0, -0.05, 0.0, kPi / 2, 0.0};
  c.link_to_image = {0.0, 0.0, 0.0, -kPi / 2, 0.0, -kPi / 2};  // eq. A.25
  return c;
}

/// The RB5 tracking camera pose (eq. A.24-A.26), 640x480, f = 320 px.
inline CameraConfig rb5_camera() {
  CameraConfig c;
  c.focal_px = 320.0;
  c.body_to_link = {0.087, 0.0, -0.001, 0.0, kPi / 4, 0.0};    // eq. A.24
  c.link_to_image = {0.0, 0.0, 0.0, -kPi / 2, 0.0, -kPi / 2};  // eq. A.25
  return c;
}

}  // namespace tcf::perception::testing

#pragma once
// The robot type parameters the fleet unit tests use for every type: Table A.18's radius
// and speed (R = 0.3 m inflated, 0.16 m body, V_max 0.26 m/s, omega_max 1.82 rad/s), so that
// hand-computed distances do not depend on configs/robot_types.yaml.
#include "common/scenario/scenario.hpp"

namespace tcf::test {

inline void use_uniform_robot_types(Scenario& s) {
  for (RobotTypeParams& p : s.robot_types) {
    p.radius_m = 0.3;
    p.body_radius_m = 0.16;
    p.max_speed_mps = 0.26;
    p.max_yaw_rate_radps = 1.82;
  }
}

}  // namespace tcf::test

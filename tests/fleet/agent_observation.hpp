#pragma once
// The Observation the sim sends an agent at step k (no DDS), for tests that drive
// AvoidancePlanner and the waypoint follower step by step.
#include "robot_agent/agent/observation.hpp"

namespace tcf::agent {

inline Observation observe(long long k, double dt_s, const motion::RobotState& self,
                           const Neighbour& other) {
  Observation obs;
  obs.step = k;
  obs.time_s = k * dt_s;
  obs.dt_s = dt_s;
  obs.plan_id = 1;
  obs.self = self;
  obs.neighbours = {other};
  return obs;
}

}  // namespace tcf::agent

#pragma once
// World state of the sim: every robot's pose and velocity, integrated with the motion
// library's kinematic models (thesis 4.1) in lockstep. Updates are two-phase as in RVO2's
// doStep(): all next states are computed from the same snapshot, then applied together.
#include <span>
#include <vector>

#include "common/core/byte_codec.hpp"
#include "common/motion/kinematics.hpp"
#include "common/scenario/scenario.hpp"
#include "sim/world/obstacle_clearance.hpp"
#include "sim/world/separation.hpp"

namespace tcf::sim {

/// One simulated robot.
struct Body {
  int id = 0;  ///< robot id r_i
  RobotType type = RobotType::kBeta;
  motion::KinematicModel model = motion::KinematicModel::kDifferentialDrive;
  motion::KinematicLimits limits;  ///< the motor controller clamps inputs to these
  motion::RobotState state;        ///< pose and velocity in RF_G
  double radius_m = 0.3;           ///< inflated radius (Table A.2), m
  double body_radius_m = 0.16;     ///< physical radius, m
  /// Its agent stopped answering: a UGV stops where it is; a UAV lands where it is (a flight
  /// controller's failsafe) at its maximum vertical speed, then stays there.
  bool lost = false;
  double travelled_m = 0.0;  ///< planar path length integrated so far, m
};

class World {
 public:
  /// Robots at their scenario start poses (z from the scenario, 0 when omitted), at rest.
  /// `dt_s` > 0 is the step length.
  World(const Scenario& scenario, double dt_s);

  const std::vector<Body>& bodies() const { return bodies_; }
  /// Index of robot `robot_id` in bodies(), or -1.
  int index_of(int robot_id) const;
  double dt_s() const { return dt_s_; }
  /// Steps integrated so far (k of the current snapshot).
  long long step() const { return step_; }
  double time_s() const { return static_cast<double>(step_) * dt_s_; }

  /// Marks a robot lost: from now on it is held still whatever input it gets.
  void set_lost(int index);

  /// Integrates one step: inputs[i] drives bodies()[i] (clamped to its limits; lost
  /// bodies stop). Then updates travelled distances and the separation and obstacle
  /// clearance monitors.
  void advance(std::span<const motion::ControlInput> inputs);

  /// Checkpoint of what advance() and set_lost() change (sim --resume), bit for bit.
  void save(ByteWriter& out) const;
  /// Restores what save() wrote for the same scenario; throws std::runtime_error when the
  /// checkpoint does not fit it (another robot count, truncated).
  void restore(ByteReader& in);

  const SeparationMonitor& separation() const { return separation_; }
  const ObstacleClearanceMonitor& obstacle_clearance() const { return obstacle_clearance_; }

 private:
  double dt_s_;
  long long step_ = 0;
  std::vector<Body> bodies_;
  SeparationMonitor separation_;
  ObstacleClearanceMonitor obstacle_clearance_;
};

}  // namespace tcf::sim

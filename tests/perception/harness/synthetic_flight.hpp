#pragma once
// Synthetic UAV flights for the offline aerial-observation harness: the motion library's
// task paths (thesis 4.2, tcf::motion::plan_task_path) flown by a simple kinematic
// quadcopter (level attitude, translation at V_max independent of yaw as in eq. 4.15-4.16,
// yaw rate limited). No collision avoidance: it stands in for the fleet so that accuracy
// can be checked offline; the fleet flies the same paths with the real planner.
#include <Eigen/Core>
#include <vector>

#include "common/perception/pose6.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::perception {

/// One sample of a trajectory.
struct TimedPose {
  long step = 0;        ///< sim step index
  double time_s = 0.0;  ///< step * dt_s
  BodyPose pose;        ///< body pose in the world
};
using Trajectory = std::vector<TimedPose>;

struct FlightParams {
  double dt_s = 0.1;                 ///< step length (s), > 0
  double hover_s = 3.0;              ///< dwell at a stationary observation pose (s), >= 0
  double arrive_tolerance_m = 0.02;  ///< a waypoint is reached within this distance, > 0
  int max_steps = 200000;            ///< bound on the flight length (steps)
};

/// Flies from `start` (climbing to the type's cruise height first) through `tasks` in
/// order, at the type's V_max and omega_max (Table A.2), with its camera for the
/// observation geometry. Throws InputError for tasks missing geometry.
Trajectory fly_tasks(const BodyPose& start, const std::vector<Task>& tasks, RobotType type,
                     const RobotTypeParams& params, const FlightParams& flight = {});

/// Trajectories of the scenario's aerial robots flying the given task-id sequences
/// (one per robot, in scenario.robots order; robots without a sequence stay out).
std::vector<Trajectory> fly_sequences(const Scenario& scenario,
                                      const std::vector<std::vector<int>>& sequences,
                                      const FlightParams& flight = {});

}  // namespace tcf::perception

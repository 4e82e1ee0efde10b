#pragma once
// Synthetic UAV flights for the offline aerial-observation harness: a kinematic
// quadcopter (level attitude, eq. 4.15-4.16 with yaw rate limit) flying aerial tasks in
// a given order. Stationary observation goal poses follow eq. 4.26-4.29 and raster
// waypoints eq. 4.32-4.34. This stands in for the motion library's task paths so that
// accuracy can be checked without the DDS fleet; the fleet uses the real planner.
#include <Eigen/Core>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "robot_agent/perception/pose6.hpp"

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
  double speed_mps = 0.5;            ///< V_max (Table A.2, alpha), > 0
  double yaw_rate_radps = 2.5;       ///< omega_max (Table A.2, alpha), > 0
  double cruise_height_m = 2.0;      ///< height of transit legs and default task height, > 0
  double hover_s = 3.0;              ///< dwell at a stationary observation goal pose, >= 0
  double default_side_m = 4.0;       ///< raster side L when a C task has none, > 0
  double default_swath_m = 0.8;      ///< raster scan width w_s when a C task has none, > 0
  double arrive_tolerance_m = 0.02;  ///< a waypoint is reached within this distance, > 0
  int max_steps = 200000;            ///< safety bound on the flight length
};

/// Height h of a stationary observation (eq. 4.28): the task's height_m if set, else from
/// its width_m and the camera's tilt and field of view, else the cruise height.
double observation_height_m(const Task& task, const CameraConfig& camera,
                            const FlightParams& params);

/// Goal pose S_d of a stationary observation task (eq. 4.26-4.29): the camera hovers at
/// height h at distance r = h tan(alpha) from the target, on the side the viewing
/// direction phi_d comes from, facing phi_d, so the optical axis meets the target.
/// (Eq. 4.29 as printed adds r cos(phi_d) and would face away from the target.)
/// phi_d = task heading if set, else eq. 4.30 from `from_xy`.
BodyPose stationary_observation_pose(const Task& task, const CameraConfig& camera,
                                     const FlightParams& params, const Eigen::Vector2d& from_xy);

/// Raster waypoints of eq. 4.32-4.34 over the square of side L centred on `center`, at
/// height h, passes w_s apart; the last pass is clamped to the square's far edge.
std::vector<Eigen::Vector3d> raster_waypoints(const Eigen::Vector2d& center, double side_m,
                                              double swath_m, double height_m);

/// Flies from `start` (climbing to cruise height first) through the aerial tasks (types
/// A2, B, C; others are flown to as go-to-goal) in the given order. One pose per step.
Trajectory fly_tasks(const BodyPose& start, const std::vector<Task>& tasks,
                     const CameraConfig& camera, const FlightParams& params);

}  // namespace tcf::perception

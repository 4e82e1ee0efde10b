#pragma once
// Path generation for task execution (thesis Section 4.2, Table 4.1, Table 6.1).
//
// Every task becomes an ordered list of waypoints. The actuation cost c_j the allocator uses
// for a task is the length of exactly this path (task_cost), so plan and execution cannot
// drift apart; table_6_1_cost is the thesis's closed form, equal to it when L / w_s is an odd
// integer (the test pins both).
//
// These are the free-world paths; task_path_environment.hpp takes them around the obstacles
// of a robot class (the agents fly that form, the coordinator prices it).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/scenario/scenario.hpp"

namespace tcf::motion {

/// One point of a task path in the global frame.
struct Waypoint {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< (x, y, z), m
  std::optional<double> yaw_rad;  ///< desired heading here (task B); else direction of travel
};

/// The path of one task. The robot first travels to waypoints.front() (that leg is the
/// allocator's travel cost), then follows the waypoints in order (the actuation cost).
struct TaskPath {
  int task_id = 0;
  TaskType type = TaskType::kE;
  std::vector<Waypoint> waypoints;  ///< never empty

  /// Sum of the 3-D segment lengths from the first to the last waypoint, m.
  double length_m() const;
};

/// Options of the path generator.
struct PathOptions {
  double swath_factor = 0.8;  ///< k of eq. 4.31 when a task gives no swath_m, in (0, 1)
};

/// The camera quantities of Figure 4.6a the task geometry needs.
struct ObservationCamera {
  double alpha_rad = 0.0;         ///< alpha: optical axis angle from the vertical, [0, pi/2)
  double fov_rad = 0.0;           ///< vartheta: angular field of view in the tilt plane, > 0
  double offset_forward_m = 0.0;  ///< ^r x_CL: camera ahead of the body origin, m
  double offset_up_m = 0.0;       ///< ^r z_CL: camera above the body origin, m
};

/// The RB5 tracking camera of eq. A.24-A.25 (pi/4 down tilt) with the default 640x480,
/// f = 500 px intrinsics of CameraConfig; used when a robot type defines no camera.
CameraConfig rb5_tracking_camera();

/// Reads alpha = pi/2 - pitch(^r S_CL) and vartheta = 2 atan(height_px / (2 f)): the image
/// rows lie in the camera's tilt plane, as the A.25 rotation makes them. Throws InputError
/// if the camera looks above the horizon or not downwards enough for eq. 4.28.
ObservationCamera observation_camera(const CameraConfig& camera);

/// Observation height h for an observation width w_c (eq. 4.28).
double observation_height(double width_m, const ObservationCamera& camera);

/// Observation width w_c seen from height h: eq. 4.28 solved for w_c.
double observation_width(double height_m, const ObservationCamera& camera);

/// Goal pose of the stationary observation task (eq. 4.26, 4.29): the body is placed so
/// that the camera is at height h and at distance r = h tan(alpha) from (x_s, y_s), behind
/// it along the viewing direction phi_d, looking at it. (The printed eq. 4.29 adds r along
/// phi_d, which with the default phi_d of eq. 4.30 would face away from the target, drops
/// x_CL in y and adds z_CL; this is the geometrically consistent form.)
Waypoint observation_pose(const Eigen::Vector2d& centre_m, double height_m, double heading_rad,
                          const ObservationCamera& camera);

/// Raster waypoints over the L x L box centred at centre_m at height h (eq. 4.32-4.34):
/// p0 = bottom-left, p1 = bottom-right, then alternating transitions of w_s and lateral passes
/// until x >= x_s + L/2 and y >= y_s + L/2. The last transition is clamped to the top edge so
/// the path stays in the box.
std::vector<Eigen::Vector3d> raster_waypoints(const Eigen::Vector2d& centre_m, double side_m,
                                              double swath_m, double height_m);

/// Ground patrol square of side L (Section 4.2, legs 1-4), starting and ending at the
/// bottom-left corner; z = 0.
std::vector<Eigen::Vector3d> patrol_waypoints(const Eigen::Vector2d& centre_m, double side_m);

/// Swath w_s of a raster task: geometry.swath_m, else k w_c(h) (eq. 4.31).
double raster_swath(const Task& task, const RobotTypeParams& params, const PathOptions& options);

/// The path of a task for a robot of the given type standing at robot_position_m (used for
/// the default viewing direction of eq. 4.30). Go-to-goal tasks (A1, A2, E, F) are one
/// waypoint: z = 0 for ground robots; for aerial robots location.z, or cruise_height_m when
/// location.z is 0. Throws InputError naming the task and the missing geometry key.
TaskPath plan_task_path(const Task& task, RobotType robot_type, const RobotTypeParams& params,
                        const Eigen::Vector3d& robot_position_m, const PathOptions& options = {});

/// Actuation cost c_j (m): the length of plan_task_path's path (0 for B and go-to-goal,
/// 4L for D, the raster length for C).
double task_cost(const Task& task, RobotType robot_type, const RobotTypeParams& params,
                 const PathOptions& options = {});

/// Table 6.1's closed form: L^2 / w_s + L (C), 4L (D), 0 otherwise.
double table_6_1_cost(const Task& task, const RobotTypeParams& params,
                      const PathOptions& options = {});

}  // namespace tcf::motion

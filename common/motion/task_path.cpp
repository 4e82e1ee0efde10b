#include "common/motion/task_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "common/core/error.hpp"

namespace tcf::motion {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::size_t kMaxRasterWaypoints = 1'000'000;

std::string task_name(const Task& task) {
  return "task " + std::to_string(task.id) + " (" + to_string(task.type) + ")";
}

double require(const Task& task, const std::optional<double>& value, const char* key) {
  if (!value) throw InputError(task_name(task) + ": geometry key " + key + " is missing");
  if (!(*value > 0.0) || !std::isfinite(*value)) {
    throw InputError(task_name(task) + ": geometry key " + key + " must be > 0");
  }
  return *value;
}

ObservationCamera camera_of(const RobotTypeParams& params) {
  return observation_camera(params.camera ? *params.camera : rb5_tracking_camera());
}

Eigen::Vector2d xy(const Eigen::Vector3d& p) { return p.head<2>(); }

double search_height(const Task& task, const RobotTypeParams& params) {
  if (task.geometry.height_m) return require(task, task.geometry.height_m, "height_m");
  if (params.cruise_height_m > 0.0) return params.cruise_height_m;
  throw InputError(task_name(task) + ": geometry key height_m is missing");
}

}  // namespace

double TaskPath::length_m() const {
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    length += (waypoints[i].position_m - waypoints[i - 1].position_m).norm();
  }
  return length;
}

CameraConfig rb5_tracking_camera() {
  CameraConfig camera;
  camera.body_to_link = {0.087, 0.0, -0.001, 0.0, kPi / 4, 0.0};    // eq. A.24
  camera.link_to_image = {0.0, 0.0, 0.0, -kPi / 2, 0.0, -kPi / 2};  // eq. A.25
  return camera;
}

ObservationCamera observation_camera(const CameraConfig& camera) {
  ObservationCamera out;
  out.alpha_rad = kPi / 2 - camera.body_to_link[4];  // tilt about y_r is pi/2 - alpha
  out.fov_rad = 2.0 * std::atan(camera.height_px / (2.0 * camera.focal_px));
  out.offset_forward_m = camera.body_to_link[0];
  out.offset_up_m = camera.body_to_link[2];
  if (!(out.alpha_rad >= 0.0 && out.alpha_rad < kPi / 2 &&
        out.alpha_rad - out.fov_rad / 2 > -kPi / 2)) {
    throw InputError("camera: body_to_link pitch " + std::to_string(camera.body_to_link[4]) +
                     " rad does not look down (need 0 < pitch <= pi/2)");
  }
  return out;
}

double observation_height(double width_m, const ObservationCamera& camera) {
  const double a = camera.alpha_rad;
  return width_m / (2.0 * (std::tan(a) - std::tan(a - camera.fov_rad / 2)));  // eq. 4.28
}

double observation_width(double height_m, const ObservationCamera& camera) {
  const double a = camera.alpha_rad;
  return 2.0 * height_m * (std::tan(a) - std::tan(a - camera.fov_rad / 2));
}

Waypoint observation_pose(const Eigen::Vector2d& centre_m, double height_m, double heading_rad,
                          const ObservationCamera& camera) {
  const double r = height_m * std::tan(camera.alpha_rad);  // eq. 4.26
  const double back = r + camera.offset_forward_m;
  Waypoint w;
  w.position_m << centre_m.x() - back * std::cos(heading_rad),
      centre_m.y() - back * std::sin(heading_rad), height_m - camera.offset_up_m;  // eq. 4.29
  w.yaw_rad = heading_rad;
  return w;
}

std::vector<Eigen::Vector3d> raster_waypoints(const Eigen::Vector2d& centre_m, double side_m,
                                              double swath_m, double height_m) {
  const double left = centre_m.x() - side_m / 2, right = centre_m.x() + side_m / 2;
  const double bottom = centre_m.y() - side_m / 2, top = centre_m.y() + side_m / 2;
  const double eps = 1e-9 * std::max(1.0, side_m);
  if (side_m / swath_m > static_cast<double>(kMaxRasterWaypoints) / 2) {
    throw InputError("raster search: side_m / swath_m is too large");
  }
  std::vector<Eigen::Vector3d> w{{left, bottom, height_m}, {right, bottom, height_m}};
  int rows = 0;  // transitions made so far; row y = bottom + rows * w_s, clamped to top
  while (!(w.back().x() >= right - eps && w.back().y() >= top - eps)) {
    const Eigen::Vector3d& last = w.back();
    const Eigen::Vector3d& prev = w[w.size() - 2];
    if (last.y() == prev.y()) {  // lateral line done: start the next row (eq. 4.32)
      ++rows;
      w.emplace_back(last.x(), std::min(bottom + rows * swath_m, top), height_m);
    } else if (last.x() > centre_m.x()) {  // eq. 4.33
      w.emplace_back(left, last.y(), height_m);
    } else {  // eq. 4.34
      w.emplace_back(right, last.y(), height_m);
    }
  }
  return w;
}

std::vector<Eigen::Vector3d> patrol_waypoints(const Eigen::Vector2d& centre_m, double side_m) {
  const double h = side_m / 2;
  const double x = centre_m.x(), y = centre_m.y();
  return {{x - h, y - h, 0.0},
          {x - h, y + h, 0.0},
          {x + h, y + h, 0.0},
          {x + h, y - h, 0.0},
          {x - h, y - h, 0.0}};
}

double raster_swath(const Task& task, const RobotTypeParams& params, const PathOptions& options) {
  if (task.geometry.swath_m) return require(task, task.geometry.swath_m, "swath_m");
  if (!(options.swath_factor > 0.0 && options.swath_factor < 1.0)) {
    throw InputError("path options: swath_factor must be in (0, 1)");
  }
  const double h = search_height(task, params);
  return options.swath_factor * observation_width(h, camera_of(params));  // eq. 4.31
}

TaskPath plan_task_path(const Task& task, RobotType robot_type, const RobotTypeParams& params,
                        const Eigen::Vector3d& robot_position_m, const PathOptions& options) {
  TaskPath path;
  path.task_id = task.id;
  path.type = task.type;
  const Eigen::Vector2d centre = xy(task.location);
  switch (task.type) {
    case TaskType::kB: {
      const ObservationCamera camera = camera_of(params);
      const double h =
          task.geometry.width_m
              ? observation_height(require(task, task.geometry.width_m, "width_m"), camera)
              : search_height(task, params);
      const Eigen::Vector2d to_centre = centre - xy(robot_position_m);
      const double heading = task.geometry.heading_rad
                                 ? *task.geometry.heading_rad
                                 : std::atan2(to_centre.y(), to_centre.x());  // eq. 4.30
      path.waypoints.push_back(observation_pose(centre, h, heading, camera));
      break;
    }
    case TaskType::kC: {
      const double side = require(task, task.geometry.side_m, "side_m");
      const double swath = raster_swath(task, params, options);
      for (const auto& p : raster_waypoints(centre, side, swath, search_height(task, params))) {
        path.waypoints.push_back({p, std::nullopt});
      }
      break;
    }
    case TaskType::kD: {
      const double side = require(task, task.geometry.side_m, "side_m");
      for (const auto& p : patrol_waypoints(centre, side)) path.waypoints.push_back({p, {}});
      break;
    }
    case TaskType::kA1:
    case TaskType::kA2:
    case TaskType::kE:
    case TaskType::kF: {
      double z = 0.0;
      if (is_aerial(robot_type)) {
        z = task.location.z() > 0.0 ? task.location.z() : params.cruise_height_m;
      }
      path.waypoints.push_back({Eigen::Vector3d(centre.x(), centre.y(), z), std::nullopt});
      break;
    }
  }
  return path;
}

double task_cost(const Task& task, RobotType robot_type, const RobotTypeParams& params,
                 const PathOptions& options) {
  return plan_task_path(task, robot_type, params, task.location, options).length_m();
}

double table_6_1_cost(const Task& task, const RobotTypeParams& params, const PathOptions& options) {
  switch (task.type) {
    case TaskType::kC: {
      const double side = require(task, task.geometry.side_m, "side_m");
      return side * side / raster_swath(task, params, options) + side;  // eq. 4.35
    }
    case TaskType::kD:
      return 4.0 * require(task, task.geometry.side_m, "side_m");
    default:
      return 0.0;
  }
}

}  // namespace tcf::motion

#include "robot_agent/perception/harness/synthetic_flight.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "robot_agent/perception/camera_model.hpp"

namespace tcf::perception {
namespace {

double wrap_angle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// The kinematic flyer: translates at up to speed_mps toward a point (independent of yaw,
// eq. 4.15-4.16) while yawing toward a desired heading at up to yaw_rate_radps.
class Flyer {
 public:
  Flyer(const BodyPose& start, const FlightParams& p, Trajectory& out)
      : pose_(start), p_(p), out_(out) {
    record();
  }
  const BodyPose& pose() const { return pose_; }

  // Moves to `target`; yaw follows the direction of travel unless `yaw` is given.
  void go_to(const Eigen::Vector3d& target, std::optional<double> yaw = std::nullopt) {
    while ((target - pose_.position_m).norm() > p_.arrive_tolerance_m) {
      const Eigen::Vector3d d = target - pose_.position_m;
      const Eigen::Vector2d dxy = d.head<2>();
      const double want =
          yaw ? *yaw : (dxy.norm() > 1e-6 ? std::atan2(dxy.y(), dxy.x()) : pose_.yaw_rad);
      step(d, want);
    }
  }
  // Turns in place to `yaw`, then waits `seconds`.
  void turn_and_hover(double yaw, double seconds) {
    while (std::abs(wrap_angle(yaw - pose_.yaw_rad)) > 1e-3) step(Eigen::Vector3d::Zero(), yaw);
    for (int i = 0; i < static_cast<int>(std::lround(seconds / p_.dt_s)); ++i) {
      step(Eigen::Vector3d::Zero(), yaw);
    }
  }

 private:
  void step(const Eigen::Vector3d& to_target, double want_yaw) {
    if (static_cast<int>(out_.size()) >= p_.max_steps) {
      throw std::runtime_error("synthetic flight exceeded max_steps");
    }
    const double max_move = p_.speed_mps * p_.dt_s;
    const double dist = to_target.norm();
    pose_.position_m += dist > max_move ? (to_target * (max_move / dist)) : to_target;
    const double dyaw = wrap_angle(want_yaw - pose_.yaw_rad);
    const double max_turn = p_.yaw_rate_radps * p_.dt_s;
    pose_.yaw_rad = wrap_angle(pose_.yaw_rad + std::clamp(dyaw, -max_turn, max_turn));
    record();
  }
  void record() {
    const long k = static_cast<long>(out_.size());
    out_.push_back({k, static_cast<double>(k) * p_.dt_s, pose_});
  }

  BodyPose pose_;
  const FlightParams& p_;
  Trajectory& out_;
};

}  // namespace

double observation_height_m(const Task& task, const CameraConfig& camera,
                            const FlightParams& params) {
  if (task.geometry.height_m) return *task.geometry.height_m;
  if (task.geometry.width_m) {
    const double alpha = optical_axis_angle_from_nadir_rad(camera);
    const double theta = vertical_fov_rad(camera);
    return *task.geometry.width_m /
           (2.0 * (std::tan(alpha) - std::tan(alpha - 0.5 * theta)));  // eq. 4.28
  }
  return params.cruise_height_m;
}

BodyPose stationary_observation_pose(const Task& task, const CameraConfig& camera,
                                     const FlightParams& params, const Eigen::Vector2d& from_xy) {
  const Eigen::Vector2d target = task.location.head<2>();
  const double phi = task.geometry.heading_rad
                         ? *task.geometry.heading_rad
                         : std::atan2(target.y() - from_xy.y(), target.x() - from_xy.x());  // 4.30
  const double h = observation_height_m(task, camera, params);
  const double r = h * std::tan(optical_axis_angle_from_nadir_rad(camera));  // eq. 4.26
  const Eigen::Vector3d offset = body_to_image(camera).translation();        // ^r x_CL, ^r z_CL
  const Eigen::Vector2d dir(std::cos(phi), std::sin(phi));
  BodyPose goal;
  goal.position_m.head<2>() = target - (r + offset.x()) * dir;  // eq. 4.29, facing the target
  goal.position_m.z() = h - offset.z();
  goal.yaw_rad = phi;
  return goal;
}

std::vector<Eigen::Vector3d> raster_waypoints(const Eigen::Vector2d& center, double side_m,
                                              double swath_m, double height_m) {
  if (!(side_m > 0.0) || !(swath_m > 0.0)) {
    throw std::invalid_argument("raster_waypoints: side and swath must be > 0");
  }
  const double x_lo = center.x() - side_m / 2, x_hi = center.x() + side_m / 2;
  const double y_lo = center.y() - side_m / 2, y_hi = center.y() + side_m / 2;
  std::vector<Eigen::Vector3d> w = {{x_lo, y_lo, height_m}, {x_hi, y_lo, height_m}};
  while (true) {
    const Eigen::Vector3d& last = w[w.size() - 1];
    const Eigen::Vector3d& prev = w[w.size() - 2];
    if (last.y() == prev.y()) {  // lateral pass done: step up by w_s (eq. 4.32)
      if (last.y() >= y_hi - 1e-9) break;
      w.emplace_back(last.x(), std::min(last.y() + swath_m, y_hi), height_m);
    } else {  // then the next lateral pass (eq. 4.33, 4.34)
      w.emplace_back(last.x() > center.x() ? x_lo : x_hi, last.y(), height_m);
    }
  }
  return w;
}

Trajectory fly_tasks(const BodyPose& start, const std::vector<Task>& tasks,
                     const CameraConfig& camera, const FlightParams& params) {
  if (!(params.dt_s > 0.0) || !(params.speed_mps > 0.0) || !(params.yaw_rate_radps > 0.0)) {
    throw std::invalid_argument("FlightParams out of range");
  }
  Trajectory out;
  Flyer flyer(start, params, out);
  Eigen::Vector3d up = start.position_m;
  up.z() = params.cruise_height_m;
  flyer.go_to(up, start.yaw_rad);
  for (const Task& task : tasks) {
    if (task.type == TaskType::kB) {
      const BodyPose goal =
          stationary_observation_pose(task, camera, params, flyer.pose().position_m.head<2>());
      flyer.go_to(goal.position_m);
      flyer.turn_and_hover(goal.yaw_rad, params.hover_s);
    } else if (task.type == TaskType::kC) {
      const double side = task.geometry.side_m.value_or(params.default_side_m);
      const double swath = task.geometry.swath_m.value_or(params.default_swath_m);
      const double h = task.geometry.height_m.value_or(params.cruise_height_m);
      for (const Eigen::Vector3d& p : raster_waypoints(task.location.head<2>(), side, swath, h)) {
        flyer.go_to(p);
      }
    } else {
      Eigen::Vector3d goal = task.location;
      if (goal.z() <= 0.0) goal.z() = params.cruise_height_m;
      flyer.go_to(goal);
    }
  }
  return out;
}

}  // namespace tcf::perception

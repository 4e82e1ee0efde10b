#include "tests/perception/harness/synthetic_flight.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/core/error.hpp"
#include "common/geometry/transforms.hpp"
#include "common/motion/task_path.hpp"

namespace tcf::perception {
namespace {

using geometry::wrap_angle;

// Translates toward a point at up to V_max and yaws toward a heading at up to omega_max,
// recording one pose per step.
class Flyer {
 public:
  Flyer(const BodyPose& start, double speed_mps, double yaw_rate_radps, const FlightParams& p,
        Trajectory& out)
      : pose_(start), speed_(speed_mps), yaw_rate_(yaw_rate_radps), p_(p), out_(out) {
    record();
  }
  const BodyPose& pose() const { return pose_; }

  // Yaw follows the direction of travel unless `yaw` is given.
  void go_to(const Eigen::Vector3d& target, std::optional<double> yaw = std::nullopt) {
    while ((target - pose_.position_m).norm() > p_.arrive_tolerance_m) {
      const Eigen::Vector3d d = target - pose_.position_m;
      const Eigen::Vector2d dxy = d.head<2>();
      const double want =
          yaw ? *yaw : (dxy.norm() > 1e-3 ? std::atan2(dxy.y(), dxy.x()) : pose_.yaw_rad);
      step(d, want);
    }
  }
  void turn_and_hover(double yaw, double seconds) {
    while (std::abs(wrap_angle(yaw - pose_.yaw_rad)) > 1e-3) step(Eigen::Vector3d::Zero(), yaw);
    const long n = std::lround(seconds / p_.dt_s);
    for (long i = 0; i < n; ++i) step(Eigen::Vector3d::Zero(), yaw);
  }

 private:
  void step(const Eigen::Vector3d& to_target, double want_yaw) {
    if (static_cast<int>(out_.size()) >= p_.max_steps) {
      throw std::runtime_error("synthetic flight exceeded max_steps");
    }
    const double max_move = speed_ * p_.dt_s;
    const double dist = to_target.norm();
    pose_.position_m +=
        dist > max_move ? Eigen::Vector3d(to_target * (max_move / dist)) : to_target;
    const double max_turn = yaw_rate_ * p_.dt_s;
    const double dyaw = std::clamp(wrap_angle(want_yaw - pose_.yaw_rad), -max_turn, max_turn);
    pose_.yaw_rad = wrap_angle(pose_.yaw_rad + dyaw);
    record();
  }
  void record() {
    const long k = static_cast<long>(out_.size());
    out_.push_back({k, static_cast<double>(k) * p_.dt_s, pose_});
  }

  BodyPose pose_;
  double speed_, yaw_rate_;
  const FlightParams& p_;
  Trajectory& out_;
};

}  // namespace

Trajectory fly_tasks(const BodyPose& start, const std::vector<Task>& tasks, RobotType type,
                     const RobotTypeParams& params, const FlightParams& flight) {
  if (!(flight.dt_s > 0.0) || !(flight.arrive_tolerance_m > 0.0) || flight.hover_s < 0.0) {
    throw std::invalid_argument("FlightParams out of range");
  }
  Trajectory out;
  Flyer flyer(start, params.max_speed_mps, params.max_yaw_rate_radps, flight, out);
  Eigen::Vector3d up = start.position_m;
  up.z() = std::max(up.z(), params.cruise_height_m);
  flyer.go_to(up, start.yaw_rad);
  for (const Task& task : tasks) {
    const motion::TaskPath path =
        motion::plan_task_path(task, type, params, flyer.pose().position_m);
    for (const motion::Waypoint& w : path.waypoints) {
      flyer.go_to(w.position_m);
      if (w.yaw_rad) flyer.turn_and_hover(*w.yaw_rad, flight.hover_s);
    }
  }
  return out;
}

std::vector<Trajectory> fly_sequences(const Scenario& scenario,
                                      const std::vector<std::vector<int>>& sequences,
                                      const FlightParams& flight) {
  if (sequences.size() > scenario.robots.size()) {
    throw InputError("more task sequences than robots");
  }
  std::vector<Trajectory> out;
  for (std::size_t r = 0; r < sequences.size(); ++r) {
    const Robot& robot = scenario.robots[r];
    std::vector<Task> tasks;
    for (int id : sequences[r]) {
      const int index = scenario.task_index(id);
      if (index < 0) throw InputError("task sequence names unknown task " + std::to_string(id));
      tasks.push_back(scenario.tasks[static_cast<std::size_t>(index)]);
    }
    BodyPose start;
    start.position_m = robot.start;
    start.yaw_rad = robot.start_yaw_rad;
    out.push_back(fly_tasks(start, tasks, robot.type, scenario.params(robot.type), flight));
  }
  return out;
}

}  // namespace tcf::perception

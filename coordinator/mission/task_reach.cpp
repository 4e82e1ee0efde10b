#include "coordinator/mission/task_reach.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "common/motion/task_waypoints.hpp"

namespace tcf::mission {
namespace {

/// Where a robot stood at the last hold and what it had used by then.
struct Place {
  Eigen::Vector3d position_m;
  double usage_m = 0.0;
  bool at_hold = false;
};

Place place_of(const Robot& robot, const std::map<int, RobotTruthView>& at_hold) {
  const auto it = at_hold.find(robot.id);
  if (it == at_hold.end()) return {robot.start, 0.0, false};
  return {it->second.position_m, it->second.usage_m, true};
}

double planar_m(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).head<2>().norm();
}

}  // namespace

TaskReach::TaskReach(const Scenario& mission, const alloc::ProblemOptions& problem)
    : mission_(mission), problem_(problem) {
  if (mission.environment.empty()) return;
  waypoints_ = motion::task_waypoints(mission);
  environment_ = std::make_unique<environment::TaskReachability>(mission);
}

double TaskReach::leg_m(const Robot& robot, const Eigen::Vector3d& from,
                        const Eigen::Vector3d& to) const {
  return problem_.legs ? problem_.legs->travel_m(mission_, robot.type, from, to)
                       : planar_m(from, to);
}

std::optional<std::string> TaskReach::range_refusal(
    const Task& task, const std::vector<const Robot*>& robots,
    const std::map<int, RobotTruthView>& at_hold) const {
  if (!problem_.constraints.capacity) return std::nullopt;
  const Robot* closest = nullptr;
  double closest_need_m = 0.0, closest_left_m = 0.0;
  for (const Robot* robot : robots) {
    if (!std::isfinite(robot->capacity)) return std::nullopt;
    const Place at = place_of(*robot, at_hold);
    const double left_m = robot->capacity - at.usage_m;
    const auto need = [&](bool planned) {
      const auto leg = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        return planned ? leg_m(*robot, a, b) : planar_m(a, b);
      };
      return leg(at.position_m, task.location) + task.cost +
             (mission_.return_to_start ? leg(task.location, robot->start) : 0.0);
    };
    // The planner's path only when the straight line (a lower bound of it) does not already
    // decide: a path costs a graph search, a line nothing.
    double need_m = need(false);
    if (need_m <= left_m) need_m = need(true);
    if (need_m <= left_m) return std::nullopt;
    if (closest == nullptr || need_m - left_m < closest_need_m - closest_left_m) {
      closest = robot;
      closest_need_m = need_m;
      closest_left_m = left_m;
    }
  }
  if (closest == nullptr) return std::nullopt;
  return fmt::format(
      "task: no live robot has the range left for it (capacity): the closest, robot {}, needs "
      "{:.1f} m to reach and do it{} with {:.1f} m of its capacity left",
      closest->id, closest_need_m, mission_.return_to_start ? " and return" : "",
      std::max(0.0, closest_left_m));
}

std::optional<std::string> TaskReach::time_refusal(const Task& task,
                                                   const std::vector<const Robot*>& robots,
                                                   const std::map<int, RobotTruthView>& at_hold,
                                                   double hold_time_s) const {
  if (!mission_.time_limit_s) return std::nullopt;
  const double limit_s = *mission_.time_limit_s;
  const Robot* earliest = nullptr;
  double earliest_s = std::numeric_limits<double>::infinity();
  for (const Robot* robot : robots) {
    const Place at = place_of(*robot, at_hold);
    const double speed = mission_.params(robot->type).max_speed_mps;
    const double since_s = at.at_hold ? hold_time_s : 0.0;
    const auto finish_s = [&](double travel_m) { return since_s + (travel_m + task.cost) / speed; };
    double done_s = finish_s(planar_m(at.position_m, task.location));
    if (done_s <= limit_s) done_s = finish_s(leg_m(*robot, at.position_m, task.location));
    if (done_s <= limit_s) return std::nullopt;
    if (done_s < earliest_s || earliest == nullptr) {
      earliest = robot;
      earliest_s = done_s;
    }
  }
  if (earliest == nullptr) return std::nullopt;
  return fmt::format(
      "task: no live robot can do it within the mission's time limit of {:g} s: the earliest, "
      "robot {}, would finish at {:.1f} s even at its top speed",
      limit_s, earliest->id, earliest_s);
}

std::optional<std::string> TaskReach::refusal(const Task& task,
                                              const std::vector<const Robot*>& robots,
                                              const std::map<int, RobotTruthView>& at_hold,
                                              double hold_time_s) const {
  if (environment_) {
    if (auto why = environment_->refusal(task, "task", robots, waypoints_)) return why;
  }
  if (auto why = range_refusal(task, robots, at_hold)) return why;
  return time_refusal(task, robots, at_hold, hold_time_s);
}

}  // namespace tcf::mission

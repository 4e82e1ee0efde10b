#include "common/environment/environment_validate.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "common/core/error.hpp"
#include "common/environment/path_planner.hpp"
#include "common/geometry/polygon.hpp"

namespace tcf::environment {

/// One planner per robot type and flight height, built on first use.
class PlannerCache {
 public:
  explicit PlannerCache(const Scenario& scenario) : scenario_(scenario) {}
  const PathPlanner& get(RobotType type, double altitude_m) {
    const RobotClass robot = robot_class(scenario_, type, altitude_m);
    auto& slot = planners_[{static_cast<int>(type), robot.altitude_m}];
    if (!slot) slot = std::make_unique<PathPlanner>(scenario_.environment, robot);
    return *slot;
  }

 private:
  const Scenario& scenario_;
  std::map<std::pair<int, double>, std::unique_ptr<PathPlanner>> planners_;
};

namespace {

[[noreturn]] void fail(const Scenario& s, const std::vector<int>& lines, std::size_t index,
                       const std::string& key, const std::string& reason) {
  const int line = index < lines.size() ? lines[index] : 0;
  throw InputError(fmt::format("{}:{}: {}: {}", s.source_path, line, key, reason));
}

/// What p is inside of for the class: "obstacles[k]" or "an occupied cell of the map".
std::string blocker_at(const Scenario& s, const RobotClass& robot, const Eigen::Vector2d& p) {
  for (std::size_t k = 0; k < s.environment.obstacles.size(); ++k) {
    const Obstacle& obstacle = s.environment.obstacles[k];
    if (blocks(obstacle, robot) && geometry::signed_distance(obstacle.vertices, p) < 0.0) {
      return fmt::format("obstacles[{}]", k);
    }
  }
  return "an occupied cell of the map";
}

void check_robot_starts(const Scenario& s) {
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const Robot& robot = s.robots[i];
    const RobotClass at_start = robot_class(s, robot.type, robot.start.z());
    const ObstacleSet obstacles(s.environment, at_start);
    const Eigen::Vector2d p = robot.start.head<2>();
    const double clearance_m = obstacles.clearance_m(p);
    const double body_m = s.params(robot.type).body_radius_m;
    if (clearance_m < 0.0) {
      fail(s, s.robot_lines, i, fmt::format("robots[{}].start", i),
           fmt::format("inside {}", blocker_at(s, at_start, p)));
    }
    if (clearance_m < body_m) {
      fail(s, s.robot_lines, i, fmt::format("robots[{}].start", i),
           fmt::format("the body overlaps an obstacle ({:.3g} m from it, body radius {:.3g} m)",
                       clearance_m, body_m));
    }
  }
}

bool may_take(const Scenario& s, const Robot& robot, const Task& task) {
  if (s.suitability_of(robot.type, task.type) < s.min_suitability) return false;
  return task.only_robots.empty() || std::find(task.only_robots.begin(), task.only_robots.end(),
                                               robot.id) != task.only_robots.end();
}

/// Why a robot cannot do a task (refusal() below).
struct Refusal {
  bool inside = false;  ///< a waypoint is inside an obstacle (else: no path)
  std::size_t waypoint = 0;
  std::string reason;
  Eigen::Vector2d point{0.0, 0.0};  ///< the waypoint inside
};

/// The key of a refusal: the task, its location when that is the waypoint inside, else the
/// observation point (B) or the waypoint's number (C, D paths).
std::string refusal_key(const Task& task, const std::string& key, const Refusal& refusal) {
  if (!refusal.inside) return key;
  if (refusal.point == task.location.head<2>()) return key + ".location";
  if (task.type == TaskType::kB) return key + ": observation point";
  return fmt::format("{}: waypoint {}", key, refusal.waypoint);
}

/// Why this robot cannot do the task along these waypoints, or nothing if it can. First a
/// waypoint inside an obstacle, then the task's location inside one, then no path through
/// the waypoints, then none to the location (so each case keeps its most telling key).
std::optional<Refusal> refusal(const Scenario& s, PlannerCache& planners, const Robot& robot,
                               const Task& task, const std::vector<Eigen::Vector3d>& waypoints) {
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const PathPlanner& planner = planners.get(robot.type, waypoints[k].z());
    if (!planner.snap(waypoints[k].head<2>())) {
      const RobotClass at = robot_class(s, robot.type, waypoints[k].z());
      return Refusal{true, k,
                     fmt::format("inside {} for every robot that may take it",
                                 blocker_at(s, at, waypoints[k].head<2>())),
                     waypoints[k].head<2>()};
    }
  }
  // The allocation prices and approaches every task at its location, on the planner of the
  // robot's class at its cruise height (coordinator/allocation/environment_legs.hpp): a
  // location no robot can reach there leaves the task unallocatable, however flyable its
  // path (the free part of a raster, a patrol round an obstacle, an observation point).
  const double cruise_m = is_aerial(robot.type) ? s.params(robot.type).cruise_height_m : 0.0;
  const PathPlanner& priced = planners.get(robot.type, cruise_m);
  const Eigen::Vector2d location = task.location.head<2>();
  if (!priced.snap(location)) {
    const RobotClass at = robot_class(s, robot.type, cruise_m);
    return Refusal{
        true, 0,
        fmt::format("inside {} for every robot that may take it", blocker_at(s, at, location)),
        location};
  }
  const std::string unreachable = "not reachable by any robot that may take it";
  Eigen::Vector2d from = robot.start.head<2>();
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const PathPlanner& planner = planners.get(robot.type, waypoints[k].z());
    if (!std::isfinite(planner.path_length_m(from, waypoints[k].head<2>()))) {
      return Refusal{
          false, k,
          k == 0
              ? fmt::format("{} (no path from robot {}'s start)", unreachable, robot.id)
              : fmt::format("{} (no path to waypoint {} for robot {})", unreachable, k, robot.id),
          Eigen::Vector2d::Zero()};
    }
    from = waypoints[k].head<2>();
  }
  if (!std::isfinite(priced.path_length_m(robot.start.head<2>(), location))) {
    return Refusal{
        false, 0,
        fmt::format("{} (no path from robot {}'s start to its location)", unreachable, robot.id),
        Eigen::Vector2d::Zero()};
  }
  return std::nullopt;
}

}  // namespace

std::vector<Eigen::Vector3d> location_only(const Scenario& scenario, const Task& task,
                                           const Robot& robot) {
  Eigen::Vector3d point = task.location;
  if (is_aerial(robot.type) && point.z() == 0.0)
    point.z() = scenario.params(robot.type).cruise_height_m;
  if (!is_aerial(robot.type)) point.z() = 0.0;
  return {point};
}

TaskReachability::TaskReachability(const Scenario& scenario)
    : scenario_(scenario), planners_(std::make_unique<PlannerCache>(scenario)) {}

TaskReachability::~TaskReachability() = default;

std::optional<std::string> TaskReachability::refusal(const Task& task, const std::string& key,
                                                     const std::vector<const Robot*>& robots,
                                                     const TaskWaypoints& waypoints) const {
  std::optional<Refusal> first;
  for (const Robot* robot : robots) {
    const auto points =
        waypoints ? waypoints(task, *robot) : location_only(scenario_, task, *robot);
    auto why = environment::refusal(scenario_, *planners_, *robot, task, points);
    if (!why) return std::nullopt;
    if (!first || (first->inside && !why->inside)) first = why;
  }
  if (!first) return std::nullopt;
  return refusal_key(task, key, *first) + ": " + first->reason;
}

void validate_environment(const Scenario& s, const TaskWaypoints& waypoints) {
  if (s.environment.empty()) return;
  check_robot_starts(s);
  const TaskReachability reachability(s);
  for (std::size_t j = 0; j < s.tasks.size(); ++j) {
    const Task& task = s.tasks[j];
    std::vector<const Robot*> may;
    for (const Robot& robot : s.robots) {
      if (may_take(s, robot, task)) may.push_back(&robot);
    }
    // No robot may take it: the allocator reports that.
    if (auto why = reachability.refusal(task, fmt::format("tasks[{}]", j), may, waypoints)) {
      const int line = j < s.task_lines.size() ? s.task_lines[j] : 0;
      throw InputError(fmt::format("{}:{}: {}", s.source_path, line, *why));
    }
  }
}

}  // namespace tcf::environment

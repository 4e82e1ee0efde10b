#include "common/motion/task_path_environment.hpp"

#include <algorithm>

#include "common/environment/free_intervals.hpp"

namespace tcf::motion {
namespace {

struct Piece {
  Eigen::Vector3d from, to;
};

Eigen::Vector3d at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) {
  if (t == 0.0) return a;  // the free-world corners exactly
  if (t == 1.0) return b;
  return a + t * (b - a);
}

/// The free parts of every leg, in path order.
std::vector<Piece> free_pieces(const TaskPath& path, const environment::ObstacleSet& obstacles) {
  std::vector<Piece> pieces;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const Eigen::Vector3d& a = path.waypoints[i - 1].position_m;
    const Eigen::Vector3d& b = path.waypoints[i].position_m;
    for (const auto& [t0, t1] : environment::free_intervals(obstacles, a.head<2>(), b.head<2>())) {
      pieces.push_back({at(a, b, t0), at(a, b, t1)});
    }
  }
  return pieces;
}

/// Appends the join from `from` to `to` (excluded `from`, included `to`): straight when
/// free, else the planner's path at to's height. False when no path joins them.
bool append_join(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                 const environment::PathPlanner& planner, std::vector<Waypoint>& out) {
  if (from == to) return true;
  if (!planner.obstacles().segment_free(from.head<2>(), to.head<2>())) {
    const auto route = planner.plan(from.head<2>(), to.head<2>());
    if (!route) return false;
    for (std::size_t k = 1; k + 1 < route->size(); ++k) {
      out.push_back({Eigen::Vector3d((*route)[k].x(), (*route)[k].y(), to.z()), std::nullopt});
    }
  }
  out.push_back({to, std::nullopt});
  return true;
}

/// Some corner of the patrol square is free or within snapping reach of free space (a patrol
/// whose every corner is blocked has nothing left of the square to patrol, only bits of
/// its edges between obstacles).
bool any_corner_free(const TaskPath& path, const environment::PathPlanner& planner) {
  return std::any_of(path.waypoints.begin(), path.waypoints.end(), [&](const Waypoint& w) {
    return planner.snap(w.position_m.head<2>()).has_value();
  });
}

}  // namespace

bool same_points(const TaskPath& a, const TaskPath& b) {
  if (a.waypoints.size() != b.waypoints.size()) return false;
  for (std::size_t k = 0; k < a.waypoints.size(); ++k) {
    if (a.waypoints[k].position_m != b.waypoints[k].position_m) return false;
  }
  return true;
}

TaskPath around_obstacles(const TaskPath& path, const environment::PathPlanner& planner) {
  if (path.type != TaskType::kC && path.type != TaskType::kD) return path;
  if (planner.obstacles().empty() || path.waypoints.size() < 2) return path;
  if (path.type == TaskType::kD && !any_corner_free(path, planner)) return path;
  const std::vector<Piece> pieces = free_pieces(path, planner.obstacles());
  if (pieces.empty()) return path;
  TaskPath out;
  out.task_id = path.task_id;
  out.type = path.type;
  out.waypoints.push_back({pieces.front().from, std::nullopt});
  for (const Piece& piece : pieces) {
    std::vector<Waypoint> join;
    if (!append_join(out.waypoints.back().position_m, piece.from, planner, join)) continue;
    out.waypoints.insert(out.waypoints.end(), join.begin(), join.end());
    out.waypoints.push_back({piece.to, std::nullopt});
  }
  return out;
}

TaskPath plan_task_path(const Task& task, RobotType robot_type, const RobotTypeParams& params,
                        const Eigen::Vector3d& robot_position_m,
                        const environment::PathPlanner* planner, const PathOptions& options) {
  TaskPath path = plan_task_path(task, robot_type, params, robot_position_m, options);
  return planner != nullptr ? around_obstacles(path, *planner) : path;
}

double environment_task_cost(const Task& task, RobotType robot_type, const RobotTypeParams& params,
                             const environment::PathPlanner& planner, const PathOptions& options) {
  const TaskPath free_world = plan_task_path(task, robot_type, params, task.location, options);
  const TaskPath around = around_obstacles(free_world, planner);
  if (same_points(free_world, around)) return task.cost;
  return around.length_m() + std::max(0.0, task.cost - free_world.length_m());
}

}  // namespace tcf::motion

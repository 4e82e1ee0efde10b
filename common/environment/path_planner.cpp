#include "common/environment/path_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tcf::environment {
namespace {

constexpr int kSnapRounds = 4;  // pushes tried before a point counts as not freeable

}  // namespace

PathPlanner::PathPlanner(ObstacleSet obstacles)
    : obstacles_(std::make_shared<const ObstacleSet>(std::move(obstacles))),
      graph_(std::make_shared<const VisibilityGraph>(*obstacles_)) {}

PathPlanner::PathPlanner(const Environment& environment, const RobotClass& robot)
    : PathPlanner(ObstacleSet(environment, robot)) {}

std::optional<Eigen::Vector2d> PathPlanner::snap(const Eigen::Vector2d& p) const {
  if (obstacles_->free(p)) return p;
  if (obstacles_->clearance_m(p) <= 0.0) return std::nullopt;  // inside a real obstacle
  const double reach_m = obstacles_->radius_m() * (1.0 + 1e-5) + 1e-9;
  Eigen::Vector2d q = p;
  for (int round = 0; round < kSnapRounds; ++round) {
    // The nearest boundary point of the polygons within reach, and q pushed out from it.
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d nearest = q;
    for (const auto& polygon : obstacles_->polygons_near(q, reach_m)) {
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        const auto& a = polygon[i];
        const auto& b = polygon[(i + 1) % polygon.size()];
        const Eigen::Vector2d ab = b - a;
        const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        const Eigen::Vector2d point = a + t * ab;
        if ((q - point).norm() < best) {
          best = (q - point).norm();
          nearest = point;
        }
      }
    }
    if (best == 0.0 || !std::isfinite(best)) return std::nullopt;
    q = nearest + (q - nearest) / best * reach_m;
    if (obstacles_->free(q)) return q;
  }
  return std::nullopt;
}

std::optional<std::vector<Eigen::Vector2d>> PathPlanner::plan(const Eigen::Vector2d& from,
                                                              const Eigen::Vector2d& to) const {
  const auto start = snap(from), goal = snap(to);
  if (!start || !goal) return std::nullopt;
  std::vector<Eigen::Vector2d> path{from};
  if (*start != from) path.push_back(*start);
  if (!obstacles_->segment_free(*start, *goal)) {
    const auto chain = graph_->search(graph_->links_of(*start), graph_->links_of(*goal), *goal);
    if (!chain) return std::nullopt;
    for (const int v : *chain) path.push_back(graph_->vertices()[v]);
  }
  if (*goal != path.back()) path.push_back(*goal);
  if (to != path.back()) path.push_back(to);
  return path;
}

double PathPlanner::path_length_m(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  const auto path = plan(from, to);
  return path ? polyline_length_m(*path) : std::numeric_limits<double>::infinity();
}

double polyline_length_m(const std::vector<Eigen::Vector2d>& path) {
  double length_m = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length_m += (path[i] - path[i - 1]).norm();
  return length_m;
}

}  // namespace tcf::environment

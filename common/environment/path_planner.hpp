#pragma once
// Shortest any-angle paths for one robot class around its inflated obstacles, on the
// visibility graph. Maps plan through grid_rectangles, so one planner serves
// maps and polygons.
#include <memory>
#include <optional>
#include <vector>

#include "common/environment/visibility_graph.hpp"

namespace tcf::environment {

class PathPlanner {
 public:
  explicit PathPlanner(ObstacleSet obstacles);
  PathPlanner(const Environment& environment, const RobotClass& robot);

  const ObstacleSet& obstacles() const { return *obstacles_; }
  const VisibilityGraph& graph() const { return *graph_; }

  /// p itself when free; when p lies inside an inflated obstacle but outside every real
  /// one (a robot or task within its radius of a wall), the nearest free point, found by
  /// pushing p straight away from the nearest obstacle boundary (a few rounds when that
  /// lands near another); nothing when p is inside a real obstacle or no push frees it.
  std::optional<Eigen::Vector2d> snap(const Eigen::Vector2d& p) const;

  /// The shortest path from `from` to `to`, both ends included, every leg between them
  /// free (segment_free). An end point that had to be snapped is kept, joined to its
  /// snapped point by a leg that lies inside the inflation band (shorter than radius_m).
  /// Nothing when an end is inside a real obstacle or no path joins them.
  std::optional<std::vector<Eigen::Vector2d>> plan(const Eigen::Vector2d& from,
                                                   const Eigen::Vector2d& to) const;

  /// Length of plan(from, to), m; infinity when there is none.
  double path_length_m(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;

 private:
  std::shared_ptr<const ObstacleSet> obstacles_;  // shared: the graph points into it
  std::shared_ptr<const VisibilityGraph> graph_;
};

/// Sum of the leg lengths of a path, m.
double polyline_length_m(const std::vector<Eigen::Vector2d>& path);

}  // namespace tcf::environment

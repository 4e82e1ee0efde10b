#pragma once
// The path planning of RVO2's Roadmap example: a fixed set of roadmap vertices, an edge
// between two vertices when a disc of the agent's radius can move between them without
// entering an obstacle, and for every goal vertex the shortest roadmap distance of every
// vertex to it (Dijkstra). An agent heads for the visible vertex that minimises its straight
// distance plus that vertex's distance to the goal.
#include <Eigen/Core>
#include <vector>

#include "robot_agent/motion/obstacle_set.hpp"

namespace tcf::motion {

class Roadmap {
 public:
  /// `goals`: indices into `vertices`; obstacles must be processed.
  Roadmap(std::vector<Eigen::Vector2d> vertices, const std::vector<int>& goals,
          const ObstacleSet& obstacles, double radius_m);

  int size() const { return static_cast<int>(vertices_.size()); }
  const Eigen::Vector2d& vertex(int v) const { return vertices_[static_cast<std::size_t>(v)]; }
  /// Vertices visible from v (v itself excluded).
  const std::vector<int>& neighbors(int v) const { return edges_[static_cast<std::size_t>(v)]; }
  /// Shortest roadmap distance from vertex v to goal number g (index into `goals`); infinity
  /// if unreachable.
  double distance_to_goal(int v, int g) const;
  /// The vertex an agent at `position_m` heads for towards goal number g: visible from it and
  /// minimising |vertex - position| + distance_to_goal (first such vertex on ties); -1 if no
  /// vertex is visible.
  int next_vertex(const Eigen::Vector2d& position_m, int g, const ObstacleSet& obstacles,
                  double radius_m) const;

 private:
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<std::vector<int>> edges_;
  std::vector<std::vector<double>> to_goal_;  ///< [goal][vertex]
};

}  // namespace tcf::motion

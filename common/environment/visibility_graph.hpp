#pragma once
// The visibility graph of one ObstacleSet: vertices at the convex corners of the inflated
// obstacle outlines (a hair outside the exact inflation, so legs along an edge stay free),
// edges between vertices that see each other, kept only where both ends are tangent (no
// shortest path bends at a vertex it does not wrap around).
//
// The outlines circumscribe the inflation's arcs, so a free point can lie inside an outline:
// in the sliver between an arc and the outline edges over it (a robot that cut a corner, a
// point snapped out of a wall's inflation band). Seen from there no vertex of that outline
// is tangent (the line to it enters the outline), yet the shortest way out goes by one of
// them: the tangent test is waived for the vertices of an outline that holds the point,
// leaving their links to segment_free alone. The same holds for a vertex inside another
// obstacle's outline (close obstacles, adjacent map rectangles).
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "common/environment/obstacle_set.hpp"

namespace tcf::environment {

class VisibilityGraph {
 public:
  /// Builds the graph; vertices inside another inflated obstacle are dropped.
  explicit VisibilityGraph(const ObstacleSet& obstacles);

  /// (vertex, distance) of every vertex a free point p sees along a tangent.
  using Links = std::vector<std::pair<int, double>>;
  Links links_of(const Eigen::Vector2d& p) const;

  /// Shortest distances from the seeds (vertex, initial distance) to every vertex
  /// (Dijkstra; infinity where unreachable).
  std::vector<double> distances_from(const Links& seeds) const;

  /// Shortest vertex sequence from the seeds to the goal links (A*; links_to = links_of(goal)).
  /// Empty optional when no vertex path joins them.
  std::optional<std::vector<int>> search(const Links& seeds, const Links& links_to,
                                         const Eigen::Vector2d& goal) const;

  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  std::size_t edge_count() const { return targets_.size() / 2; }

 private:
  /// Indices of the outlines that hold p (sorted; usually none).
  std::vector<int> outlines_holding(const Eigen::Vector2d& p) const;
  /// The segment vertex -> p leaves the vertex's outline on one side (or along it), or p
  /// lies inside that outline (`holding`: outlines_holding(p)).
  bool tangent(int vertex, const Eigen::Vector2d& p, const std::vector<int>& holding) const;

  const ObstacleSet* obstacles_;
  std::vector<geometry::Polygon> outlines_;         ///< per polygon, the graph's inflated outline
  std::shared_ptr<const EdgeIndex> outline_index_;  ///< their boxes, for outlines_holding
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<int> outline_of_;                  ///< the outline each vertex is a corner of
  std::vector<Eigen::Vector2d> before_, after_;  ///< outline neighbours of each vertex
  std::vector<int> offsets_;                     ///< CSR: edges of v at offsets_[v], [v + 1]
  std::vector<int> targets_;
  std::vector<double> weights_;
};

}  // namespace tcf::environment

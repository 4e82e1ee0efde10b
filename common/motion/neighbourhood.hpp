#pragma once
// Which robots an agent is told of at each step (r<i>/truth): those within a planar
// radius. The sim finds them with a uniform grid, so a step costs O(robots + pairs) rather
// than every agent reading the whole fleet (O(robots^2) bytes per step).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace tcf::motion {

/// Planar radius, m, within which an agent learns of another robot. An agent's collision
/// avoidance looks at most AgentParams::neighbor_dist_m (15 m) far (robot_agent checks this
/// at compile time), so nothing beyond can change a velocity: results are the same as with
/// the whole fleet in view.
inline constexpr double kNeighbourhoodRadiusM = 16.0;

class NeighbourGrid {
 public:
  /// Indexes `points` (planar positions, m) in cells of side `radius_m` (> 0).
  void build(const std::vector<Eigen::Vector2d>& points, double radius_m);

  /// Indices j != i with |p_j - p_i| <= radius, ascending, into `out` (cleared first).
  void query(std::size_t i, std::vector<int>& out) const;

 private:
  std::int64_t cell_key(std::int64_t cx, std::int64_t cy) const;
  std::int64_t cell_of(const Eigen::Vector2d& p, int axis) const;

  const std::vector<Eigen::Vector2d>* points_ = nullptr;
  double radius_m_ = 1.0;
  std::vector<std::int64_t> keys_;    // cell key per point
  std::vector<int> order_;            // point indices sorted by cell key
  std::vector<std::int64_t> sorted_;  // keys_ in order_
};

}  // namespace tcf::motion

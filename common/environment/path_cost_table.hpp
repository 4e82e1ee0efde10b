#pragma once
// All-pairs planned path lengths between a list of places (task locations, robot starts)
// for one robot class: the allocation cost in a world with obstacles, computed once and looked up.
#include <vector>

#include "common/environment/path_planner.hpp"

namespace tcf::environment {

class PathCostTable {
 public:
  /// Lengths between every pair of `points` (PathPlanner::path_length_m's values up to
  /// rounding: Dijkstra from each point over the visibility graph, the points joined to it
  /// by visibility). Runs on `threads` std::threads (>= 1); the result does not depend on
  /// their number. A point inside a real obstacle is unreachable from every other one.
  PathCostTable(const PathPlanner& planner, const std::vector<Eigen::Vector2d>& points,
                int threads = 2);

  std::size_t size() const { return size_; }
  /// Path length from point i to point j, m (symmetric, 0 on the diagonal, infinity when
  /// no path joins them).
  double length_m(std::size_t i, std::size_t j) const { return lengths_m_[i * size_ + j]; }

 private:
  std::size_t size_ = 0;
  std::vector<double> lengths_m_;  ///< row-major size x size
};

}  // namespace tcf::environment

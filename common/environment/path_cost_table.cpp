#include "common/environment/path_cost_table.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <thread>

namespace tcf::environment {
namespace {

constexpr double kNoPathM = std::numeric_limits<double>::infinity();

/// Calls job(i) for i in [0, count) on `threads` threads, each i exactly once. Results go
/// to per-i slots, so their order of completion does not matter.
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& job) {
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) job(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
}

}  // namespace

PathCostTable::PathCostTable(const PathPlanner& planner, const std::vector<Eigen::Vector2d>& points,
                             int threads)
    : size_(points.size()), lengths_m_(points.size() * points.size(), kNoPathM) {
  const ObstacleSet& obstacles = planner.obstacles();
  const VisibilityGraph& graph = planner.graph();
  std::vector<std::optional<Eigen::Vector2d>> snapped(size_);
  std::vector<VisibilityGraph::Links> links(size_);
  parallel_for(size_, threads, [&](std::size_t i) {
    snapped[i] = planner.snap(points[i]);
    if (snapped[i]) links[i] = graph.links_of(*snapped[i]);
  });
  // Row i holds the pairs (i, j > i); the lower half mirrors it, so the table is symmetric.
  parallel_for(size_, threads, [&](std::size_t i) {
    lengths_m_[i * size_ + i] = 0.0;
    if (!snapped[i]) return;
    const std::vector<double> distance = graph.distances_from(links[i]);
    const double offset_i = (points[i] - *snapped[i]).norm();
    for (std::size_t j = i + 1; j < size_; ++j) {
      if (!snapped[j]) continue;
      double best = obstacles.segment_free(*snapped[i], *snapped[j])
                        ? (*snapped[j] - *snapped[i]).norm()
                        : kNoPathM;
      if (!std::isfinite(best)) {
        for (const auto& [v, d] : links[j]) best = std::min(best, distance[v] + d);
      }
      lengths_m_[i * size_ + j] = best + offset_i + (points[j] - *snapped[j]).norm();
    }
  });
  for (std::size_t i = 0; i < size_; ++i) {
    for (std::size_t j = 0; j < i; ++j) lengths_m_[i * size_ + j] = lengths_m_[j * size_ + i];
  }
}

}  // namespace tcf::environment

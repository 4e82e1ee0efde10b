#include "robot_agent/motion/roadmap.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace tcf::motion {

Roadmap::Roadmap(std::vector<Eigen::Vector2d> vertices, const std::vector<int>& goals,
                 const ObstacleSet& obstacles, double radius_m)
    : vertices_(std::move(vertices)), edges_(vertices_.size()) {
  const int n = size();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j && obstacles.visible(vertex(i), vertex(j), radius_m)) {
        edges_[static_cast<std::size_t>(i)].push_back(j);
      }
    }
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const int goal : goals) {
    std::vector<double> dist(vertices_.size(), kInf);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[static_cast<std::size_t>(goal)] = 0.0;
    queue.emplace(0.0, goal);
    while (!queue.empty()) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (d > dist[static_cast<std::size_t>(u)]) continue;  // stale entry
      for (const int v : neighbors(u)) {
        const double through = d + (vertex(v) - vertex(u)).norm();
        if (through < dist[static_cast<std::size_t>(v)]) {
          dist[static_cast<std::size_t>(v)] = through;
          queue.emplace(through, v);
        }
      }
    }
    to_goal_.push_back(std::move(dist));
  }
}

double Roadmap::distance_to_goal(int v, int g) const {
  return to_goal_[static_cast<std::size_t>(g)][static_cast<std::size_t>(v)];
}

int Roadmap::next_vertex(const Eigen::Vector2d& position_m, int g, const ObstacleSet& obstacles,
                         double radius_m) const {
  // The visible vertex of least total, the lowest index among equal totals: try the vertices
  // in order of (total, index) and take the first visible one, so that visibility (the
  // costly part) is tested for as few vertices as possible.
  thread_local std::vector<std::pair<double, int>> by_total;
  by_total.clear();
  for (int v = 0; v < size(); ++v) {
    const double total = (vertex(v) - position_m).norm() + distance_to_goal(v, g);
    if (total < std::numeric_limits<double>::infinity()) by_total.emplace_back(total, v);
  }
  std::sort(by_total.begin(), by_total.end());
  for (const auto& [total, v] : by_total) {
    if (obstacles.visible(position_m, vertex(v), radius_m)) return v;
  }
  return -1;
}

}  // namespace tcf::motion

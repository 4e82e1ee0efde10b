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
  // The visible vertex of least total, the lowest index among equal totals: take the
  // vertices in order of (total, index), each found by a scan, until one is visible, so that
  // visibility (the costly part) is tested for as few vertices as possible.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  thread_local std::vector<double> totals;
  totals.resize(vertices_.size());
  // While computing the totals, keep the first kFirst of that order sorted by insertion: the
  // visible vertex is usually among them (on Roadmap 2.9 visibility tests per call on
  // average), so the scans below seldom run.
  constexpr int kFirst = 4;
  std::pair<double, int> first[kFirst];
  int n_first = 0;
  for (int v = 0; v < size(); ++v) {
    const double total = (vertex(v) - position_m).norm() + distance_to_goal(v, g);
    totals[static_cast<std::size_t>(v)] = total;
    if (!(total < kInf) || (n_first == kFirst && !(total < first[kFirst - 1].first))) continue;
    int q = n_first < kFirst ? n_first++ : kFirst - 1;
    for (; q > 0 && total < first[q - 1].first; --q) first[q] = first[q - 1];
    first[q] = {total, v};  // v ascending: among equal totals the lower index stays first
  }
  for (int k = 0; k < n_first; ++k) {
    if (obstacles.visible(position_m, vertex(first[k].second), radius_m)) return first[k].second;
    totals[static_cast<std::size_t>(first[k].second)] = kInf;
  }
  for (;;) {
    int best = -1;
    double best_total = kInf;
    for (int v = 0; v < size(); ++v) {
      if (totals[static_cast<std::size_t>(v)] < best_total) {
        best_total = totals[static_cast<std::size_t>(v)];
        best = v;
      }
    }
    if (best < 0) return -1;  // none left that reaches the goal
    if (obstacles.visible(position_m, vertex(best), radius_m)) return best;
    totals[static_cast<std::size_t>(best)] = kInf;
  }
}

}  // namespace tcf::motion

#include "common/environment/visibility_graph.hpp"

#include <algorithm>
#include <limits>
#include <queue>

#include "common/environment/inflate.hpp"

namespace tcf::environment {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Vertices sit this much (relative) outside the exact inflation: a leg along an offset
/// edge then keeps radius_m * kOutside from the obstacle instead of touching it exactly.
constexpr double kOutside = 1e-6;

using Entry = std::pair<double, int>;  // (key, vertex): ties broken by vertex id
using MinQueue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;

}  // namespace

VisibilityGraph::VisibilityGraph(const ObstacleSet& obstacles) : obstacles_(&obstacles) {
  const double reach_m = obstacles.radius_m() * (1.0 + kOutside) + 1e-9;
  for (const auto& polygon : obstacles.polygons()) {
    outlines_.push_back(inflate(polygon, reach_m));
    const geometry::Polygon& outline = outlines_.back();
    const std::size_t n = outline.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& before = outline[(i + n - 1) % n];
      const auto& after = outline[(i + 1) % n];
      if (geometry::cross(before, outline[i], after) <= 0.0) continue;  // not convex
      if (!obstacles.free(outline[i])) continue;
      vertices_.push_back(outline[i]);
      outline_of_.push_back(static_cast<int>(outlines_.size()) - 1);
      before_.push_back(before);
      after_.push_back(after);
    }
  }
  outline_index_ = std::make_shared<const EdgeIndex>(outlines_, 0.0);
  const int count = static_cast<int>(vertices_.size());
  std::vector<std::vector<int>> holding(count);
  for (int i = 0; i < count; ++i) {
    holding[i] = outlines_holding(vertices_[i]);
    // A corner lies on its own outline: contains() may say either, and its own outline's
    // test is the tangent one anyway.
    std::erase(holding[i], outline_of_[i]);
  }
  std::vector<std::vector<std::pair<int, double>>> adjacent(count);
  for (int i = 0; i < count; ++i) {
    for (int j = i + 1; j < count; ++j) {
      if (!tangent(i, vertices_[j], holding[j]) || !tangent(j, vertices_[i], holding[i])) {
        continue;
      }
      if (!obstacles.segment_free(vertices_[i], vertices_[j])) continue;
      const double length_m = (vertices_[j] - vertices_[i]).norm();
      adjacent[i].emplace_back(j, length_m);
      adjacent[j].emplace_back(i, length_m);
    }
  }
  offsets_.push_back(0);
  for (const auto& edges : adjacent) {
    for (const auto& [to, length_m] : edges) {
      targets_.push_back(to);
      weights_.push_back(length_m);
    }
    offsets_.push_back(static_cast<int>(targets_.size()));
  }
}

std::vector<int> VisibilityGraph::outlines_holding(const Eigen::Vector2d& p) const {
  std::vector<int> holding;
  outline_index_->at_point(
      p, [](const EdgeIndex::EdgeRef&) {},
      [&](std::uint32_t id) {
        if (geometry::contains(outlines_[id], p)) holding.push_back(static_cast<int>(id));
      });
  std::sort(holding.begin(), holding.end());
  return holding;
}

bool VisibilityGraph::tangent(int vertex, const Eigen::Vector2d& p,
                              const std::vector<int>& holding) const {
  const auto& v = vertices_[vertex];
  if (geometry::cross(v, p, before_[vertex]) * geometry::cross(v, p, after_[vertex]) >= 0.0) {
    return true;
  }
  return std::binary_search(holding.begin(), holding.end(), outline_of_[vertex]);
}

VisibilityGraph::Links VisibilityGraph::links_of(const Eigen::Vector2d& p) const {
  Links links;
  if (!obstacles_->free(p)) return links;
  const std::vector<int> holding = outlines_holding(p);
  for (int v = 0; v < static_cast<int>(vertices_.size()); ++v) {
    if (tangent(v, p, holding) && obstacles_->segment_free(p, vertices_[v])) {
      links.emplace_back(v, (vertices_[v] - p).norm());
    }
  }
  return links;
}

std::vector<double> VisibilityGraph::distances_from(const Links& seeds) const {
  std::vector<double> distance(vertices_.size(), kInfinity);
  MinQueue queue;
  for (const auto& [v, d] : seeds) {
    if (d < distance[v]) queue.emplace(distance[v] = d, v);
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    for (int e = offsets_[v]; e < offsets_[v + 1]; ++e) {
      const double next = d + weights_[e];
      if (next < distance[targets_[e]]) queue.emplace(distance[targets_[e]] = next, targets_[e]);
    }
  }
  return distance;
}

std::optional<std::vector<int>> VisibilityGraph::search(const Links& seeds, const Links& links_to,
                                                        const Eigen::Vector2d& goal) const {
  const std::size_t n = vertices_.size();
  std::vector<double> distance(n, kInfinity), to_goal(n, kInfinity);
  std::vector<int> previous(n, -1);
  for (const auto& [v, d] : links_to) to_goal[v] = std::min(to_goal[v], d);
  const auto heuristic = [&](int v) { return (goal - vertices_[v]).norm(); };
  MinQueue queue;
  for (const auto& [v, d] : seeds) {
    if (d < distance[v]) queue.emplace((distance[v] = d) + heuristic(v), v);
  }
  double best_m = kInfinity;
  int last = -1;
  while (!queue.empty()) {
    const auto [key, v] = queue.top();
    queue.pop();
    if (key >= best_m) break;  // the heuristic is admissible: nothing better is left
    if (key > distance[v] + heuristic(v)) continue;
    if (distance[v] + to_goal[v] < best_m) {
      best_m = distance[v] + to_goal[v];
      last = v;
    }
    for (int e = offsets_[v]; e < offsets_[v + 1]; ++e) {
      const int to = targets_[e];
      const double next = distance[v] + weights_[e];
      if (next < distance[to]) {
        distance[to] = next;
        previous[to] = v;
        queue.emplace(next + heuristic(to), to);
      }
    }
  }
  if (last < 0) return std::nullopt;
  std::vector<int> chain;
  for (int v = last; v >= 0; v = previous[v]) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace tcf::environment

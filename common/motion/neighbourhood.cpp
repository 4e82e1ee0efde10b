#include "common/motion/neighbourhood.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tcf::motion {

std::int64_t NeighbourGrid::cell_of(const Eigen::Vector2d& p, int axis) const {
  return static_cast<std::int64_t>(std::floor(p[axis] / radius_m_));
}

std::int64_t NeighbourGrid::cell_key(std::int64_t cx, std::int64_t cy) const {
  // Cells within +-2^31 of the origin (2e9 radii): far more than any arena.
  return (cx << 32) ^ (cy & 0xffffffffLL);
}

void NeighbourGrid::build(const std::vector<Eigen::Vector2d>& points, double radius_m) {
  points_ = &points;
  radius_m_ = radius_m;
  keys_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    keys_[i] = cell_key(cell_of(points[i], 0), cell_of(points[i], 1));
  }
  order_.resize(points.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(),
            [&](int a, int b) { return keys_[a] != keys_[b] ? keys_[a] < keys_[b] : a < b; });
  sorted_.resize(points.size());
  for (std::size_t r = 0; r < order_.size(); ++r) sorted_[r] = keys_[order_[r]];
}

void NeighbourGrid::query(std::size_t i, std::vector<int>& out) const {
  out.clear();
  const std::vector<Eigen::Vector2d>& points = *points_;
  const Eigen::Vector2d& p = points[i];
  const std::int64_t cx = cell_of(p, 0);
  const std::int64_t cy = cell_of(p, 1);
  const double r2 = radius_m_ * radius_m_;
  for (std::int64_t dx = -1; dx <= 1; ++dx) {
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      const std::int64_t key = cell_key(cx + dx, cy + dy);
      auto [first, last] = std::equal_range(sorted_.begin(), sorted_.end(), key);
      for (auto it = first; it != last; ++it) {
        const int j = order_[static_cast<std::size_t>(it - sorted_.begin())];
        if (static_cast<std::size_t>(j) != i && (points[j] - p).squaredNorm() <= r2) {
          out.push_back(j);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
}

}  // namespace tcf::motion

#include "common/environment/edge_index.hpp"

#include <algorithm>
#include <cmath>

namespace tcf::environment {

EdgeIndex::EdgeIndex(const std::vector<geometry::Polygon>& polygons, double reach_m) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  double length_sum_m = 0.0;
  for (std::uint32_t p = 0; p < polygons.size(); ++p) {
    const auto& polygon = polygons[p];
    for (std::uint32_t e = 0; e < polygon.size(); ++e) {
      lo = lo.cwiseMin(polygon[e]);
      hi = hi.cwiseMax(polygon[e]);
      length_sum_m += (polygon[(e + 1) % polygon.size()] - polygon[e]).norm();
      edges_.push_back({p, e});
    }
  }
  if (edges_.empty()) return;
  origin_m_ = lo - Eigen::Vector2d::Constant(reach_m);
  const Eigen::Vector2d extent = hi - lo + Eigen::Vector2d::Constant(2.0 * reach_m);
  cell_m_ = std::max({length_sum_m / edges_.size(), reach_m, extent.maxCoeff() / 256.0, 1e-6});
  columns_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_m_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_m_)));
  cells_.assign(static_cast<std::size_t>(columns_) * rows_, {});
  cell_polygons_.assign(cells_.size(), {});
  const auto fill = [&](Eigen::Vector2d box_lo, Eigen::Vector2d box_hi, auto&& add) {
    const int c0 = cell_of(box_lo.x(), origin_m_.x(), columns_);
    const int c1 = cell_of(box_hi.x(), origin_m_.x(), columns_);
    const int r0 = cell_of(box_lo.y(), origin_m_.y(), rows_);
    const int r1 = cell_of(box_hi.y(), origin_m_.y(), rows_);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) add(static_cast<std::size_t>(r) * columns_ + c);
    }
  };
  const Eigen::Vector2d grow = Eigen::Vector2d::Constant(reach_m);
  for (std::uint32_t id = 0; id < edges_.size(); ++id) {
    const auto& polygon = polygons[edges_[id].polygon];
    const auto& a = polygon[edges_[id].edge];
    const auto& b = polygon[(edges_[id].edge + 1) % polygon.size()];
    fill(a.cwiseMin(b) - grow, a.cwiseMax(b) + grow,
         [&](std::size_t c) { cells_[c].push_back(id); });
  }
  for (std::uint32_t p = 0; p < polygons.size(); ++p) {
    Eigen::Vector2d box_lo = Eigen::Vector2d::Constant(INFINITY), box_hi = -box_lo;
    for (const auto& v : polygons[p]) {
      box_lo = box_lo.cwiseMin(v);
      box_hi = box_hi.cwiseMax(v);
    }
    fill(box_lo, box_hi, [&](std::size_t c) { cell_polygons_[c].push_back(p); });
  }
}

int EdgeIndex::cell_of(double value, double origin, int count) const {
  return std::clamp(static_cast<int>(std::floor((value - origin) / cell_m_)), 0, count - 1);
}

void EdgeIndex::at_point(const Eigen::Vector2d& p, const std::function<void(const EdgeRef&)>& edge,
                         const std::function<void(std::uint32_t)>& polygon) const {
  if (edges_.empty()) return;
  const Eigen::Vector2d local = (p - origin_m_) / cell_m_;
  if (local.x() < 0 || local.y() < 0 || local.x() >= columns_ || local.y() >= rows_) return;
  const auto index = static_cast<std::size_t>(local.y()) * columns_ + static_cast<int>(local.x());
  for (const std::uint32_t id : cells_[index]) edge(edges_[id]);
  for (const std::uint32_t id : cell_polygons_[index]) polygon(id);
}

namespace {

/// Liang-Barsky: clips the segment p + t d, t in [0, 1], to [0, w] x [0, h]; false if it
/// misses the box.
bool clip(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double w, double h, double& t0,
          double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double q[4] = {p.x(), w - p.x(), p.y(), h - p.y()};
  const double dp[4] = {-d.x(), d.x(), -d.y(), d.y()};
  for (int i = 0; i < 4; ++i) {
    if (dp[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / dp[i];
    if (dp[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
  }
  return t0 <= t1;
}

}  // namespace

bool EdgeIndex::along(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const std::function<bool(const EdgeRef&)>& edge) const {
  if (edges_.empty()) return true;
  // Amanatides-Woo traversal of the cells the segment crosses, after clipping it to the
  // grid (no edge comes near the outside of it).
  const Eigen::Vector2d pa = (a - origin_m_) / cell_m_, pb = (b - origin_m_) / cell_m_;
  const Eigen::Vector2d d = pb - pa;
  double t0 = 0.0, t1 = 1.0;
  if (!clip(pa, d, columns_, rows_, t0, t1)) return true;
  const Eigen::Vector2d start = pa + t0 * d, end = pa + t1 * d;
  int c = std::clamp(static_cast<int>(std::floor(start.x())), 0, columns_ - 1);
  int r = std::clamp(static_cast<int>(std::floor(start.y())), 0, rows_ - 1);
  const int c_end = std::clamp(static_cast<int>(std::floor(end.x())), 0, columns_ - 1);
  const int r_end = std::clamp(static_cast<int>(std::floor(end.y())), 0, rows_ - 1);
  const int step_c = d.x() > 0 ? 1 : -1, step_r = d.y() > 0 ? 1 : -1;
  // Parameter (of a -> b) at which the segment crosses the next column / row boundary.
  const auto next_t = [&](double from, int cell, int step, double delta) {
    if (delta == 0.0) return static_cast<double>(INFINITY);
    return ((step > 0 ? cell + 1 : cell) - from) / delta;
  };
  double t_c = next_t(pa.x(), c, step_c, d.x());
  double t_r = next_t(pa.y(), r, step_r, d.y());
  const double dt_c = d.x() != 0 ? std::fabs(1.0 / d.x()) : INFINITY;
  const double dt_r = d.y() != 0 ? std::fabs(1.0 / d.y()) : INFINITY;
  for (int guard = 0; guard < 2 * (columns_ + rows_) + 4; ++guard) {
    for (const std::uint32_t id : cell(c, r)) {
      if (!edge(edges_[id])) return false;
    }
    if ((c == c_end && r == r_end) || std::min(t_c, t_r) > t1) break;
    if (t_c < t_r) {
      t_c += dt_c;
      c += step_c;
    } else {
      t_r += dt_r;
      r += step_r;
    }
    if (c < 0 || r < 0 || c >= columns_ || r >= rows_) break;
  }
  return true;
}

}  // namespace tcf::environment

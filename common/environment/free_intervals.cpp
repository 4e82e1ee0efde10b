#include "common/environment/free_intervals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/environment/inflate.hpp"

namespace tcf::environment {
namespace {

using Interval = std::pair<double, double>;

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

/// {t : lo <= alpha + beta t <= hi}, possibly empty (first > second) or unbounded.
Interval linear_band(double alpha, double beta, double lo, double hi) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (beta == 0.0) return alpha >= lo && alpha <= hi ? Interval{-kInf, kInf} : Interval{1, 0};
  double t0 = (lo - alpha) / beta, t1 = (hi - alpha) / beta;
  if (t0 > t1) std::swap(t0, t1);
  return {t0, t1};
}

/// {t : |a + t d - c| <= r}: the line through a disc.
void add_disc(const Eigen::Vector2d& a, const Eigen::Vector2d& d, const Eigen::Vector2d& c,
              double r, std::vector<Interval>& out) {
  const Eigen::Vector2d f = a - c;
  const double qa = d.squaredNorm(), qb = f.dot(d), qc = f.squaredNorm() - r * r;
  const double disc = qb * qb - qa * qc;
  if (disc < 0.0) return;
  const double root = std::sqrt(disc);
  out.emplace_back((-qb - root) / qa, (-qb + root) / qa);
}

/// The points within r of edge [p, q] whose projection falls on it (the capsule's body).
void add_band(const Eigen::Vector2d& a, const Eigen::Vector2d& d, const Eigen::Vector2d& p,
              const Eigen::Vector2d& q, double r, std::vector<Interval>& out) {
  const Eigen::Vector2d e = q - p, f = a - p;
  const double ee = e.squaredNorm(), len = std::sqrt(ee);
  if (ee == 0.0) return;
  const Interval along = linear_band(f.dot(e), d.dot(e), 0.0, ee);
  const Interval across = linear_band(cross(f, e), cross(d, e), -r * len, r * len);
  const Interval both{std::max(along.first, across.first), std::min(along.second, across.second)};
  if (both.first <= both.second) out.push_back(both);
}

/// Where the line is inside the polygon: crossings with its edges, paired (even-odd rule).
void add_inside(const Eigen::Vector2d& a, const Eigen::Vector2d& d,
                const geometry::Polygon& polygon, std::vector<Interval>& out) {
  const Eigen::Vector2d n(-d.y(), d.x());
  std::vector<double> crossings;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % polygon.size()];
    const double sp = n.dot(p - a), sq = n.dot(q - a);
    if ((sp > 0.0) == (sq > 0.0)) continue;
    const Eigen::Vector2d x = p + (q - p) * (sp / (sp - sq));
    crossings.push_back(d.dot(x - a) / d.squaredNorm());
  }
  std::sort(crossings.begin(), crossings.end());
  for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
    out.emplace_back(crossings[k], crossings[k + 1]);
  }
}

}  // namespace

std::vector<Interval> free_intervals(const ObstacleSet& obstacles, const Eigen::Vector2d& a,
                                     const Eigen::Vector2d& b, double margin_m) {
  const Eigen::Vector2d d = b - a;
  const double length_m = d.norm();
  if (length_m == 0.0)
    return obstacles.free(a) ? std::vector<Interval>{{0.0, 1.0}} : std::vector<Interval>{};
  const double r = obstacles.radius_m();
  // The visibility graph's outline (visibility_graph.cpp) circumscribes the corner arcs;
  // the slivers between arcs and outline count as blocked too. The graph links points there
  // now; the slivers stay blocked all the same: dropping them would change the raster and
  // patrol paths (campus-detours' trajectory) to cover at most 0.08 r more at a corner.
  const double reach_m = r * (1.0 + 1e-6) + 1e-9;
  const Eigen::Vector2d lo = a.cwiseMin(b).array() - 2.0 * reach_m;
  const Eigen::Vector2d hi = a.cwiseMax(b).array() + 2.0 * reach_m;
  std::vector<Interval> blocked;
  for (const geometry::Polygon& polygon : obstacles.polygons()) {
    Eigen::Vector2d box_lo = polygon.front(), box_hi = polygon.front();
    for (const Eigen::Vector2d& p : polygon) {
      box_lo = box_lo.cwiseMin(p);
      box_hi = box_hi.cwiseMax(p);
    }
    if ((box_lo.array() > hi.array()).any() || (box_hi.array() < lo.array()).any()) continue;
    add_inside(a, d, polygon, blocked);
    if (r <= 0.0) continue;
    add_inside(a, d, inflate(polygon, reach_m), blocked);
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      add_disc(a, d, polygon[i], r, blocked);
      add_band(a, d, polygon[i], polygon[(i + 1) % polygon.size()], r, blocked);
    }
  }
  std::sort(blocked.begin(), blocked.end());
  const double margin_t = margin_m / length_m;
  std::vector<Interval> free;
  double from = 0.0;  // start of the free part being built
  bool from_blocked = false;
  for (const Interval& part : blocked) {
    if (part.second < 0.0 || part.first > 1.0) continue;
    if (part.first > from) {
      const double lo = from_blocked ? from + margin_t : from;
      const double hi = part.first - margin_t;
      if (hi > lo) free.emplace_back(lo, hi);
    }
    if (part.second >= from) {
      from = part.second;
      from_blocked = true;
    }
  }
  if (from < 1.0) {
    const double lo = from_blocked ? from + margin_t : from;
    if (1.0 > lo) free.emplace_back(lo, 1.0);
  }
  return free;
}

}  // namespace tcf::environment

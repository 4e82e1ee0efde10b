#include "robot_agent/perception/kmeans.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace tcf::perception {
namespace {

double squared(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).squaredNorm(); }

// Labels p with the centre nearest to it (the first of equals; kept when none is nearer than
// infinity) and returns the squared distance.
double assign_nearest(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& centers,
                      int& label) {
  double best = std::numeric_limits<double>::infinity();
  for (int m = 0; m < static_cast<int>(centers.size()); ++m) {
    const double d = squared(p, centers[m]);
    if (d < best) {
      best = d;
      label = m;
    }
  }
  return best;
}

// k-means++ seeding: each next centre drawn with probability proportional to D(x)^2.
std::vector<Eigen::Vector2d> seed_plus_plus(const std::vector<Eigen::Vector2d>& points, int n,
                                            Rng& rng) {
  std::vector<Eigen::Vector2d> centers;
  centers.push_back(points[uniform_int(rng, 0, static_cast<int>(points.size()) - 1)]);
  std::vector<double> d2(points.size(), std::numeric_limits<double>::infinity());
  while (static_cast<int>(centers.size()) < n) {
    double total = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      d2[i] = std::min(d2[i], squared(points[i], centers.back()));
      total += d2[i];
    }
    std::size_t pick = 0;
    if (total <= 0.0) {
      pick = static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(points.size()) - 1));
    } else {
      double target = uniform01(rng) * total;
      for (pick = 0; pick + 1 < points.size(); ++pick) {
        target -= d2[pick];
        if (target < 0.0) break;
      }
    }
    centers.push_back(points[pick]);
  }
  return centers;
}

KMeansResult lloyd(const std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d> centers,
                   const KMeansParams& params) {
  KMeansResult r;
  const int n = static_cast<int>(centers.size());
  r.labels.assign(points.size(), 0);
  for (int it = 0; it < params.max_iterations; ++it) {
    for (std::size_t i = 0; i < points.size(); ++i) {  // assignment step
      assign_nearest(points[i], centers, r.labels[i]);
    }
    std::vector<Eigen::Vector2d> sums(n, Eigen::Vector2d::Zero());
    std::vector<int> counts(n, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      sums[r.labels[i]] += points[i];
      ++counts[r.labels[i]];
    }
    double moved = 0.0;
    for (int m = 0; m < n; ++m) {  // update step; an empty cluster keeps its centre
      if (counts[m] == 0) continue;
      const Eigen::Vector2d c = sums[m] / counts[m];
      moved = std::max(moved, (c - centers[m]).norm());
      centers[m] = c;
    }
    if (moved <= params.tolerance_m) break;
  }
  r.counts.assign(n, 0);
  r.inertia = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double best = assign_nearest(points[i], centers, r.labels[i]);
    ++r.counts[r.labels[i]];
    r.inertia += best;  // eq. 4.46
  }
  r.centers = std::move(centers);
  return r;
}

}  // namespace

KMeansResult kmeans(const std::vector<Eigen::Vector2d>& points, int n, Rng& rng,
                    const KMeansParams& params) {
  if (points.empty()) return {};
  if (n < 1) throw std::invalid_argument("kmeans: n must be >= 1");
  if (params.restarts < 1 || params.max_iterations < 1) {
    throw std::invalid_argument("kmeans: restarts and max_iterations must be >= 1");
  }
  n = std::min<int>(n, static_cast<int>(points.size()));
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  for (int s = 0; s < params.restarts; ++s) {
    KMeansResult r = lloyd(points, seed_plus_plus(points, n, rng), params);
    if (r.inertia < best.inertia) best = std::move(r);
  }
  return best;
}

}  // namespace tcf::perception

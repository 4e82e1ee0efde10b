#pragma once
// The thesis's filter (eq. 4.46): k-means with a known number of POIs n over the raw xy
// estimates, minimising the inertia I. Lloyd iterations from k-means++ seeds, best of
// several restarts; every random choice from the Rng passed in.
#include <Eigen/Core>
#include <vector>

#include "common/core/rng.hpp"

namespace tcf::perception {

struct KMeansParams {
  int restarts = 10;          ///< independent k-means++ starts; the lowest inertia wins, >= 1
  int max_iterations = 300;   ///< Lloyd iterations per start, >= 1
  double tolerance_m = 1e-9;  ///< stop when no centre moves more than this (m), >= 0
};

struct KMeansResult {
  std::vector<Eigen::Vector2d> centers;  ///< T* = the n cluster centres (x_m, y_m)
  std::vector<int> labels;               ///< cluster of each point
  std::vector<int> counts;               ///< points per cluster
  double inertia = 0.0;                  ///< I of eq. 4.46 (m^2)
};

/// Clusters `points` into n = min(n, points.size()) clusters. n >= 1 unless points is empty.
KMeansResult kmeans(const std::vector<Eigen::Vector2d>& points, int n, Rng& rng,
                    const KMeansParams& params = {});

}  // namespace tcf::perception

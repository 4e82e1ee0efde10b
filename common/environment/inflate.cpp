#include "common/environment/inflate.hpp"

#include <cmath>

namespace tcf::environment {
namespace {

/// Outward unit normal of the edge a -> b of a counter-clockwise polygon (its right side).
Eigen::Vector2d outward_normal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  return {d.y(), -d.x()};
}

}  // namespace

geometry::Polygon inflate(const geometry::Polygon& polygon, double radius_m,
                          double max_arc_step_rad) {
  const std::size_t n = polygon.size();
  geometry::Polygon outline;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& v = polygon[i];
    const Eigen::Vector2d n0 = outward_normal(polygon[(i + n - 1) % n], v);
    const Eigen::Vector2d n1 = outward_normal(v, polygon[(i + 1) % n]);
    const double turn_rad = std::atan2(n0.x() * n1.y() - n0.y() * n1.x(), n0.dot(n1));
    if (turn_rad <= 0.0) {
      // Concave or straight: where the two offset edges meet.
      outline.push_back(v + radius_m * (n0 + n1) / (1.0 + n0.dot(n1)));
      continue;
    }
    // Convex: tangents to the arc at m + 1 evenly spaced angles meet at m points.
    const int pieces = static_cast<int>(std::ceil(turn_rad / max_arc_step_rad - 1e-12));
    const double step_rad = turn_rad / pieces;
    const double start_rad = std::atan2(n0.y(), n0.x());
    const double reach_m = radius_m / std::cos(step_rad / 2.0);
    for (int k = 0; k < pieces; ++k) {
      const double angle = start_rad + (k + 0.5) * step_rad;
      outline.push_back(v + reach_m * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
  }
  return outline;
}

}  // namespace tcf::environment

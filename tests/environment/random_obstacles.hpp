#pragma once
// Seeded random obstacle sets for the property tests: star-shaped simple polygons (convex
// and concave) scattered in a square, allowed to overlap.
#include <cmath>
#include <vector>

#include "common/core/rng.hpp"
#include "common/geometry/polygon.hpp"

namespace tcf::environment::test {

inline geometry::Polygon random_star(Rng& rng, const Eigen::Vector2d& centre, double size_m) {
  const int corners = uniform_int(rng, 3, 8);
  const double turn_rad = uniform01(rng) * 2 * M_PI;
  geometry::Polygon polygon;
  for (int k = 0; k < corners; ++k) {
    // Sorted angles about the centre and radii > 0: simple, counter-clockwise.
    const double angle = turn_rad + 2 * M_PI * (k + 0.8 * uniform01(rng)) / corners;
    const double radius = size_m * (0.3 + 0.7 * uniform01(rng));
    polygon.push_back(centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return polygon;
}

inline std::vector<geometry::Polygon> random_obstacles(Rng& rng, int count, double side_m) {
  std::vector<geometry::Polygon> polygons;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d centre(uniform01(rng) * side_m, uniform01(rng) * side_m);
    polygons.push_back(random_star(rng, centre, 0.5 + 2.5 * uniform01(rng)));
  }
  return polygons;
}

inline Eigen::Vector2d random_point(Rng& rng, double side_m) {
  return {uniform01(rng) * side_m, uniform01(rng) * side_m};
}

}  // namespace tcf::environment::test

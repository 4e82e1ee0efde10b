// Properties of the planner over seeded random polygon sets: a path never enters an inflated
// obstacle (every leg segment_free, every waypoint free); its length is the shortest over
// the full visibility graph (every vertex pair, no tangent pruning: a brute-force
// reference), also from and to points in the slivers between the inflation's arcs and the
// outlines over them; grid and polygon forms of the same geometry agree within one cell.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "common/environment/grid_polygons.hpp"
#include "common/environment/inflate.hpp"
#include "common/environment/path_planner.hpp"
#include "tests/environment/random_obstacles.hpp"

namespace tcf::environment {
namespace {

/// Dijkstra over every pair of {from, to, graph vertices} that sees each other: O(V^2).
double brute_force_length(const PathPlanner& planner, const Eigen::Vector2d& from,
                          const Eigen::Vector2d& to) {
  std::vector<Eigen::Vector2d> points{from, to};
  for (const auto& v : planner.graph().vertices()) points.push_back(v);
  const std::size_t n = points.size();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<bool> done(n, false);
  distance[0] = 0.0;
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && (u == n || distance[i] < distance[u])) u = i;
    }
    if (u == n || !std::isfinite(distance[u])) break;
    done[u] = true;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double through = distance[u] + (points[v] - points[u]).norm();
      if (through < distance[v] && planner.obstacles().segment_free(points[u], points[v])) {
        distance[v] = through;
      }
    }
  }
  return distance[1];
}

TEST(PlannerProperty, paths_stay_free_and_are_shortest_on_random_polygon_sets) {
  Rng rng(2020);
  int paths = 0, blocked = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const double radius = 0.1 + 0.5 * uniform01(rng);
    const PathPlanner planner(ObstacleSet(test::random_obstacles(rng, 12, 20.0), radius));
    for (int pair = 0; pair < 6; ++pair) {
      Eigen::Vector2d from = test::random_point(rng, 20.0), to = test::random_point(rng, 20.0);
      while (!planner.obstacles().free(from)) from = test::random_point(rng, 20.0);
      while (!planner.obstacles().free(to)) to = test::random_point(rng, 20.0);
      const auto path = planner.plan(from, to);
      const double reference_m = brute_force_length(planner, from, to);
      if (!path) {
        EXPECT_EQ(reference_m, INFINITY) << "trial " << trial;
        ++blocked;
        continue;
      }
      ++paths;
      EXPECT_EQ(path->front(), from);
      EXPECT_EQ(path->back(), to);
      for (std::size_t k = 0; k + 1 < path->size(); ++k) {
        EXPECT_TRUE(planner.obstacles().free((*path)[k])) << "trial " << trial;
        EXPECT_TRUE(planner.obstacles().segment_free((*path)[k], (*path)[k + 1]))
            << "trial " << trial << " leg " << k;
      }
      EXPECT_NEAR(polyline_length_m(*path), reference_m, 1e-9) << "trial " << trial;
      EXPECT_GE(polyline_length_m(*path), (to - from).norm() - 1e-12);
    }
  }
  EXPECT_GT(paths, 100);  // the sets are mostly passable: the property was exercised
}

/// A free point inside the planner's outline of a random convex corner: at up to
/// 1 / cos(22.5 deg) times the radius from it, over the corner's exterior angle (the sliver
/// between the arc and the outline), or nothing after a few tries.
std::optional<Eigen::Vector2d> sliver_point(Rng& rng,
                                            const std::vector<geometry::Polygon>& polygons,
                                            const PathPlanner& planner) {
  const double r = planner.obstacles().radius_m();
  for (int attempt = 0; attempt < 200; ++attempt) {
    const auto& polygon = polygons[uniform_int(rng, 0, static_cast<int>(polygons.size()) - 1)];
    const std::size_t n = polygon.size(), k = uniform_int(rng, 0, static_cast<int>(n) - 1);
    const Eigen::Vector2d &a = polygon[(k + n - 1) % n], &v = polygon[k], &b = polygon[(k + 1) % n];
    if (geometry::cross(a, v, b) <= 0.0) continue;  // concave: no arc
    const Eigen::Vector2d da = (v - a).normalized(), db = (b - v).normalized();
    const double from_rad = std::atan2(-da.x(), da.y()), to_rad = std::atan2(-db.x(), db.y());
    double turn_rad = to_rad - from_rad;
    while (turn_rad < 0.0) turn_rad += 2 * M_PI;
    const double angle = from_rad + uniform01(rng) * turn_rad;
    const double distance_m = r * (1.0 + 0.0824 * uniform01(rng));
    const Eigen::Vector2d p = v + distance_m * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    if (planner.obstacles().free(p) && geometry::contains(inflate(polygon, r), p)) return p;
  }
  return std::nullopt;
}

TEST(PlannerProperty, from_and_to_the_slivers_inside_outlines_paths_are_shortest_too) {
  Rng rng(2021);
  int paths = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const double radius = 0.1 + 0.5 * uniform01(rng);
    const auto polygons = test::random_obstacles(rng, 12, 20.0);
    const PathPlanner planner(ObstacleSet(polygons, radius));
    for (int pair = 0; pair < 6; ++pair) {
      const auto from = sliver_point(rng, polygons, planner);
      const auto to = sliver_point(rng, polygons, planner);
      if (!from || !to) continue;
      const auto path = planner.plan(*from, *to);
      const double reference_m = brute_force_length(planner, *from, *to);
      if (!path) {
        EXPECT_EQ(reference_m, INFINITY) << "trial " << trial << " pair " << pair;
        continue;
      }
      ++paths;
      for (std::size_t k = 0; k + 1 < path->size(); ++k) {
        EXPECT_TRUE(planner.obstacles().segment_free((*path)[k], (*path)[k + 1]))
            << "trial " << trial << " leg " << k;
      }
      EXPECT_NEAR(polyline_length_m(*path), reference_m, 1e-9)
          << "trial " << trial << " pair " << pair;
    }
  }
  EXPECT_GT(paths, 80);
}

/// The polygons rasterised: a cell is occupied when its centre is inside one.
OccupancyGrid rasterised(const std::vector<geometry::Polygon>& polygons, double side_m,
                         double cell_m) {
  OccupancyGrid grid;
  grid.resolution_m = cell_m;
  grid.width_cells = grid.height_cells = static_cast<int>(side_m / cell_m);
  for (int row = 0; row < grid.height_cells; ++row) {
    for (int column = 0; column < grid.width_cells; ++column) {
      const Eigen::Vector2d centre = cell_m * Eigen::Vector2d(column + 0.5, row + 0.5);
      bool inside = false;
      for (const auto& polygon : polygons) inside = inside || geometry::contains(polygon, centre);
      grid.occupied.push_back(inside);
    }
  }
  return grid;
}

TEST(PlannerProperty, grid_and_polygon_forms_agree_within_a_cell) {
  Rng rng(33);
  const double cell_m = 0.05;
  int compared = 0;
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<geometry::Polygon> polygons;
    for (int i = 0; i < 4; ++i) {
      polygons.push_back(test::random_star(
          rng, test::random_point(rng, 8.0) + Eigen::Vector2d(1, 1), 1.0 + uniform01(rng)));
    }
    const PathPlanner exact(ObstacleSet(polygons, 0.3));
    const PathPlanner gridded(
        ObstacleSet(grid_rectangles(rasterised(polygons, 10.0, cell_m)), 0.3));
    for (int pair = 0; pair < 5; ++pair) {
      const Eigen::Vector2d from = test::random_point(rng, 10.0),
                            to = test::random_point(rng, 10.0);
      // Ends a cell clear in both forms, so neither needs snapping.
      if (exact.obstacles().clearance_m(from) < 0.3 + 2 * cell_m ||
          exact.obstacles().clearance_m(to) < 0.3 + 2 * cell_m) {
        continue;
      }
      const double a = exact.path_length_m(from, to), b = gridded.path_length_m(from, to);
      if (!std::isfinite(a) || !std::isfinite(b)) {
        EXPECT_EQ(std::isfinite(a), std::isfinite(b)) << "trial " << trial;
        continue;
      }
      EXPECT_NEAR(a, b, cell_m) << "trial " << trial << " pair " << pair;
      ++compared;
    }
  }
  EXPECT_GE(compared, 8);
}

}  // namespace
}  // namespace tcf::environment

// Hand-computed shortest paths: a square in the way (point robot exact, disc robot against
// the exact Minkowski length), a corridor that fits or not, no path.
#include <gtest/gtest.h>

#include <cmath>

#include "common/environment/path_planner.hpp"

namespace tcf::environment {
namespace {

using geometry::Polygon;

Polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// From s, tangent to the circle (c, r) and around it to its top point (c + (0, r)): the
/// exact lengths of the straight and the arc part of the shortest path past a
/// disc-inflated corner at c.
struct Wrap {
  double tangent_m;
  double arc_m;
};
Wrap tangent_and_arc_to_top(const Eigen::Vector2d& s, const Eigen::Vector2d& c, double r) {
  const Eigen::Vector2d cs = s - c;
  const double tangent_m = std::sqrt(cs.squaredNorm() - r * r);
  // The tangent point's angle about c (s is below-left of c, the path passes above it).
  const double touch_rad = std::atan2(cs.y(), cs.x()) + 2 * M_PI - std::acos(r / cs.norm());
  return {tangent_m, r * (touch_rad - M_PI / 2)};
}

/// inflate() circumscribes arcs in steps of at most 45 degrees: an arc of length a becomes
/// at most a / cos(22.5 deg) long.
constexpr double kArcExcess = 1.0 / 0.92387953251128674 - 1.0;

TEST(PathPlanner, point_robot_goes_over_the_corners_of_a_square) {
  const PathPlanner planner(ObstacleSet({box(-1, -1, 1, 1)}, 0.0));
  // (-3, 0) -> (-1, 1) -> (1, 1) -> (3, 0): 2 sqrt(5) + 2.
  EXPECT_NEAR(planner.path_length_m({-3, 0}, {3, 0}), 2 * std::sqrt(5.0) + 2, 1e-6);
  const auto path = planner.plan({-3, 0}, {3, 0});
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 4u);
  EXPECT_NEAR(std::fabs((*path)[1].y()), 1.0, 1e-6);
  EXPECT_NEAR(planner.path_length_m({-3, 2}, {3, 2}), 6.0, 1e-12);  // in plain sight
}

TEST(PathPlanner, disc_robot_is_within_the_arc_approximation_of_the_exact_length) {
  const double r = 0.5;
  const PathPlanner planner(ObstacleSet({box(-1, -1, 1, 1)}, r));
  // Exact: tangent + arc at each top corner, the top edge's 2 m between.
  const Wrap wrap = tangent_and_arc_to_top({-3, 0}, {-1, 1}, r);
  const double exact_m = 2 * (wrap.tangent_m + wrap.arc_m) + 2.0;
  EXPECT_NEAR(exact_m, 7.048, 1e-3);
  const double planned_m = planner.path_length_m({-3, 0}, {3, 0});
  EXPECT_GE(planned_m, exact_m);
  EXPECT_LE(planned_m, exact_m + 2 * wrap.arc_m * kArcExcess);
}

TEST(PathPlanner, a_corridor_wide_enough_is_driven_straight_else_walked_around) {
  const std::vector<Polygon> walls{box(0, 1, 10, 2), box(0, -2, 10, -1)};
  EXPECT_NEAR(PathPlanner(ObstacleSet(walls, 0.5)).path_length_m({-1, 0}, {11, 0}), 12.0, 1e-12);
  // Radius 1.05 needs 2.1 m of the corridor's 2: round the upper wall (or, the same by
  // symmetry, the lower one).
  const double r = 1.05;
  const Wrap wrap = tangent_and_arc_to_top({-1, 0}, {0, 2}, r);
  const double exact_m = 2 * (wrap.tangent_m + wrap.arc_m) + 10.0;
  const double planned_m = PathPlanner(ObstacleSet(walls, r)).path_length_m({-1, 0}, {11, 0});
  EXPECT_GE(planned_m, exact_m);
  EXPECT_LE(planned_m, exact_m + 2 * wrap.arc_m * kArcExcess);
}

TEST(PathPlanner, no_path_out_of_a_closed_room_is_infinite) {
  const std::vector<Polygon> room{box(-5, -5, 5, -4), box(-5, 4, 5, 5), box(-5, -4, -4, 4),
                                  box(4, -4, 5, 4)};
  const PathPlanner planner(ObstacleSet(room, 0.3));
  EXPECT_EQ(planner.path_length_m({0, 0}, {10, 0}), INFINITY);
  EXPECT_FALSE(planner.plan({0, 0}, {10, 0}));
  EXPECT_NEAR(planner.path_length_m({0, 0}, {1, 1}), std::sqrt(2.0), 1e-12);  // inside: fine
  EXPECT_FALSE(planner.plan({-4.5, 0}, {0, 0}));                              // from inside a wall
}

TEST(PathPlanner, an_end_within_the_radius_of_a_wall_is_snapped_out_and_kept) {
  const PathPlanner planner(ObstacleSet({box(-1, -1, 1, 1)}, 0.5));
  const Eigen::Vector2d near_wall(1.2, 0.0);  // 0.2 m from the wall, inside the 0.5 band
  const auto snapped = planner.snap(near_wall);
  ASSERT_TRUE(snapped);
  EXPECT_NEAR(snapped->x(), 1.5, 1e-4);
  EXPECT_NEAR(snapped->y(), 0.0, 1e-12);
  const auto path = planner.plan(near_wall, {3, 0});
  ASSERT_TRUE(path);
  EXPECT_EQ(path->front(), near_wall);
  EXPECT_NEAR(polyline_length_m(*path), 1.8, 1e-9);
  EXPECT_FALSE(planner.snap({0.5, 0}));  // inside the real square
}

}  // namespace
}  // namespace tcf::environment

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

/// A point of the sliver between the inflation's arc at the square's corner c and the
/// outline's corner over it (inflate() at 45 degree steps: outline corners at 22.5 and
/// 67.5 degrees about c, r / cos(22.5 deg) from it): free, yet inside the outline.
Eigen::Vector2d in_sliver(const Eigen::Vector2d& c, double angle_rad, double distance_m) {
  return c + distance_m * Eigen::Vector2d(std::cos(angle_rad), std::sin(angle_rad));
}

TEST(PathPlanner, from_the_sliver_between_arc_and_outline_it_goes_by_the_corner_over_it) {
  // Square (-1, -1)-(1, 1), r 0.5. s sits 0.52 m from the corner (1, 1) at 22.5 degrees,
  // g mirrored at (-1, 1): 0.02 m outside the exact inflation, 0.0212 m inside the outline.
  // No vertex of the square's outline is tangent seen from inside it, so the tangent test
  // alone left s and g without links: no path at all (a detour when another obstacle was
  // in sight). The shortest graph path: s radially out to the outline corner w at 22.5
  // degrees, along the outline to its corner at 67.5 degrees, across the top, and mirrored
  // down to g (the graph's corners sit at r' = r (1 + 1e-6) + 1e-9).
  const double r = 0.5, t = std::tan(M_PI / 8);
  const PathPlanner planner(ObstacleSet({box(-1, -1, 1, 1)}, r));
  const Eigen::Vector2d s = in_sliver({1, 1}, M_PI / 8, 0.52);
  const Eigen::Vector2d g = in_sliver({-1, 1}, M_PI - M_PI / 8, 0.52);
  ASSERT_TRUE(planner.obstacles().free(s));
  ASSERT_TRUE(planner.obstacles().free(g));
  const double r_graph = r * (1 + 1e-6) + 1e-9;
  const double reach_m = r_graph / std::cos(M_PI / 8);
  const double expected_m = 2 * (reach_m - 0.52) + 2 * (2 * r_graph * t) + 2 * (1 + r_graph * t);
  EXPECT_NEAR(expected_m, 3.28503, 1e-5);
  const auto path = planner.plan(s, g);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->size(), 6u);
  EXPECT_NEAR(polyline_length_m(*path), expected_m, 1e-9);
  for (std::size_t k = 0; k + 1 < path->size(); ++k) {
    EXPECT_TRUE(planner.obstacles().segment_free((*path)[k], (*path)[k + 1])) << k;
  }
  // Within the arc approximation of the exact length: the tangent from s to the arc, the
  // arc to the top (90 degrees), the 2 m top edge, mirrored.
  const double tangent_m = std::sqrt(0.52 * 0.52 - r * r);
  const double arc_m = r * (M_PI / 2 - (M_PI / 8 + std::acos(r / 0.52)));
  const double exact_m = 2 * (tangent_m + arc_m) + 2.0;
  EXPECT_GT(expected_m, exact_m);
  EXPECT_LT(expected_m, 1.04 * exact_m);  // 3.285 against 3.185
}

TEST(PathPlanner, from_the_sliver_down_the_side_it_leaves_by_the_corner_over_it) {
  // From the same s to (1.5 + 2e-6, -3), just outside the square's inflated right side: the
  // straight leg cuts the arc at (1, 1) (it passes x 1.4813 at y 1, 0.4813 m from the
  // corner), so s goes radially out to the outline corner w at 22.5 degrees and from there
  // straight down along the outline's side x = 1 + r' (w sees the goal: x rises by 1.5e-6).
  const PathPlanner planner(ObstacleSet({box(-1, -1, 1, 1)}, 0.5));
  const Eigen::Vector2d s = in_sliver({1, 1}, M_PI / 8, 0.52), goal(1.5 + 2e-6, -3);
  const double r_graph = 0.5 * (1 + 1e-6) + 1e-9;
  const Eigen::Vector2d w = in_sliver({1, 1}, M_PI / 8, r_graph / std::cos(M_PI / 8));
  ASSERT_FALSE(planner.obstacles().segment_free(s, goal));
  const auto path = planner.plan(s, goal);
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 3u);
  EXPECT_NEAR(((*path)[1] - w).norm(), 0.0, 1e-12);
  EXPECT_NEAR(polyline_length_m(*path), (w - s).norm() + (goal - w).norm(), 1e-12);
  EXPECT_NEAR((w - s).norm(), 0.5 / std::cos(M_PI / 8) - 0.52, 1e-6);
}

TEST(PathPlanner, two_corners_in_each_others_slivers_are_joined_through_the_gap) {
  // Square A (-1, -1)-(1, 1) and a square B placed so that A's outline corner wA at 22.5
  // degrees about (1, 1) lies 0.52 m from B's lower-left corner c, at 202.5 degrees about c:
  // B's outline corner vB there is wA's mirror, 0.52 m from A's corner, and each lies in the
  // other's sliver (free, inside the other's outline). The corners (1, 1) and c are 1.061 m
  // apart, the robot 1 m wide: the way through the gap runs by the edge wA-vB, which the
  // tangent test alone dropped (each end sees the other from inside its outline), leaving
  // the long way round a square.
  const double r = 0.5, t = std::tan(M_PI / 8);
  const double r_graph = r * (1 + 1e-6) + 1e-9, reach_m = r_graph / std::cos(M_PI / 8);
  const Eigen::Vector2d u(std::cos(M_PI / 8), std::sin(M_PI / 8));
  const Eigen::Vector2d wA = Eigen::Vector2d(1, 1) + reach_m * u;
  const Eigen::Vector2d c = wA + 0.52 * u;
  const PathPlanner planner(
      ObstacleSet({box(-1, -1, 1, 1), box(c.x(), c.y(), c.x() + 2, c.y() + 2)}, r));
  const Eigen::Vector2d vB = c - reach_m * u;                         // = (1, 1) + 0.52 u
  const Eigen::Vector2d a_top(1 + r_graph * t, 1 + r_graph);          // A's corner at 67.5 degrees
  const Eigen::Vector2d b_low(c.x() - r_graph * t, c.y() - r_graph);  // B's at 247.5
  const Eigen::Vector2d s(-0.5, 2.5), g(3, 0);
  // s round A's corner (1, 1) by its outline, through the gap, round B's corner c.
  const double expected_m = (a_top - s).norm() + 2 * r_graph * t + (reach_m - 0.52) +
                            2 * r_graph * t + (g - b_low).norm();
  EXPECT_NEAR((vB - wA).norm(), reach_m - 0.52, 1e-12);
  EXPECT_NEAR(expected_m, 4.3531, 1e-4);
  EXPECT_NEAR((c - Eigen::Vector2d(1, 1)).norm(), 1.0612, 1e-4);
  const auto path = planner.plan(s, g);
  ASSERT_TRUE(path);
  EXPECT_NEAR(polyline_length_m(*path), expected_m, 1e-9);
  ASSERT_EQ(path->size(), 6u);
  EXPECT_NEAR(((*path)[2] - wA).norm(), 0.0, 1e-9);
  EXPECT_NEAR(((*path)[3] - vB).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace tcf::environment

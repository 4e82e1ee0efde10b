// Task paths around obstacles: the free parts of a segment against a hand
// computation, a patrol around a box on its edge, a raster over a building, and the
// free-world paths unchanged bit for bit.
#include "common/motion/task_path_environment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/environment/free_intervals.hpp"

namespace tcf::motion {
namespace {

using environment::ObstacleSet;
using environment::PathPlanner;
constexpr double kPi = std::numbers::pi;
constexpr double kMargin = 1e-3;  // free_intervals' default margin, m
/// inflate() circumscribes arcs in steps of at most 45 degrees (planner_test.cpp).
constexpr double kArcExcess = 1.0 / 0.92387953251128674 - 1.0;

geometry::Polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Task square_task(TaskType type, double side_m) {
  Task t;
  t.id = 3;
  t.type = type;
  t.geometry.side_m = side_m;
  if (type == TaskType::kC) {
    t.geometry.swath_m = 1.0;
    t.geometry.height_m = 2.0;
  }
  return t;
}

RobotTypeParams params() {
  RobotTypeParams p;
  p.radius_m = 0.5;
  p.cruise_height_m = 2.0;
  return p;
}

TaskPath plan(const Task& task, const PathPlanner* planner) {
  return plan_task_path(task, RobotType::kBeta, params(), {0, 0, 0}, planner);
}

void expect_every_leg_free(const TaskPath& path, const ObstacleSet& obstacles) {
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    EXPECT_TRUE(obstacles.segment_free(path.waypoints[k - 1].position_m.head<2>(),
                                       path.waypoints[k].position_m.head<2>()))
        << "leg " << k << " of " << path.waypoints.size();
  }
}

bool visits(const TaskPath& path, const Eigen::Vector2d& p) {
  for (const Waypoint& w : path.waypoints) {
    if (w.position_m.head<2>() == p) return true;
  }
  return false;
}

TEST(FreeIntervals, a_line_through_an_inflated_box_keeps_both_ends) {
  const double r = 0.5;
  const ObstacleSet obstacles({box(-1, -1, 1, 1)}, r);
  const double outside = 1e-6 * r + 1e-9;  // the graph's outline: r (1 + 1e-6) + 1e-9
  // y = 0 crosses the box: blocked for |x| <= 1.5.
  const auto across = environment::free_intervals(obstacles, {-5, 0}, {5, 0});
  ASSERT_EQ(across.size(), 2u);
  EXPECT_EQ(across[0].first, 0.0);
  EXPECT_NEAR(across[0].second, (3.5 - kMargin) / 10, outside / 10 + 1e-12);
  EXPECT_NEAR(across[1].first, (6.5 + kMargin) / 10, outside / 10 + 1e-12);
  EXPECT_EQ(across[1].second, 1.0);
  // y = 1.3 passes 0.3 m above the top edge. The exact inflation (corner disc) blocks
  // |x| <= 1 + sqrt(r^2 - 0.3^2) = 1.4; the outline's chord over the corner arc, between its
  // vertices at 22.5 and 67.5 degrees (radius r / cos 22.5), is x + y = 2 + r (1 + tan 22.5),
  // so |x| <= 1.4071 is left out (the planner's graph goes around that outline).
  const double chord_x = 2.0 + r * (1.0 + std::tan(kPi / 8)) - 1.3;
  const auto grazing = environment::free_intervals(obstacles, {-5, 1.3}, {5, 1.3});
  ASSERT_EQ(grazing.size(), 2u);
  EXPECT_LT(grazing[0].second, (5 - 1.4 - kMargin) / 10);
  EXPECT_NEAR(grazing[0].second, (5 - chord_x - kMargin) / 10, 1e-6);
  EXPECT_NEAR(grazing[1].first, (5 + chord_x + kMargin) / 10, 1e-6);
  // y = 1.6 clears it; a segment inside it has nothing free.
  EXPECT_EQ(environment::free_intervals(obstacles, {-5, 1.6}, {5, 1.6}),
            (std::vector<std::pair<double, double>>{{0.0, 1.0}}));
  EXPECT_TRUE(environment::free_intervals(obstacles, {-0.5, 0}, {0.5, 0}).empty());
}

TEST(PatrolAroundObstacle, a_box_on_the_middle_of_an_edge_is_walked_around) {
  // Patrol L = 10 centred at the origin; a 2 x 2 box centred on its left edge (x = -5).
  const double r = 0.5;
  const PathPlanner planner(ObstacleSet({box(-6, -1, -4, 1)}, r));
  const TaskPath path = plan(square_task(TaskType::kD, 10.0), &planner);
  for (const Eigen::Vector2d corner : {Eigen::Vector2d(-5, -5), Eigen::Vector2d(-5, 5),
                                       Eigen::Vector2d(5, 5), Eigen::Vector2d(5, -5)}) {
    EXPECT_TRUE(visits(path, corner)) << corner.transpose();
  }
  EXPECT_EQ(path.waypoints.front().position_m, Eigen::Vector3d(-5, -5, 0));
  EXPECT_EQ(path.waypoints.back().position_m, Eigen::Vector3d(-5, -5, 0));
  expect_every_leg_free(path, planner.obstacles());
  // Exact detour on the right of the box: from (-5, -1.5) along y = -1.5 (tangent to the
  // corner disc of (-4, -1) at its bottom) 1 m, a quarter arc of radius r, the 2 m face at
  // x = -3.5, the mirrored arc and 1 m back: replaces the 3 m of edge through the box.
  const double arc_m = kPi / 2 * r;
  const double exact_m = 4 * 10.0 - 3.0 + (2 * (1.0 + arc_m) + 2.0);
  RecordProperty("length_m", std::to_string(path.length_m()));
  RecordProperty("exact_m", std::to_string(exact_m));
  EXPECT_GT(path.length_m(), 4 * 10.0);
  EXPECT_GE(path.length_m(), exact_m - 2 * kMargin);
  EXPECT_LE(path.length_m(), exact_m + 2 * arc_m * kArcExcess);
}

TEST(PatrolAroundObstacle, a_corner_inside_an_obstacle_is_skipped) {
  // The wall holds the corner (5, 5): the path leaves the top edge before it and rejoins
  // the right edge after it, the other three corners kept.
  const PathPlanner planner(ObstacleSet({box(4, 4, 7, 7)}, 0.5));
  const TaskPath path = plan(square_task(TaskType::kD, 10.0), &planner);
  EXPECT_FALSE(visits(path, {5, 5}));
  EXPECT_TRUE(visits(path, {-5, -5}));
  EXPECT_TRUE(visits(path, {-5, 5}));
  EXPECT_TRUE(visits(path, {5, -5}));
  expect_every_leg_free(path, planner.obstacles());
  // Top edge to x = 3.5, around the inflated corner (4, 4), right edge from y = 3.5: shorter
  // than the square, longer than cutting straight from (3.5, 5) to (5, 3.5).
  EXPECT_LT(path.length_m(), 40.0);
  EXPECT_GT(path.length_m(), 40.0 - 3.0 + std::hypot(1.5, 1.5));
}

TEST(RasterAroundObstacle, a_building_in_the_area_is_left_out_of_the_sweep_lines) {
  // Raster L = 10, w_s = 1: 11 lines of 10 m at y = -5..5, joined by 1 m transitions at
  // x = +-5. The 2 x 2 building at the centre, inflated by 0.5, blocks |x| <= 1.5 of the
  // lines y = -1, 0, 1.
  const PathPlanner planner(ObstacleSet({box(-1, -1, 1, 1)}, 0.5));
  const Task task = square_task(TaskType::kC, 10.0);
  const TaskPath free_world = plan(task, nullptr);
  const TaskPath path = plan(task, &planner);
  EXPECT_NEAR(free_world.length_m(), 11 * 10.0 + 10 * 1.0, 1e-9);
  expect_every_leg_free(path, planner.obstacles());
  double swept_m = 0.0;  // legs along a sweep line (integer y, horizontal, inside the box)
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    const Eigen::Vector3d& a = path.waypoints[k - 1].position_m;
    const Eigen::Vector3d& b = path.waypoints[k].position_m;
    EXPECT_EQ(b.z(), 2.0);
    if (a.y() == b.y() && a.y() == std::round(a.y())) swept_m += std::abs(b.x() - a.x());
  }
  RecordProperty("swept_m", std::to_string(swept_m));
  RecordProperty("length_m", std::to_string(path.length_m()));
  EXPECT_NEAR(swept_m, 8 * 10.0 + 3 * 7.0 - 6 * kMargin, 1e-5);
  for (double y = -5; y <= 5; y += 1) {
    EXPECT_TRUE(visits(path, {-5, y}) && visits(path, {5, y})) << "line y = " << y;
  }
  // Each of the 3 cut lines trades its 3 m through the building for a detour of at least
  // 2 hypot(1.5, 0.5) (through y = +-1.5 or beyond at x = 0).
  EXPECT_GT(path.length_m(), free_world.length_m() - 9.0 + 3 * 2 * std::hypot(1.5, 0.5) - 1e-5);
}

TEST(TaskPathEnvironment, without_a_planner_or_a_blocking_obstacle_the_path_is_unchanged) {
  const PathPlanner far(ObstacleSet({box(40, 40, 42, 42)}, 0.5));
  const PathPlanner none(ObstacleSet(std::vector<geometry::Polygon>{}, 0.5));
  for (const TaskType type : {TaskType::kC, TaskType::kD}) {
    const Task task = square_task(type, 10.0);
    const TaskPath free_world = plan_task_path(task, RobotType::kBeta, params(), {0, 0, 0});
    for (const PathPlanner* planner : {static_cast<const PathPlanner*>(nullptr), &far, &none}) {
      const TaskPath path = plan(task, planner);
      ASSERT_EQ(path.waypoints.size(), free_world.waypoints.size());
      for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
        EXPECT_EQ(path.waypoints[k].position_m, free_world.waypoints[k].position_m);
      }
    }
    Task priced = task;
    priced.cost = 123.0;  // kept as it is: the path is the free-world one
    EXPECT_EQ(environment_task_cost(priced, RobotType::kBeta, params(), far), 123.0);
  }
}

TEST(TaskPathEnvironment, a_blocked_patrol_is_priced_along_its_detour) {
  const PathPlanner planner(ObstacleSet({box(-6, -1, -4, 1)}, 0.5));
  Task task = square_task(TaskType::kD, 10.0);
  task.cost = 40.0;  // 4 L: nothing beyond the path
  EXPECT_EQ(environment_task_cost(task, RobotType::kBeta, params(), planner),
            plan(task, &planner).length_m());
  task.cost = 45.0;  // 5 m of non-motion work stays in c_j
  EXPECT_NEAR(environment_task_cost(task, RobotType::kBeta, params(), planner),
              plan(task, &planner).length_m() + 5.0, 1e-12);
}

TEST(TaskPathEnvironment, a_patrol_wholly_inside_an_obstacle_is_left_for_validation) {
  const PathPlanner planner(ObstacleSet({box(-10, -10, 10, 10)}, 0.5));
  const Task task = square_task(TaskType::kD, 4.0);
  EXPECT_TRUE(same_points(plan(task, &planner), plan(task, nullptr)));
}

}  // namespace
}  // namespace tcf::motion

// PathCostTable: every entry is the planner's path length, the table is symmetric with a
// zero diagonal, the same on 1 and 2 threads, and infinite for a place inside an obstacle.
#include <gtest/gtest.h>

#include "common/environment/path_cost_table.hpp"
#include "tests/environment/random_obstacles.hpp"

namespace tcf::environment {
namespace {

TEST(PathCostTable, entries_are_the_planned_lengths_on_any_thread_count) {
  Rng rng(5);
  const PathPlanner planner(ObstacleSet(test::random_obstacles(rng, 15, 20.0), 0.3));
  std::vector<Eigen::Vector2d> places;
  while (places.size() < 30) {
    const Eigen::Vector2d p = test::random_point(rng, 20.0);
    if (planner.obstacles().free(p)) places.push_back(p);
  }
  places.push_back(planner.obstacles().polygons()[0][0] * 0.5 +
                   planner.obstacles().polygons()[0][1] * 0.5);  // on an edge: not free
  const PathCostTable two(planner, places, 2), one(planner, places, 1);
  ASSERT_EQ(two.size(), places.size());
  for (std::size_t i = 0; i < places.size(); ++i) {
    EXPECT_EQ(two.length_m(i, i), 0.0);
    for (std::size_t j = 0; j < places.size(); ++j) {
      EXPECT_EQ(two.length_m(i, j), one.length_m(i, j));
      EXPECT_EQ(two.length_m(i, j), two.length_m(j, i));
      if (i != j) {
        EXPECT_NEAR(two.length_m(i, j), planner.path_length_m(places[i], places[j]), 1e-9)
            << i << " " << j;
      }
    }
  }
}

TEST(PathCostTable, a_place_inside_an_obstacle_is_unreachable) {
  const PathPlanner planner(ObstacleSet({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}}, 0.3));
  const PathCostTable table(planner, {{-1, 1}, {1, 1}, {3, 1}}, 2);
  EXPECT_EQ(table.length_m(0, 1), INFINITY);
  EXPECT_EQ(table.length_m(1, 2), INFINITY);
  EXPECT_NEAR(table.length_m(0, 2), planner.path_length_m({-1, 1}, {3, 1}), 1e-12);
  EXPECT_GT(table.length_m(0, 2), 4.0);
}

}  // namespace
}  // namespace tcf::environment

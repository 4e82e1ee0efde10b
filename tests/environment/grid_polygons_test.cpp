// grid_rectangles(): runs per row merged upwards cover exactly the occupied cells.
#include "common/environment/grid_polygons.hpp"

#include <gtest/gtest.h>

#include "common/core/rng.hpp"
#include "common/environment/obstacle_set.hpp"
#include "common/scenario/occupancy_map.hpp"

namespace tcf::environment {
namespace {

OccupancyGrid grid_of(const std::vector<std::string>& rows_top_down, double cell_m) {
  OccupancyGrid grid;
  grid.resolution_m = cell_m;
  grid.origin_m = {-1.0, 2.0};
  grid.height_cells = static_cast<int>(rows_top_down.size());
  grid.width_cells = static_cast<int>(rows_top_down.front().size());
  for (int row = 0; row < grid.height_cells; ++row) {
    for (const char c : rows_top_down[grid.height_cells - 1 - row])
      grid.occupied.push_back(c == '#');
  }
  return grid;
}

TEST(GridRectangles, merges_equal_runs_of_consecutive_rows) {
  const OccupancyGrid grid = grid_of({"..##",  //
                                      "..##",  //
                                      "#..#"},
                                     0.5);
  const auto rectangles = grid_rectangles(grid);
  ASSERT_EQ(rectangles.size(), 3u);
  double area = 0;
  for (const auto& r : rectangles) area += geometry::signed_area(r);
  EXPECT_DOUBLE_EQ(area, 6 * 0.25);  // six cells, all counter-clockwise
  // The column block x 0..1 (cells 2-3) of rows 1-2 became one 1 x 1 m rectangle.
  const bool block = std::any_of(rectangles.begin(), rectangles.end(), [](const auto& r) {
    return r[0] == Eigen::Vector2d(0.0, 2.5) && r[2] == Eigen::Vector2d(1.0, 3.5);
  });
  EXPECT_TRUE(block);
}

TEST(GridRectangles, cover_exactly_the_occupied_cells_of_a_random_grid) {
  Rng rng(7);
  OccupancyGrid grid;
  grid.resolution_m = 0.1;
  grid.width_cells = 40;
  grid.height_cells = 30;
  for (int i = 0; i < 40 * 30; ++i) grid.occupied.push_back(uniform01(rng) < 0.3);
  const ObstacleSet cells(grid_rectangles(grid), 0.0);
  for (int row = 0; row < grid.height_cells; ++row) {
    for (int column = 0; column < grid.width_cells; ++column) {
      const Eigen::Vector2d centre = grid.origin_m + 0.1 * Eigen::Vector2d(column + 0.5, row + 0.5);
      EXPECT_EQ(cells.clearance_m(centre) < 0, grid.occupied_at(column, row))
          << column << "," << row;
    }
  }
}

TEST(GridRectangles, the_shipped_warehouse_map_is_its_four_walls_and_eight_shelves) {
  const OccupancyGrid grid =
      load_occupancy_map(std::filesystem::path(TCF_SOURCE_DIR) / "configs/maps/warehouse-map.yaml");
  ASSERT_EQ(grid.width_cells, 600);
  ASSERT_EQ(grid.height_cells, 400);
  const auto rectangles = grid_rectangles(grid);
  EXPECT_EQ(rectangles.size(), 12u);
  // The shelf x 3-12, y 3-4 (flipped from the image's top-down rows).
  const bool shelf = std::any_of(rectangles.begin(), rectangles.end(), [](const auto& r) {
    return (r[0] - Eigen::Vector2d(3, 3)).norm() < 1e-9 &&
           (r[2] - Eigen::Vector2d(12, 4)).norm() < 1e-9;
  });
  EXPECT_TRUE(shelf);
}

}  // namespace
}  // namespace tcf::environment

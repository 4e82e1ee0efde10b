#include "common/environment/grid_polygons.hpp"

#include <map>
#include <utility>

namespace tcf::environment {
namespace {

struct Run {
  int first_column = 0;
  int end_column = 0;  ///< one past the last
  int first_row = 0;
};

geometry::Polygon rectangle(const OccupancyGrid& grid, const Run& run, int end_row) {
  const double s = grid.resolution_m;
  const Eigen::Vector2d lo = grid.origin_m + s * Eigen::Vector2d(run.first_column, run.first_row);
  const Eigen::Vector2d hi = grid.origin_m + s * Eigen::Vector2d(run.end_column, end_row);
  return {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
}

}  // namespace

std::vector<geometry::Polygon> grid_rectangles(const OccupancyGrid& grid) {
  std::vector<geometry::Polygon> rectangles;
  // Runs still open, by (first column, end column): they grow upwards while rows repeat them.
  std::map<std::pair<int, int>, Run> open;
  for (int row = 0; row <= grid.height_cells; ++row) {
    std::map<std::pair<int, int>, Run> next;
    for (int column = 0; row < grid.height_cells && column < grid.width_cells;) {
      if (!grid.occupied_at(column, row)) {
        ++column;
        continue;
      }
      const int first = column;
      while (column < grid.width_cells && grid.occupied_at(column, row)) ++column;
      const auto span = std::make_pair(first, column);
      const auto below = open.find(span);
      next[span] = below != open.end() ? below->second : Run{first, column, row};
      if (below != open.end()) open.erase(below);
    }
    for (const auto& [span, run] : open) rectangles.push_back(rectangle(grid, run, row));
    open = std::move(next);
  }
  return rectangles;
}

}  // namespace tcf::environment

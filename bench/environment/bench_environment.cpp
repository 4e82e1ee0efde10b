// bench_environment: the path-cost targets (docs/benchmarks.md). For 500 task
// places plus 10 robot starts, sampled free with a seeded generator:
//   (1) a warehouse map of 1000 x 1000 cells (0.05 m, 50 x 50 m): an outer wall and shelf
//       rows of random length and gaps (seeded), planned through grid_rectangles; target
//       < 2 s on 2 cores for map -> rectangles -> planner -> PathCostTable;
//   (2) a campus of 100 buildings (seeded convex polygons, rotated, not overlapping) in
//       250 x 250 m; target < 0.5 s for planner -> PathCostTable.
//   (3) with --specks N: the warehouse map with N isolated occupied cells added (seeded,
//       none touching another occupied cell): how SLAM-like speckle scales
//       (docs/benchmarks/environment.md, no target).
// Each is timed (wall, steady clock) with 2 threads and with 1; the two tables must be
// equal element for element (thread-count independence). Wall times (steady clock) and
// the process's CPU time (all threads) of planner + table. Prints one JSON object.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/core/cpu_time.hpp"
#include "common/core/rng.hpp"
#include "common/environment/grid_polygons.hpp"
#include "common/environment/path_cost_table.hpp"

namespace {

using namespace tcf;
using namespace tcf::environment;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count() * 1e3;
}

OccupancyGrid warehouse_map(Rng& rng) {
  OccupancyGrid grid;
  grid.resolution_m = 0.05;
  grid.width_cells = grid.height_cells = 1000;
  grid.occupied.assign(1000 * 1000, 0);
  const auto fill = [&](int c0, int r0, int c1, int r1) {
    for (int r = r0; r < r1; ++r) {
      for (int c = c0; c < c1; ++c) grid.occupied[static_cast<std::size_t>(r) * 1000 + c] = 1;
    }
  };
  fill(0, 0, 1000, 4);
  fill(0, 996, 1000, 1000);
  fill(0, 0, 4, 1000);
  fill(996, 0, 1000, 1000);
  // Shelf rows 1 m deep every 4 m; along each, shelves of 4-12 m with 2-4 m gaps.
  for (int r = 60; r + 20 < 960; r += 80) {
    for (int c = 60 + uniform_int(rng, 0, 40); c < 940;) {
      const int length = uniform_int(rng, 80, 240);
      fill(c, r, std::min(c + length, 940), r + 20);
      c += length + uniform_int(rng, 40, 80);
    }
  }
  return grid;
}

/// SLAM-like noise: `count` isolated occupied cells scattered over the free cells (seeded),
/// none touching another occupied cell (8-neighbourhood), so each is its own rectangle.
void add_specks(OccupancyGrid& grid, Rng& rng, int count) {
  const auto occupied = [&](int c, int r) {
    return c < 0 || r < 0 || c >= grid.width_cells || r >= grid.height_cells ||
           grid.occupied_at(c, r);
  };
  for (int added = 0; added < count;) {
    const int c = uniform_int(rng, 0, grid.width_cells - 1);
    const int r = uniform_int(rng, 0, grid.height_cells - 1);
    bool alone = true;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) alone = alone && !occupied(c + dc, r + dr);
    }
    if (!alone) continue;
    grid.occupied[static_cast<std::size_t>(r) * grid.width_cells + c] = 1;
    ++added;
  }
}

std::vector<geometry::Polygon> campus_buildings(Rng& rng, int count, double side_m) {
  std::vector<geometry::Polygon> buildings;
  std::vector<std::pair<Eigen::Vector2d, double>> discs;  // centre, circumradius
  while (static_cast<int>(buildings.size()) < count) {
    const Eigen::Vector2d centre(uniform01(rng) * side_m, uniform01(rng) * side_m);
    const double radius_m = 4.0 + 8.0 * uniform01(rng);
    bool overlaps = false;
    for (const auto& [c, r] : discs)
      overlaps = overlaps || (c - centre).norm() < r + radius_m + 3.0;
    if (overlaps) continue;
    const int corners = uniform_int(rng, 4, 7);
    const double turn_rad = uniform01(rng) * 2 * M_PI;
    geometry::Polygon polygon;
    for (int k = 0; k < corners; ++k) {
      const double angle = turn_rad + 2 * M_PI * k / corners;
      polygon.push_back(centre + radius_m * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
    buildings.push_back(polygon);
    discs.emplace_back(centre, radius_m);
  }
  return buildings;
}

std::vector<Eigen::Vector2d> free_places(const ObstacleSet& obstacles, Rng& rng, int count,
                                         Eigen::Vector2d lo, Eigen::Vector2d hi) {
  std::vector<Eigen::Vector2d> places;
  while (static_cast<int>(places.size()) < count) {
    const Eigen::Vector2d p =
        lo + (hi - lo).cwiseProduct(Eigen::Vector2d(uniform01(rng), uniform01(rng)));
    if (obstacles.free(p)) places.push_back(p);
  }
  return places;
}

/// Planner + table with `threads`, timed; the table's unreachable pairs counted.
nlohmann::json time_costs(const ObstacleSet& obstacles, const std::vector<Eigen::Vector2d>& places,
                          int threads, std::vector<double>& flat) {
  const auto start = Clock::now();
  const double cpu_start_s = process_cpu_s();
  const PathPlanner planner(obstacles);
  const double planner_ms = ms_since(start);
  const auto table_start = Clock::now();
  const PathCostTable table(planner, places, threads);
  const double table_ms = ms_since(table_start);
  const double cpu_ms = (process_cpu_s() - cpu_start_s) * 1e3;
  flat.clear();
  std::size_t unreachable = 0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    for (std::size_t j = 0; j < table.size(); ++j) {
      flat.push_back(table.length_m(i, j));
      unreachable += !std::isfinite(table.length_m(i, j));
    }
  }
  return {{"threads", threads},
          {"planner_ms", planner_ms},
          {"table_ms", table_ms},
          {"total_ms", planner_ms + table_ms},
          {"cpu_ms", cpu_ms},
          {"graph_vertices", planner.graph().vertices().size()},
          {"graph_edges", planner.graph().edge_count()},
          {"unreachable_pairs", unreachable}};
}

nlohmann::json run_case(const char* name, const ObstacleSet& obstacles,
                        const std::vector<Eigen::Vector2d>& places, double prep_ms,
                        double target_ms) {
  std::vector<double> two, one;
  nlohmann::json out = {{"case", name},
                        {"places", places.size()},
                        {"polygons", obstacles.polygons().size()},
                        {"prepare_ms", prep_ms}};
  out["two_threads"] = time_costs(obstacles, places, 2, two);
  out["one_thread"] = time_costs(obstacles, places, 1, one);
  const double total_ms = prep_ms + out["two_threads"]["total_ms"].get<double>();
  out["total_ms_2_threads"] = total_ms;
  out["target_ms"] = target_ms;
  out["meets_target"] = total_ms < target_ms;
  out["tables_equal"] = two == one;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("bench_environment: path-cost tables on a warehouse map and a campus");
  std::uint64_t seed = 20;
  int places = 500;
  int specks = 0;
  app.add_option("--seed", seed, "generator seed");
  app.add_option("--places", places, "task places (plus 10 robot starts)")
      ->check(CLI::Range(1, 5000));
  app.add_option("--specks", specks,
                 "also a noisy warehouse map: this many isolated occupied cells added")
      ->check(CLI::Range(0, 100000));
  CLI11_PARSE(app, argc, argv);
  nlohmann::json results = nlohmann::json::array();
  {
    Rng rng(seed);
    const OccupancyGrid grid = warehouse_map(rng);
    const auto start = Clock::now();
    const ObstacleSet obstacles(grid_rectangles(grid), 0.3);  // a UGV's radius_m
    const double prep_ms = ms_since(start);
    const auto points = free_places(obstacles, rng, places + 10, {0, 0}, {50, 50});
    results.push_back(run_case("warehouse_map_1000x1000", obstacles, points, prep_ms, 2000.0));
  }
  if (specks > 0) {
    Rng rng(seed);
    OccupancyGrid grid = warehouse_map(rng);
    add_specks(grid, rng, specks);
    const auto start = Clock::now();
    const ObstacleSet obstacles(grid_rectangles(grid), 0.3);
    const double prep_ms = ms_since(start);
    const auto points = free_places(obstacles, rng, places + 10, {0, 0}, {50, 50});
    results.push_back(
        run_case("warehouse_map_noisy_1000x1000", obstacles, points, prep_ms, 2000.0));
  }
  {
    Rng rng(seed);
    const ObstacleSet obstacles(campus_buildings(rng, 100, 250.0), 0.7);  // a UAV's radius_m
    const auto points = free_places(obstacles, rng, places + 10, {0, 0}, {250, 250});
    results.push_back(run_case("campus_100_polygons", obstacles, points, 0.0, 500.0));
  }
  std::cout
      << nlohmann::json{{"benchmark", "environment"}, {"seed", seed}, {"results", results}}.dump(2)
      << "\n";
  return 0;
}

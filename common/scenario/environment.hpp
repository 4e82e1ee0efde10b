#pragma once
// The static world of a scenario: polygon obstacles and a ROS map_server occupancy
// grid. Read and checked by the scenario reader (environment_yaml.hpp, occupancy_map.hpp);
// geometry queries and path planning on it live in common/environment.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tcf {

/// Which robots an obstacle stops: kAll walls and buildings (an aerial robot may pass above
/// height_m), kAerial no-fly zones, kGround water and flower beds.
enum class Blocks { kAll, kAerial, kGround };

const char* to_string(Blocks blocks);
std::optional<Blocks> blocks_from_string(const std::string& name);

/// One polygon obstacle, simple (checked when read).
struct Obstacle {
  std::vector<Eigen::Vector2d> vertices;  ///< world frame, m, counter-clockwise after reading
  std::optional<double> height_m;         ///< top, m; absent: unbounded
  Blocks blocks = Blocks::kAll;
  int line = 0;  ///< source line of its obstacles: entry, for messages (0: unknown)

  /// The same obstacle (the source line does not count: a written and re-read one is equal).
  friend bool operator==(const Obstacle& a, const Obstacle& b) {
    return a.vertices == b.vertices && a.height_m == b.height_m && a.blocks == b.blocks;
  }
};

/// An occupancy grid with ROS map_server's semantics. Row 0 is the row at origin y (the
/// bottom one: map_server images have row 0 at the top, the reader flips them). A cell is
/// occupied when its occupancy probability p > occupied_thresh, free when p < free_thresh,
/// and unknown in between, which planning treats as occupied. Cells outside the grid are
/// free (the map says nothing there).
struct OccupancyGrid {
  std::string source_path;     ///< the map YAML, absolute path
  std::string image_path;      ///< the image it names, resolved against the map YAML's folder
  double resolution_m = 0.05;  ///< cell side, m, > 0
  Eigen::Vector2d origin_m{0.0, 0.0};  ///< world position of cell (0, 0)'s lower-left corner
  int width_cells = 0;                 ///< columns, >= 1
  int height_cells = 0;                ///< rows, >= 1
  std::vector<std::uint8_t> occupied;  ///< 1 occupied or unknown, 0 free; row-major
  bool negate = false;                 ///< map_server `negate`
  double occupied_thresh = 0.65;       ///< map_server `occupied_thresh`, in [0, 1]
  double free_thresh = 0.196;          ///< map_server `free_thresh`, in [0, occupied_thresh]
  Blocks blocks = Blocks::kGround;     ///< kGround (ground robots) or kAll (also aerial)
  int line = 0;                        ///< source line of the scenario's map: key

  bool occupied_at(int column, int row) const {
    return occupied[static_cast<std::size_t>(row) * static_cast<std::size_t>(width_cells) +
                    static_cast<std::size_t>(column)] != 0;
  }
  /// The same map (the source line does not count).
  friend bool operator==(const OccupancyGrid& a, const OccupancyGrid& b) {
    return a.source_path == b.source_path && a.image_path == b.image_path &&
           a.resolution_m == b.resolution_m && a.origin_m == b.origin_m &&
           a.width_cells == b.width_cells && a.height_cells == b.height_cells &&
           a.occupied == b.occupied && a.negate == b.negate &&
           a.occupied_thresh == b.occupied_thresh && a.free_thresh == b.free_thresh &&
           a.blocks == b.blocks;
  }
};

/// A physical thing standing above the ground, seen from above and hiding what it covers:
/// walls and buildings (blocks: all) of any height or unbounded, ground-only obstacles given
/// a height_m > 0. A no-fly zone is no physical thing; a flower bed without a height is flat.
inline bool stands_above_ground(const Obstacle& obstacle) {
  if (obstacle.blocks == Blocks::kAerial) return false;
  if (obstacle.height_m) return *obstacle.height_m > 0.0;
  return obstacle.blocks == Blocks::kAll;
}

struct Environment {
  std::vector<Obstacle> obstacles;
  std::optional<OccupancyGrid> map;

  /// No obstacle and no map: the open plane of the thesis.
  bool empty() const { return obstacles.empty() && !map; }
  friend bool operator==(const Environment&, const Environment&) = default;
};

}  // namespace tcf

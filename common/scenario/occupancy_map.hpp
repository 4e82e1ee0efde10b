#pragma once
// ROS map_server map files: the YAML (image, resolution, origin, negate, occupied_thresh,
// free_thresh, mode) and the PGM image beside it, read into an OccupancyGrid.
#include <filesystem>

#include "common/scenario/environment.hpp"
#include "common/scenario/pgm_image.hpp"

namespace tcf {

/// Reads a map_server YAML and its image (relative to the YAML's folder). Errors name the
/// map YAML's line and key, e.g. "map.yaml:2: resolution: must be > 0" or
/// "map.yaml:1: image: shelves.pgm: truncated pixel data (...)". Only PGM images are read;
/// `mode` may be trinary (default) or scale, which plan alike (between the thresholds is
/// unknown, occupied for planning); raw is refused. Origin yaw must be 0.
OccupancyGrid load_occupancy_map(const std::filesystem::path& map_yaml);

/// The occupancy of an image by map_server's rule: p = (maxval - v) / maxval, or v / maxval
/// with negate; occupied (or unknown) unless p < free_thresh. Sets width, height, occupied
/// (flipped so row 0 is the bottom row); the thresholds come from `grid`.
void set_occupancy(const GreyImage& image, OccupancyGrid& grid);

}  // namespace tcf

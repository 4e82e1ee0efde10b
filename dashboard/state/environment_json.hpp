#pragma once
// The scenario's static world as the dashboard's views draw it, computed once (no topic
// carries it: the dashboard knows it from --scenario):
//   {"obstacles": [{"blocks": "all"|"aerial"|"ground", "height_m": h or null,
//                   "vertices": [[x, y], ...]}, ...],
//    "map_cells": [[xmin, ymin, xmax, ymax], ...],
//    "bounds": {"xmin", "xmax", "ymin", "ymax"} or null}
// Map cells are the occupied (and unknown) cells merged into rectangles (grid_rectangles,
// as `tcf plot` draws them): a 1000 x 1000 map of shelves is a few hundred rectangles, not
// a million cells. Metres, to 1 mm.
#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/scenario/environment.hpp"

namespace tcf::dash {

/// An axis-aligned box of map cells: [xmin, ymin, xmax, ymax], m.
using CellBox = std::array<double, 4>;

/// The map's occupied (and unknown) cells merged into rectangles (grid_rectangles), as boxes.
std::vector<CellBox> map_cell_boxes(const OccupancyGrid& grid);

nlohmann::json environment_json(const Environment& environment);

}  // namespace tcf::dash

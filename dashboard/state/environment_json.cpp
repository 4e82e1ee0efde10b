#include "dashboard/state/environment_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/environment/grid_polygons.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

struct Box {
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  double xmax = -std::numeric_limits<double>::infinity(), ymax = xmax;
  void add(const Eigen::Vector2d& p) {
    xmin = std::min(xmin, p.x());
    ymin = std::min(ymin, p.y());
    xmax = std::max(xmax, p.x());
    ymax = std::max(ymax, p.y());
  }
};

}  // namespace

std::vector<CellBox> map_cell_boxes(const OccupancyGrid& grid) {
  std::vector<CellBox> boxes;
  for (const geometry::Polygon& rectangle : environment::grid_rectangles(grid)) {
    Box box;
    for (const Eigen::Vector2d& v : rectangle) box.add(v);
    boxes.push_back({box.xmin, box.ymin, box.xmax, box.ymax});
  }
  return boxes;
}

json environment_json(const Environment& environment) {
  Box all;
  json obstacles = json::array();
  for (const Obstacle& obstacle : environment.obstacles) {
    json vertices = json::array();
    for (const Eigen::Vector2d& v : obstacle.vertices) {
      vertices.push_back(json::array({mm(v.x()), mm(v.y())}));
      all.add(v);
    }
    obstacles.push_back(
        {{"blocks", to_string(obstacle.blocks)},
         {"height_m", obstacle.height_m ? json(mm(*obstacle.height_m)) : json(nullptr)},
         {"vertices", std::move(vertices)}});
  }
  json cells = json::array();
  if (environment.map) {
    for (const CellBox& c : map_cell_boxes(*environment.map)) {
      all.add({c[0], c[1]});
      all.add({c[2], c[3]});
      cells.push_back(json::array({mm(c[0]), mm(c[1]), mm(c[2]), mm(c[3])}));
    }
  }
  json bounds = nullptr;
  if (all.xmin <= all.xmax) {
    bounds = {{"xmin", mm(all.xmin)},
              {"xmax", mm(all.xmax)},
              {"ymin", mm(all.ymin)},
              {"ymax", mm(all.ymax)}};
  }
  return {{"obstacles", std::move(obstacles)}, {"map_cells", std::move(cells)}, {"bounds", bounds}};
}

}  // namespace tcf::dash

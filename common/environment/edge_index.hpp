#pragma once
// A uniform bucket grid over polygon edges and boxes: the candidates a point or segment
// query must test, instead of every edge.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "common/geometry/polygon.hpp"

namespace tcf::environment {

class EdgeIndex {
 public:
  /// Indexes every edge of `polygons` by its bounding box grown by reach_m, and every
  /// polygon by its box (for containment). Cell side about the mean edge length, at least
  /// reach_m, at most 256 x 256 cells.
  EdgeIndex(const std::vector<geometry::Polygon>& polygons, double reach_m);

  struct EdgeRef {
    std::uint32_t polygon = 0;
    std::uint32_t edge = 0;  ///< from vertex edge to edge + 1 (mod size)
  };

  /// Edges whose grown box holds p; polygons whose box holds p.
  void at_point(const Eigen::Vector2d& p, const std::function<void(const EdgeRef&)>& edge,
                const std::function<void(std::uint32_t)>& polygon) const;

  /// Calls `edge` for the edges of every cell the segment [a, b] passes (an edge may come
  /// more than once) until it returns false; returns false then.
  bool along(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
             const std::function<bool(const EdgeRef&)>& edge) const;

 private:
  int cell_of(double value, double origin, int count) const;
  const std::vector<std::uint32_t>& cell(int column, int row) const {
    return cells_[static_cast<std::size_t>(row) * columns_ + column];
  }

  Eigen::Vector2d origin_m_{0.0, 0.0};
  double cell_m_ = 1.0;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<EdgeRef> edges_;
  std::vector<std::vector<std::uint32_t>> cells_;          ///< edge ids per cell
  std::vector<std::vector<std::uint32_t>> cell_polygons_;  ///< polygon ids per cell
};

}  // namespace tcf::environment

#pragma once
// The obstacles one robot class must avoid, with the queries the planner, the sim and ORCA
// need. Membership is exact: a point is free when it is outside every blocking polygon and
// at least radius_m from its boundary (the polygon inflated by a disc, no approximation);
// inflate() outlines serve as the planner's graph vertices only.
#include <memory>
#include <vector>

#include "common/environment/edge_index.hpp"
#include "common/environment/robot_class.hpp"

namespace tcf::environment {

class ObstacleSet {
 public:
  /// The polygons of `environment` that block `robot` (blocks()), the map's occupied cells
  /// as rectangles (grid_rectangles) if the map blocks it.
  ObstacleSet(const Environment& environment, const RobotClass& robot);
  /// Given counter-clockwise simple polygons, inflated by radius_m >= 0.
  ObstacleSet(std::vector<geometry::Polygon> polygons, double radius_m);

  const std::vector<geometry::Polygon>& polygons() const { return polygons_; }
  double radius_m() const { return radius_m_; }
  bool empty() const { return polygons_.empty(); }

  /// p outside every polygon and at least radius_m from each (not inside an inflated one).
  bool free(const Eigen::Vector2d& p) const;

  /// Signed distance from p to the nearest polygon's boundary, UNinflated, negative inside
  /// (the sim subtracts the body radius for its overlap check); +infinity with no polygon.
  double clearance_m(const Eigen::Vector2d& p) const;

  /// Every point of [a, b] is free.
  bool segment_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  /// The polygons (uninflated, counter-clockwise) that come within range_m of p or hold
  /// it: ORCA's obstacle lines around a robot.
  std::vector<geometry::Polygon> polygons_near(const Eigen::Vector2d& p, double range_m) const;

 private:
  void build_index();

  std::vector<geometry::Polygon> polygons_;
  std::vector<Eigen::Vector2d> box_lo_, box_hi_;  ///< bounding box per polygon
  double radius_m_ = 0.0;
  std::shared_ptr<const EdgeIndex> index_;
};

}  // namespace tcf::environment

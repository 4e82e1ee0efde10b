#include "common/environment/obstacle_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/environment/grid_polygons.hpp"

namespace tcf::environment {

ObstacleSet::ObstacleSet(const Environment& environment, const RobotClass& robot)
    : radius_m_(robot.radius_m) {
  for (const Obstacle& obstacle : environment.obstacles) {
    if (blocks(obstacle, robot)) polygons_.push_back(obstacle.vertices);
  }
  if (environment.map && blocks(*environment.map, robot)) {
    for (auto& rectangle : grid_rectangles(*environment.map)) {
      polygons_.push_back(std::move(rectangle));
    }
  }
  build_index();
}

ObstacleSet::ObstacleSet(std::vector<geometry::Polygon> polygons, double radius_m)
    : polygons_(std::move(polygons)), radius_m_(radius_m) {
  build_index();
}

void ObstacleSet::build_index() {
  for (const auto& polygon : polygons_) {
    Eigen::Vector2d lo = polygon.front(), hi = polygon.front();
    for (const auto& v : polygon) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    box_lo_.push_back(lo);
    box_hi_.push_back(hi);
  }
  index_ = std::make_shared<const EdgeIndex>(polygons_, radius_m_);
}

namespace {

const Eigen::Vector2d& vertex(const geometry::Polygon& polygon, std::size_t i) {
  return polygon[i % polygon.size()];
}

}  // namespace

bool ObstacleSet::free(const Eigen::Vector2d& p) const {
  bool blocked = false;
  index_->at_point(
      p,
      [&](const EdgeIndex::EdgeRef& e) {
        const auto& polygon = polygons_[e.polygon];
        const double d = geometry::distance_point_segment(p, vertex(polygon, e.edge),
                                                          vertex(polygon, e.edge + 1));
        blocked = blocked || d < radius_m_ || d == 0.0;  // touching counts at radius 0
      },
      [&](std::uint32_t id) { blocked = blocked || geometry::contains(polygons_[id], p); });
  return !blocked;
}

double ObstacleSet::clearance_m(const Eigen::Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygons_.size(); ++i) {
    // The box's distance bounds the polygon's from below: skip the ones that cannot win.
    const Eigen::Vector2d gap =
        (box_lo_[i] - p).cwiseMax(p - box_hi_[i]).cwiseMax(Eigen::Vector2d::Zero());
    if (gap.norm() >= best) continue;
    best = std::min(best, geometry::signed_distance(polygons_[i], p));
  }
  return best;
}

bool ObstacleSet::segment_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  // From a free point, the segment can enter an obstacle only by passing within radius_m
  // of one of its edges.
  if (!free(a)) return false;
  return index_->along(a, b, [&](const EdgeIndex::EdgeRef& e) {
    const auto& polygon = polygons_[e.polygon];
    const double d = geometry::distance_segment_segment(a, b, vertex(polygon, e.edge),
                                                        vertex(polygon, e.edge + 1));
    return d >= radius_m_ && d > 0.0;
  });
}

std::vector<geometry::Polygon> ObstacleSet::polygons_near(const Eigen::Vector2d& p,
                                                          double range_m) const {
  std::vector<geometry::Polygon> near;
  for (std::size_t i = 0; i < polygons_.size(); ++i) {
    const Eigen::Vector2d gap =
        (box_lo_[i] - p).cwiseMax(p - box_hi_[i]).cwiseMax(Eigen::Vector2d::Zero());
    if (gap.norm() > range_m) continue;
    if (geometry::signed_distance(polygons_[i], p) <= range_m) near.push_back(polygons_[i]);
  }
  return near;
}

}  // namespace tcf::environment

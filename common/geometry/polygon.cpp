#include "common/geometry/polygon.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tcf::geometry {

double signed_area(const Polygon& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

std::optional<std::string> polygon_problem(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return fmt::format("fewer than 3 vertices ({})", n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j]) {
        return fmt::format("vertices {} and {} are the same point", i, j);
      }
    }
  }
  // Non-adjacent edges must not touch; adjacent ones share only their common vertex.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_intersect(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) {
        return fmt::format("edges {} and {} cross", i, j);
      }
    }
  }
  if (signed_area(polygon) == 0.0) return std::string("zero area");
  // Adjacent edges folding back onto each other overlap along a segment.
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = polygon[(i + n - 1) % n];
    const auto& shared = polygon[i];
    const auto& q = polygon[(i + 1) % n];
    if (cross(shared, p, q) == 0.0 && (p - shared).dot(q - shared) > 0.0) {
      return fmt::format("edges {} and {} overlap", (i + n - 1) % n, i);
    }
  }
  return std::nullopt;
}

Polygon counter_clockwise(Polygon polygon) {
  if (signed_area(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

namespace {

bool on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

int sign(double value) { return (value > 0.0) - (value < 0.0); }

}  // namespace

bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b));
  const int d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

double distance_point_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double distance_segment_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  return std::min(std::min(distance_point_segment(a, c, d), distance_point_segment(b, c, d)),
                  std::min(distance_point_segment(c, a, b), distance_point_segment(d, a, b)));
}

bool contains(const Polygon& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double distance_to_boundary(const Polygon& polygon, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best, distance_point_segment(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  }
  return best;
}

double signed_distance(const Polygon& polygon, const Eigen::Vector2d& p) {
  const double distance = distance_to_boundary(polygon, p);
  return contains(polygon, p) ? -distance : distance;
}

bool segment_intersects_polygon(const Polygon& polygon, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b) {
  return distance_segment_polygon(polygon, a, b) == 0.0;
}

double distance_segment_polygon(const Polygon& polygon, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b) {
  // A segment touching no edge is inside only if an end point is.
  if (contains(polygon, a)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best,
                    distance_segment_segment(a, b, polygon[i], polygon[(i + 1) % polygon.size()]));
    if (best == 0.0) break;
  }
  return best;
}

}  // namespace tcf::geometry

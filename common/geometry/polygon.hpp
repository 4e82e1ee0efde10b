#pragma once
// Plane polygon primitives (Eigen only): area and orientation, the simple-polygon check the
// scenario reader applies to obstacles, point-in-polygon and distances. A polygon is its
// vertex list without the closing repeat; edge i runs from vertex i to vertex i + 1 (mod n).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace tcf::geometry {

using Polygon = std::vector<Eigen::Vector2d>;

/// Shoelace area, m^2: > 0 counter-clockwise, < 0 clockwise.
double signed_area(const Polygon& polygon);

/// Cross product (b - a) x (c - a): > 0 when c is left of a->b.
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

/// Why the polygon is not simple ("fewer than 3 vertices", "vertices 1 and 3 are the same
/// point", "zero area", "edges 0 and 2 cross"), or nothing if it is simple.
std::optional<std::string> polygon_problem(const Polygon& polygon);

/// The same polygon, counter-clockwise (reversed if it was clockwise).
Polygon counter_clockwise(Polygon polygon);

/// Closed segments [a, b] and [c, d] share a point.
bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c, const Eigen::Vector2d& d);

/// Distance from p to the segment [a, b], m.
double distance_point_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b);

/// Distance between the segments [a, b] and [c, d] (0 if they intersect), m.
double distance_segment_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                const Eigen::Vector2d& c, const Eigen::Vector2d& d);

/// p strictly inside the polygon (crossing number; a point on the boundary may go either way).
bool contains(const Polygon& polygon, const Eigen::Vector2d& p);

/// Distance from p to the polygon's boundary, m.
double distance_to_boundary(const Polygon& polygon, const Eigen::Vector2d& p);

/// Signed distance to the boundary: negative inside, m.
double signed_distance(const Polygon& polygon, const Eigen::Vector2d& p);

/// The segment [a, b] touches the closed polygon (crosses an edge or lies inside).
bool segment_intersects_polygon(const Polygon& polygon, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b);

/// Distance from the segment [a, b] to the closed polygon (0 if it touches it), m.
double distance_segment_polygon(const Polygon& polygon, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b);

}  // namespace tcf::geometry

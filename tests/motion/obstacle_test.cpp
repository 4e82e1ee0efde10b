// Static obstacles: the edge partition's queries (neighbours seen from outside, visibility),
// RVO2's obstacle half-plane in a hand-computed case, the obstacle-clearance measure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/core/rng.hpp"
#include "robot_agent/motion/linear_program.hpp"
#include "robot_agent/motion/obstacle_set.hpp"
#include "robot_agent/motion/orca_obstacle.hpp"
#include "robot_agent/motion/roadmap.hpp"

namespace tcf::motion {
namespace {

using V = Eigen::Vector2d;

// The square [0, 2] x [0, 2], counter-clockwise.
const std::vector<V> kSquare = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};

TEST(ObstacleSet, RingLinksDirectionsAndConvexity) {
  ObstacleSet set;
  EXPECT_EQ(set.add(kSquare), 0);
  const std::vector<V> notch = {{10, 0}, {14, 0}, {12, 1}, {14, 4}, {10, 4}};  // reflex at (12, 1)
  EXPECT_EQ(set.add(notch), 4);
  set.process();
  EXPECT_EQ(set.vertex(3).next, 0);
  EXPECT_EQ(set.vertex(0).previous, 3);
  EXPECT_DOUBLE_EQ(set.vertex(1).direction.y(), 1.0);  // (2, 0) -> (2, 2)
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(set.vertex(i).convex);
  EXPECT_FALSE(set.vertex(6).convex);
  EXPECT_TRUE(set.vertex(5).convex);
  EXPECT_THROW(set.add(std::vector<V>{{0, 0}}), std::invalid_argument);
  EXPECT_THROW(set.add(std::vector<V>{{0, 0}, {0, 0}, {1, 1}}), std::invalid_argument);
}

TEST(ObstacleSet, NeighboursAreTheEdgesFacingThePointNearestFirst) {
  ObstacleSet set;
  set.add(kSquare);
  set.process();
  std::vector<ObstacleSet::Neighbor> near;
  // From (3, 1): only the right edge (2,0)->(2,2), at 1 m; the point is on the inner side of
  // the other three edges' lines, so they face away from it.
  set.neighbors(V(3, 1), 100.0, near);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].vertex, 1);
  EXPECT_DOUBLE_EQ(near[0].dist_sq, 1.0);
  // From (3, -1): right edge (corner (2,0), distance^2 2) and bottom edge (distance^2 2).
  set.neighbors(V(3, -1), 100.0, near);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_DOUBLE_EQ(near[0].dist_sq, 2.0);
  EXPECT_DOUBLE_EQ(near[1].dist_sq, 2.0);
  set.neighbors(V(3, -1), 1.9, near);  // out of range
  EXPECT_TRUE(near.empty());
  // A segment is seen from either side, by one of its two directed edges.
  ObstacleSet wall;
  wall.add(std::vector<V>{{0, 0}, {0, 4}});
  wall.process();
  wall.neighbors(V(-1, 2), 10.0, near);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].vertex, 1);
  wall.neighbors(V(1, 2), 10.0, near);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].vertex, 0);
}

TEST(ObstacleSet, VisibilityOfADiscAlongASegment) {
  ObstacleSet set;
  set.add(kSquare);
  set.process();
  EXPECT_FALSE(set.visible(V(-1, 1), V(3, 1), 0.1));          // straight through
  EXPECT_TRUE(set.visible(V(-1, 3), V(3, 3), 0.5));           // 1 m above the top edge
  EXPECT_FALSE(set.visible(V(-1, 3), V(3, 3), 1.5));          // the disc would graze it
  EXPECT_TRUE(set.visible(V(3, -1), V(3, 3), 0.9));           // beside the right edge
  EXPECT_TRUE(ObstacleSet().visible(V(0, 0), V(1, 1), 1.0));  // no obstacles
}

std::vector<V> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Brute force over every edge piece of the processed set: the distances of the edges within
// range that `p` lies strictly outside of, ascending (what neighbors() reports).
std::vector<double> edges_in_range(const ObstacleSet& set, const V& p, double range_sq) {
  std::vector<double> d;
  for (int i = 0; i < set.vertex_count(); ++i) {
    const V& q1 = set.vertex(i).point;
    const V& q2 = set.vertex(set.vertex(i).next).point;
    const V edge = q2 - q1;
    if (det2(q1 - p, edge) >= 0.0) continue;  // p is not right of (outside) the edge
    const double s = (p - q1).dot(edge) / edge.squaredNorm();
    const double d_sq = s < 0.0   ? (p - q1).squaredNorm()
                        : s > 1.0 ? (p - q2).squaredNorm()
                                  : (p - (q1 + s * edge)).squaredNorm();
    if (d_sq < range_sq) d.push_back(d_sq);
  }
  std::sort(d.begin(), d.end());
  return d;
}

TEST(ObstacleSet, NeighboursEqualBruteForceWithAndWithoutPolygonBoxes) {
  // A few polygons (each tested by its box before the partition is walked) and many (one box
  // of all): random rectangles, overlapping ones included, queried near and far.
  Rng rng(7);
  for (const int polygons : {3, 12}) {
    ObstacleSet set;
    for (int k = 0; k < polygons; ++k) {
      const double x = 40.0 * uniform01(rng) - 20.0, y = 40.0 * uniform01(rng) - 20.0;
      set.add(rect(x, y, x + 1.0 + 6.0 * uniform01(rng), y + 1.0 + 6.0 * uniform01(rng)));
    }
    set.process();
    int empty = 0, found = 0;
    std::vector<ObstacleSet::Neighbor> near;
    for (int q = 0; q < 2000; ++q) {
      const V p(60.0 * uniform01(rng) - 27.0, 60.0 * uniform01(rng) - 27.0);
      const double range_sq = 9.0;
      set.neighbors(p, range_sq, near);
      const std::vector<double> expected = edges_in_range(set, p, range_sq);
      ASSERT_EQ(near.size(), expected.size()) << "polygons " << polygons << " query " << q;
      for (std::size_t k = 0; k < near.size(); ++k) EXPECT_EQ(near[k].dist_sq, expected[k]);
      (near.empty() ? empty : found) += 1;
    }
    EXPECT_GT(empty, 50);
    EXPECT_GT(found, 50);
  }
  // Just inside and just outside 1 m of a square's right face.
  ObstacleSet square;
  square.add(kSquare);
  square.process();
  std::vector<ObstacleSet::Neighbor> near;
  square.neighbors(V(2.999999, 1), 1.0, near);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_NEAR(near[0].dist_sq, 0.999998, 1e-9);
  square.neighbors(V(3.000001, 1), 1.0, near);
  EXPECT_TRUE(near.empty());
}

TEST(ObstacleSet, PartitionSplitsCrossingEdgesAndQueriesSeeThePieces) {
  // A pinwheel of four bars around the origin: every edge line cuts another bar, so the
  // partition must split edges (16 vertices become 18).
  ObstacleSet set;
  set.add(rect(-1, 2, 4, 3));
  set.add(rect(2, -4, 3, 1));
  set.add(rect(-4, -3, 1, -2));
  set.add(rect(-3, -1, -2, 4));
  set.process();
  EXPECT_EQ(set.vertex_count(), 18);
  std::vector<ObstacleSet::Neighbor> near;
  set.neighbors(V(0, 0), 100.0, near);
  // The four inner faces at 2 m, and the far piece (y in [1, 4]) of the left bar's face split
  // at y = 1 by the line of the right bar's top edge, nearest at (-2, 1): sqrt(5) m.
  ASSERT_EQ(near.size(), 5u);
  for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(near[static_cast<std::size_t>(k)].dist_sq, 4.0);
  EXPECT_DOUBLE_EQ(near[4].dist_sq, 5.0);
  EXPECT_FALSE(set.visible(V(0, 0), V(0, 5), 0.1));     // through the top bar
  EXPECT_TRUE(set.visible(V(0, 0), V(0.5, 1.5), 0.1));  // short of it
}

TEST(ObstacleHalfPlane, WallAheadCapsTheApproachSpeed) {
  // Agent at the origin, radius 1, moving at (1, 0) towards a wall x = 5 (y in [-10, 10]),
  // tau_obst 5 s: the cut-off line of the edge / tau, moved in by r / tau, allows
  // v_x <= (5 - 1) / 5 = 0.8.
  ObstacleSet wall;
  wall.add(std::vector<V>{{5, -10}, {5, 10}});
  wall.process();
  std::vector<ObstacleSet::Neighbor> near;
  wall.neighbors(V(0, 0), 11.0 * 11.0, near);
  ASSERT_EQ(near.size(), 1u);
  HalfPlane lines[1];
  ASSERT_EQ(obstacle_half_planes(wall, near, V(0, 0), V(1, 0), 1.0, 1.0 / 5.0, lines), 1u);
  EXPECT_NEAR(lines[0].point.x(), 0.8, 1e-12);
  EXPECT_NEAR(lines[0].direction.y(), 1.0, 1e-12);
  V v;
  ASSERT_EQ(solve_lp2(lines, 2.0, V(1.5, 0.3), false, v), 1u);
  EXPECT_NEAR(v.x(), 0.8, 1e-12);
  EXPECT_NEAR(v.y(), 0.3, 1e-12);
}

TEST(ObstacleHalfPlane, TouchingAnEdgeAllowsOnlyMovingAway) {
  ObstacleSet wall;
  wall.add(std::vector<V>{{5, -10}, {5, 10}});
  wall.process();
  std::vector<ObstacleSet::Neighbor> near;
  wall.neighbors(V(4.5, 0), 100.0, near);  // 0.5 m from the wall, radius 1
  HalfPlane lines[1];
  ASSERT_EQ(obstacle_half_planes(wall, near, V(4.5, 0), V(0, 0), 1.0, 0.2, lines), 1u);
  EXPECT_EQ(lines[0].point, V(0, 0));
  V v;
  solve_lp2(lines, 2.0, V(1, 1), false, v);
  EXPECT_NEAR(v.x(), 0.0, 1e-12);  // no component towards the wall
  EXPECT_NEAR(v.y(), 1.0, 1e-12);
}

TEST(PolygonDistance, InsideIsZeroOutsideIsToTheNearestEdge) {
  EXPECT_EQ(polygon_distance(kSquare, V(1, 1)), 0.0);
  EXPECT_DOUBLE_EQ(polygon_distance(kSquare, V(5, 1)), 3.0);
  EXPECT_DOUBLE_EQ(polygon_distance(kSquare, V(5, 6)), 5.0);  // corner (2, 2): 3-4-5
  EXPECT_DOUBLE_EQ(polygon_distance(std::vector<V>{{0, 0}, {0, 4}}, V(-1, 2)), 1.0);
}

TEST(Roadmap, ShortestPathsAroundASquare) {
  // Goal (0, -3) below the square [-1, 1]^2, vertices at its corners 0.5 m out: from (0, 3)
  // the path goes over a top corner, a bottom corner, the goal.
  ObstacleSet set;
  set.add(std::vector<V>{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  set.process();
  Roadmap map({{0, -3}, {1.5, 1.5}, {1.5, -1.5}, {-1.5, 1.5}, {-1.5, -1.5}, {0, 3}}, {0}, set, 0.2);
  EXPECT_DOUBLE_EQ(map.distance_to_goal(2, 0), std::sqrt(1.5 * 1.5 + 1.5 * 1.5));
  EXPECT_DOUBLE_EQ(map.distance_to_goal(1, 0), 3.0 + std::sqrt(4.5));
  EXPECT_DOUBLE_EQ(map.distance_to_goal(5, 0),
                   std::sqrt(1.5 * 1.5 + 1.5 * 1.5) + 3.0 + std::sqrt(4.5));
  EXPECT_EQ(map.next_vertex(V(0.2, 3), 0, set, 0.2), 1);  // the nearer top corner
  EXPECT_EQ(map.next_vertex(V(0, -2.5), 0, set, 0.2), 0);
}

}  // namespace
}  // namespace tcf::motion

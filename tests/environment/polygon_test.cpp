// tcf_geometry's polygon primitives: area and orientation by hand, the simple-polygon
// check's cases, containment and distances.
#include "common/geometry/polygon.hpp"

#include <gtest/gtest.h>

namespace tcf::geometry {
namespace {

const Polygon kSquare{{0, 0}, {2, 0}, {2, 2}, {0, 2}};

TEST(Polygon, area_sign_gives_the_orientation) {
  EXPECT_DOUBLE_EQ(signed_area(kSquare), 4.0);
  const Polygon clockwise(kSquare.rbegin(), kSquare.rend());
  EXPECT_DOUBLE_EQ(signed_area(clockwise), -4.0);
  EXPECT_DOUBLE_EQ(signed_area(counter_clockwise(clockwise)), 4.0);
  EXPECT_DOUBLE_EQ(signed_area({{0, 0}, {3, 0}, {0, 4}}), 6.0);
}

TEST(Polygon, simple_check_names_each_defect) {
  EXPECT_FALSE(polygon_problem(kSquare));
  EXPECT_FALSE(polygon_problem({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}}));  // concave is fine
  EXPECT_EQ(polygon_problem({{0, 0}, {1, 0}}), "fewer than 3 vertices (2)");
  EXPECT_EQ(polygon_problem({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), "edges 0 and 2 cross");
  EXPECT_EQ(polygon_problem({{0, 0}, {1, 0}, {2, 0}}), "zero area");
  EXPECT_EQ(polygon_problem({{0, 0}, {2, 0}, {0, 0}, {0, 2}}),
            "vertices 0 and 2 are the same point");
  // A spike folding back along its own edge: (0,0)->(3,0)->(2,0) overlap.
  EXPECT_EQ(polygon_problem({{0, 0}, {3, 0}, {2, 0}, {2, 2}}), "edges 0 and 2 cross");
  // A vertex touching a non-adjacent edge (a pinch) is not simple either.
  EXPECT_EQ(polygon_problem({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}), "edges 0 and 2 cross");
}

TEST(Polygon, containment_and_signed_distance) {
  EXPECT_TRUE(contains(kSquare, {1, 1}));
  EXPECT_FALSE(contains(kSquare, {3, 1}));
  EXPECT_DOUBLE_EQ(signed_distance(kSquare, {1, 1.5}), -0.5);
  EXPECT_DOUBLE_EQ(signed_distance(kSquare, {5, 6}), 5.0);  // to the corner (2, 2): 3-4-5
  EXPECT_DOUBLE_EQ(distance_point_segment({1, 1}, {0, 0}, {2, 0}), 1.0);
  EXPECT_DOUBLE_EQ(distance_point_segment({-3, 4}, {0, 0}, {2, 0}), 5.0);
}

TEST(Polygon, segment_tests) {
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {2, 0}, {3, 1}));   // sharing an end
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));  // collinear, apart
  EXPECT_DOUBLE_EQ(distance_segment_segment({0, 0}, {1, 0}, {2, 0}, {3, 0}), 1.0);
  EXPECT_DOUBLE_EQ(distance_segment_segment({0, 1}, {2, 1}, {1, 3}, {1, 5}), 2.0);
  EXPECT_TRUE(segment_intersects_polygon(kSquare, {-1, 1}, {3, 1}));
  EXPECT_TRUE(segment_intersects_polygon(kSquare, {0.5, 0.5}, {1.5, 1.5}));  // inside
  EXPECT_FALSE(segment_intersects_polygon(kSquare, {-1, 3}, {3, 3}));
  EXPECT_DOUBLE_EQ(distance_segment_polygon(kSquare, {-1, 3}, {3, 3}), 1.0);
}

}  // namespace
}  // namespace tcf::geometry

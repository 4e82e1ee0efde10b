// inflate(): the outline of a polygon grown by a disc is never inside the exact inflation
// and at most radius / cos(step / 2) from the polygon; a square's by hand; concave corners.
#include "common/environment/inflate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tcf::environment {
namespace {

using geometry::Polygon;

TEST(Inflate, a_square_gets_two_arc_points_per_corner_at_the_circumscribed_distance) {
  const Polygon square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const Polygon outline = inflate(square, 0.5);
  ASSERT_EQ(outline.size(), 8u);  // 90 degrees in 45 degree steps: 2 points a corner
  const double reach = 0.5 / std::cos(M_PI / 8);
  // At corner (2, 0): the arc from -90 to 0 degrees, points at -67.5 and -22.5 degrees.
  EXPECT_NEAR(outline[2].x(), 2 + reach * std::cos(-3 * M_PI / 8), 1e-12);
  EXPECT_NEAR(outline[2].y(), reach * std::sin(-3 * M_PI / 8), 1e-12);
  // Area: the square, four 2 x 0.5 strips and a circumscribed octagon of inradius 0.5.
  const double octagon = 8 * 0.5 * 0.5 * std::tan(M_PI / 8);
  EXPECT_NEAR(geometry::signed_area(outline), 4 + 4 * 2 * 0.5 + octagon, 1e-12);
}

TEST(Inflate, every_outline_point_is_between_radius_and_its_bound) {
  const Polygon triangle{{0, 0}, {5, 0}, {1, 3}};
  for (const double radius : {0.1, 0.7, 2.0}) {
    const Polygon outline = inflate(triangle, radius);
    const double bound = radius / std::cos(M_PI / 8);
    for (std::size_t i = 0; i < outline.size(); ++i) {
      // Along each outline edge, not only at its vertices.
      for (double t = 0; t <= 1.0; t += 0.125) {
        const Eigen::Vector2d p = (1 - t) * outline[i] + t * outline[(i + 1) % outline.size()];
        const double d = geometry::signed_distance(triangle, p);
        EXPECT_GE(d, radius - 1e-9);
        EXPECT_LE(d, bound + 1e-9);
      }
    }
  }
}

TEST(Inflate, a_concave_corner_gets_the_meeting_point_of_its_offset_edges) {
  // An L: the concave corner at (1, 1).
  const Polygon l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const Polygon outline = inflate(l_shape, 0.25);
  const bool has_miter = std::any_of(outline.begin(), outline.end(), [](const auto& p) {
    return (p - Eigen::Vector2d(1.25, 1.25)).norm() < 1e-12;
  });
  EXPECT_TRUE(has_miter);
  EXPECT_EQ(outline.size(), 5u * 2 + 1);  // five convex corners of 90 degrees, one concave
}

}  // namespace
}  // namespace tcf::environment

// k-d tree neighbour queries agree with brute force on seeded random points.
#include "robot_agent/motion/kd_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/core/rng.hpp"

namespace tcf::motion {
namespace {

std::vector<Eigen::Vector2d> random_points(int n, double extent, Rng& rng) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) {
    pts.emplace_back(extent * (uniform01(rng) - 0.5), extent * (uniform01(rng) - 0.5));
  }
  return pts;
}

TEST(KdTree, NearestMatchesBruteForce) {
  Rng rng(42);
  const auto pts = random_points(2000, 200.0, rng);
  KdTree tree;
  tree.build(pts);
  std::vector<KdTree::Neighbor> out(10);
  for (int q = 0; q < 300; ++q) {
    const int self = q * 5;
    const double radius = 15.0;
    const int got = tree.nearest(pts[static_cast<std::size_t>(self)], self, radius, 10, out.data());
    std::vector<std::pair<double, int>> brute;
    for (int j = 0; j < static_cast<int>(pts.size()); ++j) {
      if (j == self) continue;
      const double d2 =
          (pts[static_cast<std::size_t>(j)] - pts[static_cast<std::size_t>(self)]).squaredNorm();
      if (d2 < radius * radius) brute.emplace_back(d2, j);
    }
    std::sort(brute.begin(), brute.end());
    ASSERT_EQ(got, static_cast<int>(std::min<std::size_t>(10, brute.size())));
    for (int k = 0; k < got; ++k) {
      EXPECT_EQ(out[static_cast<std::size_t>(k)].dist_sq, brute[static_cast<std::size_t>(k)].first);
    }
  }
}

TEST(KdTree, WithinVisitsExactlyTheDiscAndOrderIsAPermutation) {
  Rng rng(7);
  const auto pts = random_points(500, 50.0, rng);
  KdTree tree;
  tree.build(pts);
  const Eigen::Vector2d q(3.0, -4.0);
  int visited = 0;
  tree.within(q, 10.0, [&](int j, double d2) {
    EXPECT_LT(d2, 100.0);
    EXPECT_NEAR(d2, (pts[static_cast<std::size_t>(j)] - q).squaredNorm(), 1e-9);
    ++visited;
  });
  const auto inside = std::count_if(
      pts.begin(), pts.end(), [&](const Eigen::Vector2d& p) { return (p - q).norm() < 10.0; });
  EXPECT_EQ(visited, inside);
  std::vector<int> order = tree.order();
  std::sort(order.begin(), order.end());
  for (int i = 0; i < 500; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
}

// The per-leaf search over gathered candidates gives nearest_in()'s neighbours, neighbour for
// neighbour, also on a grid where many distances tie (the k-best rule decides among them).
TEST(KdTree, NearestAmongGatheredIsTheLeastByDistanceThenIndex) {
  Rng rng(11);
  std::vector<Eigen::Vector2d> grid;
  for (int x = 0; x < 30; ++x) {
    for (int y = 0; y < 30; ++y) grid.emplace_back(2.0 * x, 2.0 * y);
  }
  for (const auto& pts : {random_points(1500, 120.0, rng), grid}) {
    KdTree tree;
    tree.build(pts);
    std::vector<int> leaves;
    KdTree::Candidates candidates;
    std::vector<KdTree::Neighbor> a(10), b(10);
    int compared = 0;
    for (int l = 0; l < tree.leaf_count(); ++l) {
      const double radius = 7.0;
      tree.leaf_candidates(l, radius, leaves);
      tree.gather(leaves, candidates);
      const auto [first, last] = tree.leaf_slots(l);
      for (int slot = first; slot < last; ++slot) {
        const int i = tree.order()[static_cast<std::size_t>(slot)];
        const Eigen::Vector2d& q = pts[static_cast<std::size_t>(i)];
        const int na = tree.nearest_in(leaves, q, i, radius, 10, a.data());
        const int nb = tree.nearest_among(candidates, q, i, radius, 10, b.data());
        // nearest_among: exactly the 10 least by (distance, index) of all points (brute force).
        std::vector<std::pair<double, int>> brute;
        for (int j = 0; j < static_cast<int>(pts.size()); ++j) {
          const double d2 = (pts[static_cast<std::size_t>(j)] - q).squaredNorm();
          if (j != i && d2 < radius * radius) brute.emplace_back(d2, j);
        }
        std::sort(brute.begin(), brute.end());
        ASSERT_EQ(nb, static_cast<int>(std::min<std::size_t>(10, brute.size())));
        // nearest_in: the same distances (on the grid, ties at the 10th distance may keep
        // another point of that distance).
        ASSERT_EQ(na, nb);
        for (int k = 0; k < na; ++k) {
          EXPECT_EQ(b[static_cast<std::size_t>(k)].index,
                    brute[static_cast<std::size_t>(k)].second);
          EXPECT_EQ(b[static_cast<std::size_t>(k)].dist_sq,
                    brute[static_cast<std::size_t>(k)].first);
          EXPECT_EQ(a[static_cast<std::size_t>(k)].dist_sq, b[static_cast<std::size_t>(k)].dist_sq);
        }
        compared += na == 10 ? 1 : 0;
      }
    }
    EXPECT_GT(compared, 100);  // the k-best limit was hit, not only short lists
  }
}

TEST(KdTree, DuplicatePointsAndEmpty) {
  KdTree tree;
  tree.build(std::vector<Eigen::Vector2d>{});
  KdTree::Neighbor n{};
  EXPECT_EQ(tree.nearest({0, 0}, -1, 1.0, 1, &n), 0);
  std::vector<Eigen::Vector2d> same(20, Eigen::Vector2d(1, 1));
  tree.build(same);
  std::vector<KdTree::Neighbor> out(5);
  EXPECT_EQ(tree.nearest({1, 1}, 3, 0.5, 5, out.data()), 5);
  EXPECT_EQ(out[0].dist_sq, 0.0);
}

}  // namespace
}  // namespace tcf::motion

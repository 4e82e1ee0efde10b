// Verlet neighbour lists return exactly what the k-d tree returns, over seeded random crowds
// that move between queries, and the crowd planner's trajectories do not depend on the skin.
#include "robot_agent/motion/neighbor_lists.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "common/core/rng.hpp"
#include "robot_agent/motion/crowd_scenarios.hpp"

namespace tcf::motion {
namespace {

// Every leaf's points gathered: nearest_among over them is the all-points answer.
int tree_nearest(const KdTree& tree, int self, const std::vector<Eigen::Vector2d>& pts,
                 double radius, int k, KdTree::Neighbor* out) {
  std::vector<int> leaves(static_cast<std::size_t>(tree.leaf_count()));
  std::iota(leaves.begin(), leaves.end(), 0);
  KdTree::Candidates all;
  tree.gather(leaves, all);
  return tree.nearest_among(all, pts[static_cast<std::size_t>(self)], self, radius, k, out);
}

struct Case {
  int points;
  double extent_m;  // square side
  double step_m;    // largest move per query and coordinate
  double skin_m;
  int k;
};

class ListsVsTree : public ::testing::TestWithParam<Case> {};

TEST_P(ListsVsTree, SameNeighboursInTheSameOrderEveryQuery) {
  const Case c = GetParam();
  const double radius = 15.0;
  Rng rng(7 + static_cast<std::uint64_t>(c.points));
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < c.points; ++i) {
    pts.emplace_back(c.extent_m * uniform01(rng), c.extent_m * uniform01(rng));
  }
  // Lists rebuilt by a tree query per point and by all pairs, both against the tree.
  NeighborLists lists(c.skin_m), pair_lists(c.skin_m);
  KdTree tree;
  std::vector<KdTree::Neighbor> got(static_cast<std::size_t>(c.k)), want(got.size()), scratch;
  const std::vector<double> radii(pts.size(), radius);
  int rebuilds = 0, compared = 0;
  for (int step = 0; step < 60; ++step) {
    if (lists.stale(pts)) {
      ++rebuilds;
      tree.build(pts);
      lists.begin_rebuild(pts);
      for (int i = 0; i < c.points; ++i) lists.rebuild(i, tree, pts, radius);
    }
    if (pair_lists.stale(pts)) {
      pair_lists.begin_rebuild(pts);
      pair_lists.rebuild_all_pairs(pts, radii);
    }
    tree.build(pts);  // the reference sees the current positions
    for (int i = 0; i < c.points; ++i) {
      const int n_want = tree_nearest(tree, i, pts, radius, c.k, want.data());
      for (NeighborLists* l : {&lists, &pair_lists}) {
        const int n_got = l->nearest(i, pts, radius, c.k, got.data(), scratch);
        ASSERT_EQ(n_got, n_want) << "step " << step << " point " << i;
        for (int n = 0; n < n_got; ++n) {
          ASSERT_EQ(got[static_cast<std::size_t>(n)].index,
                    want[static_cast<std::size_t>(n)].index);
          ASSERT_EQ(got[static_cast<std::size_t>(n)].dist_sq,
                    want[static_cast<std::size_t>(n)].dist_sq);
        }
      }
      compared += n_want;
    }
    for (Eigen::Vector2d& p : pts) {  // a random walk, some points at the largest step
      p += c.step_m * Eigen::Vector2d(2.0 * uniform01(rng) - 1.0, 2.0 * uniform01(rng) - 1.0);
    }
  }
  EXPECT_GT(rebuilds, 1);  // the moves did force rebuilds, so the skin rule was exercised
  EXPECT_GT(compared, 60 * c.points);
}

INSTANTIATE_TEST_SUITE_P(Crowds, ListsVsTree,
                         ::testing::Values(Case{200, 60.0, 0.5, 2.0, 10},     // dense, k binds
                                           Case{300, 300.0, 0.9, 4.0, 10},    // sparse
                                           Case{150, 40.0, 0.05, 0.5, 4},     // small skin
                                           Case{120, 80.0, 2.0, 20.0, 30}));  // big steps

TEST(NeighborLists, AllPairsRebuildKeepsEveryPointWithinItsOwnRadiusPlusSkin) {
  Rng rng(11);
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> radii;
  for (int i = 0; i < 90; ++i) {
    pts.emplace_back(60.0 * uniform01(rng), 60.0 * uniform01(rng));
    radii.push_back(3.0 + 12.0 * uniform01(rng));  // each point its own neighbour distance
  }
  const double skin = 2.0;
  NeighborLists lists(skin);
  lists.begin_rebuild(pts);
  lists.rebuild_all_pairs(pts, radii);
  std::vector<KdTree::Neighbor> got(pts.size()), scratch;
  int total = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    // Querying with radius + skin returns the whole list: it must be every other point
    // strictly within it, nearest first.
    const double reach = radii[i] + skin;
    const int n = lists.nearest(static_cast<int>(i), pts, reach, static_cast<int>(pts.size()),
                                got.data(), scratch);
    std::vector<KdTree::Neighbor> want;
    for (std::size_t j = 0; j < pts.size(); ++j) {
      const double dx = pts[j].x() - pts[i].x(), dy = pts[j].y() - pts[i].y();
      const double d2 = dx * dx + dy * dy;
      if (j != i && d2 < reach * reach) want.push_back({d2, static_cast<int>(j)});
    }
    std::sort(want.begin(), want.end(), precedes);
    ASSERT_EQ(n, static_cast<int>(want.size())) << "point " << i;
    for (int k = 0; k < n; ++k) {
      EXPECT_EQ(got[static_cast<std::size_t>(k)].index, want[static_cast<std::size_t>(k)].index);
    }
    total += n;
  }
  EXPECT_GT(total, 600);  // about 9 per point; the radii differ, so asymmetric pairs occur
}

TEST(NeighborLists, StaleExactlyWhenAPointMovedMoreThanHalfTheSkin) {
  std::vector<Eigen::Vector2d> pts = {{0, 0}, {10, 0}, {20, 5}};
  NeighborLists lists(2.0);
  EXPECT_TRUE(lists.stale(pts));  // never built
  lists.begin_rebuild(pts);
  EXPECT_FALSE(lists.stale(pts));
  pts[1].x() += 0.999;  // within skin / 2 = 1 m (less the 1e-6 m margin)
  EXPECT_FALSE(lists.stale(pts));
  pts[1].x() += 0.001;  // exactly 1 m: beyond the margin
  EXPECT_TRUE(lists.stale(pts));
  pts[1].x() = 10.0;
  pts.emplace_back(0, 0);  // another count
  EXPECT_TRUE(lists.stale(pts));
  EXPECT_THROW(NeighborLists(0.0), std::invalid_argument);
  EXPECT_THROW(NeighborLists(1e-4), std::invalid_argument);
  CrowdParams params;
  params.neighbor_skin_m = -1.0;
  EXPECT_THROW(CrowdPlanner{params}, std::invalid_argument);
  params.neighbor_skin_m = 0.0;  // the k-d tree search
  EXPECT_NO_THROW(CrowdPlanner{params});
}

// FNV-1a over the bit pattern of every position of every step.
std::uint64_t hash_of(const CrowdRunResult& r) {
  std::uint64_t h = 14695981039346656037ull;
  for (const auto& step : r.trajectory) {
    for (const Eigen::Vector2d& p : step) {
      for (const double v : {p.x(), p.y()}) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        h = (h ^ bits) * 1099511628211ull;
      }
    }
  }
  return h;
}

TEST(NeighborLists, CrowdTrajectoriesDoNotDependOnTheSkin) {
  for (const char* name : {"blocks", "circle"}) {
    CrowdScenario s = make_crowd_scenario(name, 60, Planner::kOrca);
    CrowdRunOptions o;
    o.record = true;
    o.steps_max = 400;
    s.crowd.neighbor_skin_m = 0.0;  // the k-d tree every step
    const CrowdRunResult tree = run_crowd(s, o);
    for (const double skin : {0.01, 1.0, 4.0, 30.0}) {
      s.crowd.neighbor_skin_m = skin;
      const CrowdRunResult lists = run_crowd(s, o);
      EXPECT_EQ(lists.steps, tree.steps) << name << " skin " << skin;
      EXPECT_EQ(hash_of(lists), hash_of(tree)) << name << " skin " << skin;
    }
  }
}

}  // namespace
}  // namespace tcf::motion

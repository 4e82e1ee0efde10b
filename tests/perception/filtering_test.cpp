// Filters of thesis 4.3.3 and beyond: k-means (eq. 4.46) on hand-made points, the
// robust grouping by tag id, and fusing several robots' estimates.
#include <gtest/gtest.h>

#include "common/perception/matching.hpp"
#include "common/perception/poi_estimate.hpp"
#include "robot_agent/perception/kmeans.hpp"

namespace tcf::perception {
namespace {

TEST(KMeans, HandMadeThreeClusters) {
  // Three pairs 2 m apart: centres at the pair midpoints, every point 1 m from its
  // centre, so the inertia of eq. 4.46 is 6 m^2.
  const std::vector<Eigen::Vector2d> pts = {{0, 0}, {0, 2}, {10, 0}, {10, 2}, {5, 10}, {5, 12}};
  Rng rng(1);
  const KMeansResult r = kmeans(pts, 3, rng);
  ASSERT_EQ(r.centers.size(), 3u);
  EXPECT_NEAR(r.inertia, 6.0, 1e-12);
  std::vector<Eigen::Vector2d> want = {{0, 1}, {10, 1}, {5, 11}};
  for (const auto& w : want) {
    double best = 1e9;
    for (const auto& c : r.centers) best = std::min(best, (c - w).norm());
    EXPECT_LT(best, 1e-12);
  }
  EXPECT_EQ(r.labels[0], r.labels[1]);
  EXPECT_NE(r.labels[0], r.labels[2]);
  EXPECT_EQ(r.counts, (std::vector<int>{2, 2, 2}));
}

TEST(KMeans, SameSeedSameResultAndNClampedToPoints) {
  const std::vector<Eigen::Vector2d> pts = {{0, 0}, {1, 0}};
  Rng rng(3);
  EXPECT_EQ(kmeans(pts, 5, rng).centers.size(), 2u);
  EXPECT_NEAR(kmeans(pts, 5, rng).inertia, 0.0, 1e-15);
  EXPECT_TRUE(kmeans({}, 3, rng).centers.empty());
}

// The thesis's Tag 1 failure (Table 6.4): a tag seen a few times next to a tag seen many
// times along an elongated streak. Splitting the streak costs less inertia than giving the
// lone tag its own cluster, so k-means moves the lone tag's centre onto the streak.
// Grouping by decoded id cannot mix them.
TEST(Filtering, GroupingByTagIdAvoidsTheKMeansMixOfTable64) {
  std::vector<RawObservation> obs;
  auto add = [&](int tag, double x, double y) {
    RawObservation o;
    o.tag_id = tag;
    o.position_m = {x, y, 0.0};
    obs.push_back(o);
  };
  add(1, 0.0, 0.0);  // lone tag at the origin, 3 sightings
  add(1, 0.0, 0.0);
  add(1, 0.0, 0.0);
  for (int i = 0; i < 100; ++i) add(24, 1.0 + 0.8 * (i / 99.0 - 0.5), 0.0);  // streak at x = 1
  for (int i = 0; i < 100; ++i) add(28, 10.0, 0.8 * (i / 99.0 - 0.5));       // far tag
  std::vector<Poi> truth = {
      {1, 1, {0, 0, 0}, 0.5, 0}, {24, 24, {1, 0, 0}, 0.5, 0}, {28, 28, {10, 0, 0}, 0.5, 0}};
  std::vector<Eigen::Vector2d> xy;
  for (const auto& o : obs) xy.emplace_back(o.position_m.x(), o.position_m.y());
  Rng rng(7);
  const KMeansResult km = kmeans(xy, 3, rng);
  std::vector<PoiEstimate> km_est;
  for (const auto& c : km.centers)
    km_est.push_back(PoiEstimate{-1, -1, {c.x(), c.y(), 0}, Eigen::Matrix3d::Zero(), 0, 0});
  const PoiEvaluation km_ev = evaluate(km_est, truth);
  const PoiEvaluation id_ev = evaluate(group_by_tag_id(obs), truth);
  EXPECT_GT(km_ev.max_error_m, 0.5);   // the lone tag's centre sits ~0.8 m away
  EXPECT_LT(id_ev.max_error_m, 1e-9);  // robust mean of each id's own sightings
  EXPECT_EQ(id_ev.found, 3);
}

TEST(Filtering, RobustAverageIgnoresOutliersAndReportsCovariance) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20; ++i) pts.emplace_back(1.0 + 0.01 * ((i % 5) - 2), 2.0, 0.0);
  pts.emplace_back(6.0, 2.0, 0.0);  // three wild sightings
  pts.emplace_back(1.0, -3.0, 0.0);
  pts.emplace_back(-4.0, 7.0, 0.0);
  GroupingParams params;
  params.floor_m = 0.0;
  const PoiEstimate e = robust_average(pts, params);
  EXPECT_LT((e.position_m - Eigen::Vector3d(1.0, 2.0, 0.0)).norm(), 0.005);
  EXPECT_EQ(e.observations, 23);
  EXPECT_GT(e.inlier_weight, 20.0);
  EXPECT_LT(e.inlier_weight, 21.0);  // the outliers keep a small Huber weight
  // x spread of the inliers is 0.01^2 * 2 = 2e-4 m^2; the covariance of the mean is ~1e-5.
  EXPECT_GT(e.covariance_m2(0, 0), 0.5e-5);
  EXPECT_LT(e.covariance_m2(0, 0), 3e-5);
  EXPECT_NEAR(e.covariance_m2(2, 2), 0.0, 1e-15);  // all on the ground
}

TEST(Filtering, GroupingDropsRarelySeenIds) {
  std::vector<RawObservation> obs;
  obs.resize(1);
  obs[0].tag_id = 99;  // a decode seen once: below min_observations = 2
  EXPECT_TRUE(group_by_tag_id(obs).empty());
}

TEST(Filtering, FuseWeighsRobotsByObservations) {
  PoiEstimate a{5, 5, {1.0, 0.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-4, 30, 30};
  PoiEstimate b{5, 5, {2.0, 0.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-4, 10, 10};
  PoiEstimate c{7, 7, {0.0, 3.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-4, 4, 4};
  const auto fused = fuse_estimates({a, c, b});
  ASSERT_EQ(fused.size(), 2u);
  EXPECT_EQ(fused[0].tag_id, 5);
  EXPECT_NEAR(fused[0].position_m.x(), 1.25, 1e-12);  // (30 * 1 + 10 * 2) / 40
  EXPECT_EQ(fused[0].observations, 40);
  EXPECT_TRUE(fused[1].position_m.isApprox(c.position_m));
}

}  // namespace
}  // namespace tcf::perception

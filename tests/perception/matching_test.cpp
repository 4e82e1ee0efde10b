// Hungarian matching (linear sum assignment) and the POI evaluation on hand-made cases.
#include "common/perception/matching.hpp"

#include <gtest/gtest.h>

namespace tcf::perception {
namespace {

double total(const Eigen::MatrixXd& cost, const std::vector<int>& a) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] >= 0) s += cost(static_cast<int>(i), a[i]);
  }
  return s;
}

TEST(Hungarian, SquareHandMadeOptimum) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3, 2, 0, 5, 3, 2, 2;  // optimum 1 + 2 + 2 = 5: rows 0->1, 1->0, 2->2
  const auto a = hungarian(c);
  EXPECT_EQ(a, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(total(c, a), 5.0);
}

TEST(Hungarian, BeatsGreedyNearestNeighbour) {
  // Greedy takes (0,0) = 1 first and then must pay 100: 101. The optimum is 2 + 3 = 5.
  Eigen::MatrixXd c(2, 2);
  c << 1, 2, 3, 100;
  const auto a = hungarian(c);
  EXPECT_EQ(a, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(total(c, a), 5.0);
}

TEST(Hungarian, RectangularBothWays) {
  Eigen::MatrixXd wide(2, 3);
  wide << 5, 1, 9, 1, 4, 9;  // rows pick columns 1 and 0; column 2 unused
  EXPECT_EQ(hungarian(wide), (std::vector<int>{1, 0}));
  Eigen::MatrixXd tall = wide.transpose();  // 3 rows, 2 columns: row 2 unassigned
  EXPECT_EQ(hungarian(tall), (std::vector<int>{1, 0, -1}));
}

TEST(Hungarian, MatchesBruteForceOn5x5) {
  Eigen::MatrixXd c(5, 5);
  c << 7, 53, 183, 439, 863, 497, 383, 563, 79, 973, 287, 63, 343, 169, 583, 627, 343, 773, 959,
      943, 767, 473, 103, 699, 303;
  std::vector<int> perm = {0, 1, 2, 3, 4};
  double best = 1e18;
  do {
    best = std::min(best, total(c, perm));
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_DOUBLE_EQ(total(c, hungarian(c)), best);
}

TEST(Evaluate, FoundMissedSpuriousAndErrors) {
  const std::vector<Poi> truth = {
      {1, 1, {0, 0, 0}, 0.5, 0}, {2, 2, {10, 0, 0}, 0.5, 0}, {3, 3, {0, 10, 0}, 0.5, 0}};
  std::vector<PoiEstimate> est(3);
  est[0].position_m = {0.3, 0.4, 0.0};   // POI 1, error 0.5
  est[1].position_m = {10.0, 0.1, 5.0};  // POI 2, planar error 0.1 (z ignored)
  est[2].position_m = {30.0, 30.0, 0};   // nothing near: spurious, and POI 3 missed
  est[0].tag_id = 1;
  est[1].tag_id = 3;  // wrong id on a found POI
  const PoiEvaluation ev = evaluate(est, truth);
  EXPECT_EQ(ev.pois, 3);
  EXPECT_EQ(ev.found, 2);
  EXPECT_EQ(ev.missed, 1);
  EXPECT_EQ(ev.spurious, 1);
  EXPECT_EQ(ev.tag_id_mismatches, 1);
  EXPECT_NEAR(ev.mean_error_m, 0.3, 1e-12);
  EXPECT_NEAR(ev.max_error_m, 0.5, 1e-12);
  EXPECT_FALSE(ev.matches[0].found);  // missed listed first
  EXPECT_EQ(ev.matches[0].poi_id, 3);
  EXPECT_NEAR(ev.matches[1].error_m, 0.5, 1e-12);  // then by decreasing error
  // Fewer estimates than POIs; 3D metric.
  EvaluationParams p3;
  p3.planar = false;
  const PoiEvaluation ev3 = evaluate({est[1]}, truth, p3);
  EXPECT_EQ(ev3.found, 0);  // 3D distance 5.001 > the 2 m gate
  EXPECT_EQ(ev3.missed, 3);
  EXPECT_EQ(ev3.spurious, 1);
}

}  // namespace
}  // namespace tcf::perception

namespace tcf::perception {
namespace {

PoiEstimate estimate_at(int tag_id, double x, double y) {
  PoiEstimate e;
  e.id = tag_id;
  e.tag_id = tag_id;
  e.position_m = {x, y, 0.0};
  e.observations = 3;
  return e;
}

TEST(EvaluatePois, APoiUnderARoofIsNotVisibleNotMissed) {
  // Three tags: one in the open (found), one under a 5 m shed's roof, one under a no-fly
  // zone, which hides nothing and, unseen here, is missed.
  const std::vector<Poi> truth = {
      {0, 10, {0.0, 0.0, 0.0}}, {1, 11, {10.5, 0.5, 0.0}}, {2, 12, {-10.0, 0.0, 0.0}}};
  Environment environment;
  Obstacle shed, zone;
  shed.vertices = {{10.0, 0.0}, {11.0, 0.0}, {11.0, 1.0}, {10.0, 1.0}};
  shed.height_m = 5.0;
  zone.vertices = {{-11.0, -1.0}, {-9.0, -1.0}, {-9.0, 1.0}, {-11.0, 1.0}};
  zone.blocks = Blocks::kAerial;
  environment.obstacles = {shed, zone};
  EvaluationParams params;
  params.roofs = roof_footprints(environment);
  ASSERT_EQ(params.roofs.size(), 1u);  // the no-fly zone is no roof
  const PoiEvaluation ev = evaluate({estimate_at(10, 0.1, 0.0)}, truth, params);
  EXPECT_EQ(ev.pois, 3);
  EXPECT_EQ(ev.found, 1);
  EXPECT_EQ(ev.not_visible, 1);
  EXPECT_EQ(ev.not_visible_ids, std::vector<int>{1});
  EXPECT_EQ(ev.missed, 1);  // tag 12 only
  EXPECT_EQ(ev.spurious, 0);
  EXPECT_EQ(ev.matches.size(), 2u);
  EXPECT_NEAR(ev.mean_error_m, 0.1, 1e-12);
  // Without the roofs the shed's tag counts as missed.
  const PoiEvaluation open = evaluate({estimate_at(10, 0.1, 0.0)}, truth);
  EXPECT_EQ(open.not_visible, 0);
  EXPECT_EQ(open.missed, 2);
}

}  // namespace
}  // namespace tcf::perception

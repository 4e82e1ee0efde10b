// Thesis validation scenarios (Table A.17 with Table A.18 parameters, Table A.22 Wafflebots)
// and small circle crowds, for the thesis RVO and for ORCA.
#include "robot_agent/motion/crowd_scenarios.hpp"

#include <gtest/gtest.h>

#include <string>
#include <tuple>

namespace tcf::motion {
namespace {

constexpr int kSettleSteps = 200;

// Largest displacement of any agent over the last `window` recorded steps.
double late_motion(const CrowdRunResult& r, std::size_t window) {
  double m = 0.0;
  const auto& t = r.trajectory;
  for (std::size_t a = 0; a < t.back().size(); ++a) {
    m = std::max(m, (t.back()[a] - t[t.size() - 1 - window][a]).norm());
  }
  return m;
}

using Case = std::tuple<std::string, Planner>;

class ThesisScenario : public ::testing::TestWithParam<Case> {};

TEST_P(ThesisScenario, NoCollisionEveryRobotArrivesAndStaysPut) {
  const auto& [name, planner] = GetParam();
  const CrowdScenario s = make_crowd_scenario(name, 0, planner);
  CrowdRunOptions o;
  o.settle_steps = kSettleSteps;
  o.record = true;
  const CrowdRunResult r = run_crowd(s, o);
  EXPECT_TRUE(r.all_arrived);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.min_separation_m, 0.16);  // the thesis's criterion (uninflated radius)
  EXPECT_GT(r.min_separation_m, 0.32);  // and the bodies (2 x 0.16 m) never touch
  // Straight-line lower bound: the longest leg at V_max (0.065 m per step).
  double longest = 0.0;
  for (const auto& a : s.agents) longest = std::max(longest, (a.goal_m - a.start_m).norm());
  EXPECT_GE(r.steps, static_cast<int>(longest / 0.065) - 1);
  EXPECT_LT(r.steps, 600);
  // No oscillation: nothing moves more than 1 mm over the last 100 settle steps.
  EXPECT_LT(late_motion(r, 100), 1e-3);
  const double tol = s.agents[0].params.goal_tolerance_m;
  for (std::size_t a = 0; a < s.agents.size(); ++a) {
    const double miss = (r.trajectory.back()[a] - s.agents[a].goal_m).norm();
    if (name == "table-a17-1" && (a == 0 || a == 3)) continue;  // the shared goal, below
    EXPECT_LE(miss, tol) << "robot " << a;
  }
  if (name == "table-a17-1") {
    // r0 and r3 share the goal (-2, 2): one reaches it, the other stops next to it.
    const double m0 = (r.trajectory.back()[0] - s.agents[0].goal_m).norm();
    const double m3 = (r.trajectory.back()[3] - s.agents[3].goal_m).norm();
    EXPECT_LE(std::min(m0, m3), tol);
    const double gap = (r.trajectory.back()[0] - r.trajectory.back()[3]).norm();
    EXPECT_LE(gap, 2 * 0.21 + 2 * s.crowd.blocked_goal_margin_m);
    EXPECT_GT(std::max(m0, m3), 0.32);
  }
}

INSTANTIATE_TEST_SUITE_P(TablesA17AndA22, ThesisScenario,
                         ::testing::Combine(::testing::Values("table-a17-1", "table-a17-2",
                                                              "table-a17-3", "table-a22-1",
                                                              "table-a22-2", "table-a22-3"),
                                            ::testing::Values(Planner::kRvo, Planner::kOrca)),
                         [](const auto& info) {
                           std::string n =
                               std::get<0>(info.param) + "_" + to_string(std::get<1>(info.param));
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

class SmallCircle : public ::testing::TestWithParam<int> {};

TEST_P(SmallCircle, OrcaHasZeroCollisionsAndEveryoneArrives) {
  const int n = GetParam();
  const CrowdRunResult r = run_crowd(circle_scenario(n, Planner::kOrca));
  EXPECT_TRUE(r.all_arrived);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_separation_m, 3.0 - 1e-6);                       // two radii of 1.5 m
  EXPECT_GE(r.steps, static_cast<int>(1.6 * n / 1.0 / 0.25) - 7);  // 2 r at 1 m/s, less 1.5 m
  EXPECT_LE(r.steps, 4 * static_cast<int>(6.4 * n) + 400);
}

// 100 and 250 are the scale benchmark's first sizes (bench/motion), cheap enough for ctest.
INSTANTIATE_TEST_SUITE_P(Sizes, SmallCircle, ::testing::Values(8, 20, 50, 100, 250));

TEST(CrowdScenarios, CircleGeometryAndBadNames) {
  const CrowdScenario s = circle_scenario(100, Planner::kOrca);
  ASSERT_EQ(s.agents.size(), 100u);
  EXPECT_NEAR(s.agents[0].start_m.x(), 80.0, 1e-12);  // radius 0.8 N
  EXPECT_NEAR(s.agents[25].start_m.y(), 80.0, 1e-9);
  EXPECT_TRUE(s.agents[25].goal_m.isApprox(-s.agents[25].start_m));
  EXPECT_EQ(s.agents[0].params.max_neighbors, 10);
  EXPECT_EQ(s.agents[0].params.time_horizon_s, 10.0);
  EXPECT_THROW(make_crowd_scenario("table-a17-4", 0, Planner::kRvo), std::exception);
  EXPECT_THROW(circle_scenario(1, Planner::kRvo), std::exception);
}

}  // namespace
}  // namespace tcf::motion

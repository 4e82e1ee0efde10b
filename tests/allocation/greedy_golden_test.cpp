// GrdTA (Algorithm 1) against the thesis's printed tables. Each expected number is copied
// from the table named in the test; usages are checked to the digits the table prints.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coordinator/allocation/greedy.hpp"
#include "tests/allocation/thesis_scenarios.hpp"

namespace tcf::alloc {
namespace {

constexpr ConstraintSwitches kUnconstrained{false, false, false};
constexpr ConstraintSwitches kPrerequisitesOnly{true, false, false};
constexpr ConstraintSwitches kSuitabilityOnly{false, true, false};
constexpr ConstraintSwitches kAll{true, true, true};

Solution run_greedy(const Scenario& scenario, ConstraintSwitches constraints,
                    Objective objective = Objective::kMinMax) {
  const AllocationProblem problem(scenario, {objective, constraints, {}});
  return greedy_allocate(problem);
}

// |value - printed| below one unit of the last printed digit. The thesis's tables neither
// round nor truncate consistently (F = 241.3964 is printed 241.39, C = 146.5640 is printed
// 146.57; E = 0.8859 is printed 0.88), so half a unit would reject its own numbers. Every
// task sequence, which is what GrdTA decides, is compared exactly.
void expect_printed(double value, double printed, int digits, const char* what) {
  EXPECT_LT(std::abs(value - printed), std::pow(10.0, -digits))
      << what << ": computed " << value << ", thesis prints " << printed;
}

struct Row {
  std::vector<int> sequence;
  double usage;
  int digits = 2;
};

void expect_rows(const Solution& solution, const std::vector<Row>& rows) {
  ASSERT_EQ(solution.sequences.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(solution.sequences[i], rows[i].sequence) << "robot r" << i;
    expect_printed(solution.eval.usage[i], rows[i].usage, rows[i].digits, "usage");
  }
}

void expect_system(const Solution& solution, double total_cost, double objective, int digits) {
  expect_printed(solution.eval.total_cost, total_cost, digits, "total cost C");
  expect_printed(solution.eval.objective, objective, digits, "objective F");
}

TEST(allocation, greedy_reproduces_table_3_5_31t_6r) {
  const Solution s = run_greedy(test::scenario_31t_6r(), kUnconstrained);
  expect_rows(s, {{{6, 13, 12, 11, 20, 2, 1}, 21.93},
                  {{9, 19, 29}, 33.06},
                  {{5, 15, 23, 16}, 41.96},
                  {{26, 25, 27}, 28.27},
                  {{18, 7, 17, 3, 22, 4, 14, 0, 30}, 34.19},
                  {{10, 8, 21, 24, 28}, 40.03}});
  expect_system(s, 199.43, 241.39, 2);  // Table 3.7
  expect_printed(equality_index(s.eval.usage), 0.88, 2, "E (Table 3.21)");
}

TEST(allocation, greedy_reproduces_table_3_5_16t_3r) {
  const Solution s = run_greedy(test::scenario_16t_3r(), kUnconstrained);
  expect_rows(
      s, {{{6, 7, 8, 3, 2}, 83.94}, {{13, 12, 14, 15, 5, 1, 0}, 105.30}, {{9, 10, 11, 4}, 70.17}});
  expect_system(s, 259.41, 364.71, 2);  // Table 3.7
  expect_printed(s.eval.max_usage, 105.30, 2, "max usage (Table 3.21)");
  expect_printed(equality_index(s.eval.usage), 0.91, 2, "E (Table 3.21)");
}

TEST(allocation, greedy_reproduces_table_3_5_24t_5r) {
  const Solution s = run_greedy(test::scenario_24t_5r(), kUnconstrained);
  expect_rows(s, {{{5, 4, 20, 1}, 33.452, 3},
                  {{13, 3, 2, 12}, 24.27},
                  {{16, 6, 18, 10, 23, 19, 9}, 35.541, 3},
                  {{22, 7, 11, 17}, 30.49},
                  {{0, 14, 15, 8, 21}, 28.41}});
  // Table 3.7 prints C = 152.163 and F = 187.704: the sums of the rounded usages above.
  // The unrounded sums are 152.1615 and 187.7029, which Table 3.21 prints as 152.16, 187.7.
  expect_system(s, 152.16, 187.70, 2);
  expect_printed(equality_index(s.eval.usage), 0.93, 2, "E (Table 3.21)");
}

TEST(allocation, greedy_reproduces_table_3_8_prerequisites_only) {
  expect_rows(run_greedy(test::scenario_31t_6r(), kPrerequisitesOnly),
              {{{6, 20, 27, 1}, 36.12},
               {{19, 15, 30}, 37.55},
               {{28, 18, 9, 3, 22, 14}, 34.70},
               {{26, 25, 17, 7, 10, 8, 16}, 47.87},
               {{4, 23, 12, 13, 11, 2, 0}, 34.38},
               {{21, 24, 29, 5}, 38.62}});
  expect_system(run_greedy(test::scenario_31t_6r(), kPrerequisitesOnly), 229.25, 277.12, 2);
  const Solution s16 = run_greedy(test::scenario_16t_3r(), kPrerequisitesOnly);
  expect_rows(
      s16, {{{13, 12, 14, 11, 10, 4, 2}, 98.18}, {{5, 15, 6, 0}, 85.73}, {{7, 8, 3, 9, 1}, 89.78}});
  expect_system(s16, 273.68, 371.87, 2);  // Table 3.10
  const Solution s24 = run_greedy(test::scenario_24t_5r(), kPrerequisitesOnly);
  expect_rows(s24, {{{16, 6, 23, 18}, 28.91},
                    {{3, 2, 12, 1, 21, 8}, 44.10},
                    {{10, 11, 22, 5, 20}, 39.68},
                    {{4, 17, 7, 13}, 38.94},
                    {{19, 14, 15, 9, 0}, 35.02}});
  expect_system(s24, 186.66, 230.76, 2);  // Table 3.10
}

TEST(allocation, greedy_reproduces_table_3_13_suitability_only) {
  const Solution s16 = run_greedy(test::scenario_16t_3r(), kSuitabilityOnly);
  expect_rows(
      s16,
      {{{6, 7, 8, 9, 10, 4, 3}, 111.19}, {{0, 1, 2}, 99.16}, {{13, 12, 14, 15, 5, 11}, 48.68}});
  expect_system(s16, 259.03, 370.22, 2);  // Table 3.15
  const Solution s24 = run_greedy(test::scenario_24t_5r(), kSuitabilityOnly);
  expect_rows(s24, {{{5, 4, 17, 2, 12}, 49.09},
                    {{13, 3, 20, 7}, 29.97},
                    {{19, 23, 10, 18, 11}, 27.42},
                    {{22, 16, 6, 14, 1}, 45.08},
                    {{0, 21, 8, 15, 9}, 32.26}});
  expect_system(s24, 183.83, 232.91, 2);  // Table 3.15
}

TEST(allocation, greedy_reproduces_table_3_21_mincost) {
  const Solution s31 = run_greedy(test::scenario_31t_6r(), kUnconstrained, Objective::kMinCost);
  expect_printed(s31.eval.total_cost, 160.40, 2, "C");
  expect_printed(s31.eval.max_usage, 74.42, 2, "max u");
  expect_printed(s31.eval.total_cost + s31.eval.max_usage, 234.82, 2, "C + max u");
  expect_printed(equality_index(s31.eval.usage), 0.42, 2, "E");
  EXPECT_DOUBLE_EQ(s31.eval.objective, s31.eval.total_cost);  // eq. 3.26
  const Solution s16 = run_greedy(test::scenario_16t_3r(), kUnconstrained, Objective::kMinCost);
  expect_printed(s16.eval.total_cost, 239.04, 2, "C");
  expect_printed(s16.eval.max_usage, 239.04, 2, "max u");
  expect_printed(equality_index(s16.eval.usage), 0.33, 2, "E");
  const Solution s24 = run_greedy(test::scenario_24t_5r(), kUnconstrained, Objective::kMinCost);
  expect_printed(s24.eval.total_cost, 146.57, 2, "C");
  expect_printed(s24.eval.max_usage, 36.28, 2, "max u");
  expect_printed(s24.eval.total_cost + s24.eval.max_usage, 182.85, 2, "C + max u");
  expect_printed(equality_index(s24.eval.usage), 0.83, 2, "E");
}

TEST(allocation, greedy_reproduces_table_6_8_6t_2r) {
  // Section 6.2.2: 6T-2R was run without suitability or prerequisites.
  const Solution s = run_greedy(test::scenario_6t_2r(), kUnconstrained);
  expect_rows(s, {{{2, 0, 5}, 8.23}, {{4, 1, 3}, 9.81}});
  expect_system(s, 18.04, 27.85, 2);  // Table 6.10
}

TEST(allocation, greedy_reproduces_table_6_9_11t_2r_with_its_misprints) {
  // Table 6.9 misprints this allocation: it lists r0's sequence as 0, 4, 6, 7, 9 (task 2,
  // a patrol of cost 2.8 and a prerequisite of 4 and 5, is dropped; without it r0 could
  // not do 4) and r1's usage 9.28 as 9.82. Table 6.11's C = 19.08 and F = 28.90 carry the
  // misprint (9.26 + 9.82, + 9.82); the correct values are C = 18.54, F = 27.82.
  const Solution s = run_greedy(test::scenario_11t_2r(), kAll);
  expect_rows(s, {{{0, 2, 4, 6, 7, 9}, 9.26}, {{1, 3, 5, 8, 10}, 9.28}});
  expect_system(s, 18.54, 27.82, 2);
}

// Table 3.13's 31T-6R row and the capacity Tables 3.16-3.19 cannot be reproduced from the
// task types of Table A.3. With those types and Table A.9 at s_min = 0.65, beta may take
// only D/E, epsilon D/F, tau E/F, yet Table 3.13 gives r0 (beta) tasks 9 and 15 (type F,
// s = 0.5) and r1 (epsilon) task 12 (type E, s = 0.5), and Tables 3.17/6.6 give r0 (beta)
// tasks 11 and 13 (type F), while Section 6.2.1 states beta robots got no F task. The thesis
// run used other task types. The values below are our GrdTA on the tables as printed,
// pinned so that any change in behaviour is noticed.
TEST(allocation, greedy_pins_31t_6r_suitability_only) {
  const Solution s = run_greedy(test::scenario_31t_6r(), kSuitabilityOnly);
  expect_rows(s, {{{22, 14, 30, 29}, 55.356, 3},
                  {{6, 13, 11, 2, 0, 16}, 43.806, 3},
                  {{10, 8, 21, 24}, 18.188, 3},
                  {{26, 12, 20, 1, 27}, 37.606, 3},
                  {{17, 9, 19, 4, 25, 28}, 54.785, 3},
                  {{18, 7, 3, 5, 15, 23}, 19.841, 3}});
  expect_system(s, 229.582, 284.938, 3);
}

TEST(allocation, greedy_pins_31t_6r_capacity_variants_table_3_16) {
  struct Variant {
    double capacity[6];
    int allocated;
    double total_cost;
    double objective;
  };
  const Variant variants[] = {
      {{50, 50, 50, 50, 50, 50}, 27, 204.975, 248.776},  // 31T-6R50 (thesis: 23/31)
      {{44, 44, 44, 26, 26, 26}, 18, 144.211, 174.068},  // 31T-3R44-3R26 (thesis: 19/31)
      {{25, 65, 25, 25, 65, 25}, 22, 176.269, 223.693},  // 31T-2R65-4R25 (thesis: 21/31)
  };
  for (const Variant& v : variants) {
    const Solution s = run_greedy(test::scenario_31t_6r_capacities(v.capacity), kAll);
    EXPECT_EQ(s.eval.allocated, v.allocated);
    expect_system(s, v.total_cost, v.objective, 3);
    for (int i = 0; i < 6; ++i) EXPECT_LE(s.eval.usage[i], v.capacity[i]);  // eq. 3.14
  }
}

}  // namespace
}  // namespace tcf::alloc

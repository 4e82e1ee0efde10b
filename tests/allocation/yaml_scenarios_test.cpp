// The scenario files in configs/scenarios against the Appendix A tables built in memory:
// GrdTA must give the same allocation for both under every constraint combination, which
// checks both transcriptions of Tables A.3-A.14 and Table 3.16.
#include <gtest/gtest.h>

#include <string>

#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "tests/allocation/thesis_scenarios.hpp"

namespace tcf::alloc {
namespace {

void expect_same_greedy(const std::string& file, const Scenario& expected) {
  const Scenario loaded = load_scenario(std::string(TCF_SOURCE_DIR) + "/configs/scenarios/" + file);
  ASSERT_EQ(loaded.tasks.size(), expected.tasks.size()) << file;
  ASSERT_EQ(loaded.robots.size(), expected.robots.size()) << file;
  for (int v = 0; v < 8; ++v) {
    ProblemOptions options;
    options.constraints = {(v & 1) != 0, (v & 2) != 0, (v & 4) != 0};
    const Solution a = greedy_allocate(AllocationProblem(loaded, options));
    const Solution b = greedy_allocate(AllocationProblem(expected, options));
    EXPECT_EQ(a.sequences, b.sequences) << file << " constraints " << v;
    EXPECT_NEAR(a.eval.objective, b.eval.objective, 1e-9) << file << " constraints " << v;
  }
}

TEST(allocation, scenario_files_match_appendix_a) {
  expect_same_greedy("31T-6R.yaml", test::scenario_31t_6r());
  expect_same_greedy("16T-3R.yaml", test::scenario_16t_3r());
  expect_same_greedy("24T-5R.yaml", test::scenario_24t_5r());
  expect_same_greedy("6T-2R.yaml", test::scenario_6t_2r());
  expect_same_greedy("11T-2R.yaml", test::scenario_11t_2r());
}

TEST(allocation, capacity_scenario_files_match_table_3_16) {
  const double r50[6] = {50, 50, 50, 50, 50, 50};
  const double r44[6] = {44, 44, 44, 26, 26, 26};
  const double r65[6] = {25, 65, 25, 25, 65, 25};
  expect_same_greedy("31T-6R50.yaml", test::scenario_31t_6r_capacities(r50));
  expect_same_greedy("31T-3R44-3R26.yaml", test::scenario_31t_6r_capacities(r44));
  expect_same_greedy("31T-2R65-4R25.yaml", test::scenario_31t_6r_capacities(r65));
}

}  // namespace
}  // namespace tcf::alloc

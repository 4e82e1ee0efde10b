// The synthetic scenario generator: valid, seeded, and shaped as asked.
#include "coordinator/allocation/generator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/error.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/problem.hpp"

namespace tcf::alloc {
namespace {

GeneratorParams mixed(int tasks, int robots) {
  GeneratorParams g;
  g.tasks = tasks;
  g.robots = robots;
  g.area_m = 500.0;
  g.chained_share = 0.2;
  g.max_chain_length = 4;
  g.capacity_factor = 1.5;
  return g;
}

TEST(Generator, SameSeedSameScenario) {
  Rng a(3), b(3), c(4);
  const std::string one = to_yaml(generate_scenario(mixed(200, 10), a));
  EXPECT_EQ(one, to_yaml(generate_scenario(mixed(200, 10), b)));
  EXPECT_NE(one, to_yaml(generate_scenario(mixed(200, 10), c)));
}

// Written as YAML and read back, the scenario passes the loader's validation (types, ids,
// prerequisites naming known tasks, no cycles) and keeps its shape.
TEST(Generator, ScenariosAreValidAndShapedAsAsked) {
  Rng rng(5);
  const Scenario s = generate_scenario(mixed(300, 12), rng);
  const Scenario back = parse_scenario(to_yaml(s), default_config_dir() / "generated.yaml");
  EXPECT_EQ(back.tasks.size(), 300u);
  EXPECT_EQ(back.robots.size(), 12u);
  int chained = 0, aerial = 0;
  for (const Task& t : back.tasks) chained += t.prerequisites.empty() ? 0 : 1;
  for (const Robot& r : back.robots) aerial += is_aerial(r.type) ? 1 : 0;
  EXPECT_EQ(aerial, 6);  // ground_share 0.5
  // 20 % of the tasks are in chains; all but each chain's head have a prerequisite.
  EXPECT_GT(chained, 30);
  EXPECT_LT(chained, 60);
  for (const Robot& r : back.robots) EXPECT_TRUE(std::isfinite(r.capacity));
  // Every task can be taken by some robot of the fleet (Table A.9, s_min).
  const AllocationProblem problem(back, ProblemOptions{});
  for (int j = 0; j < problem.task_count(); ++j) EXPECT_FALSE(problem.allowed_robots(j).empty());
}

TEST(Generator, LargestSizeAndBadParameters) {
  Rng rng(1);
  const Scenario s = generate_scenario(mixed(2000, 100), rng);
  EXPECT_EQ(s.tasks.size(), 2000u);
  GeneratorParams bad = mixed(10, 2);
  bad.robots = 0;
  EXPECT_THROW(generate_scenario(bad, rng), InputError);
  bad = mixed(10, 2);
  bad.chained_share = 1.5;
  EXPECT_THROW(generate_scenario(bad, rng), InputError);
}

}  // namespace
}  // namespace tcf::alloc

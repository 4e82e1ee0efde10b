// The synthetic scenario generator: valid, seeded, and shaped as asked.
#include "coordinator/allocation/generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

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

TEST(Generator, BadParameters) {
  Rng rng(1);
  GeneratorParams bad = mixed(10, 2);
  bad.robots = 0;
  EXPECT_THROW(generate_scenario(bad, rng), InputError);
  bad.robots = 10001;
  EXPECT_THROW(generate_scenario(bad, rng), InputError);
  bad = mixed(50001, 2);
  EXPECT_THROW(generate_scenario(bad, rng), InputError);
  bad = mixed(10, 2);
  bad.chained_share = 1.5;
  EXPECT_THROW(generate_scenario(bad, rng), InputError);
  bad = mixed(10, 2);
  bad.start_spacing = -1.0;
  EXPECT_THROW(generate_scenario(bad, rng), InputError);
  // 100 robots two diameters apart do not fit on 10 m x 10 m: a clear error, not a hang.
  bad = mixed(10, 100);
  bad.area_m = 10.0;
  try {
    generate_scenario(bad, rng);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("area_m: a 10 m square is too small"), std::string::npos)
        << e.what();
  }
}

// The auto area: 100 m for the small fleets (unchanged), then growing with the fleet.
TEST(Generator, AutoAreaGrowsWithTheFleet) {
  EXPECT_EQ(auto_area_m(1000, 50), 100.0);
  EXPECT_EQ(auto_area_m(400, 100), 100.0);
  EXPECT_NEAR(auto_area_m(4000, 1000), 316.23, 0.01);
  EXPECT_EQ(auto_area_m(50000, 10000), 1000.0);
  EXPECT_NEAR(auto_area_m(50000, 10), 447.21, 0.01);
}

// Every pair of starts at least start_spacing (r_i + r_j) apart (radius_m, Table A.2), every
// start inside the square; brute force over all pairs.
void expect_spaced(const Scenario& s, double side, double spacing) {
  double worst = std::numeric_limits<double>::infinity();  // least distance / required one
  std::size_t worst_a = 0, worst_b = 0;
  for (std::size_t a = 0; a < s.robots.size(); ++a) {
    const Robot& r = s.robots[a];
    ASSERT_TRUE(r.start.x() >= 0.0 && r.start.x() <= side && r.start.y() >= 0.0 &&
                r.start.y() <= side)
        << "robot " << a;
    for (std::size_t b = a + 1; b < s.robots.size(); ++b) {
      const Robot& q = s.robots[b];
      const double least = spacing * (s.params(r.type).radius_m + s.params(q.type).radius_m);
      const double ratio = (r.start - q.start).head<2>().norm() / least;
      if (ratio < worst) worst = ratio, worst_a = a, worst_b = b;
    }
  }
  EXPECT_GE(worst, 1.0) << "robots " << worst_a << " and " << worst_b;
}

// The largest fleet: 10 000 robots and 50 000 tasks, counts, kinds, spacing, sparse
// prerequisites; the default spacing keeps two UAVs (radius_m 0.7) >= 2.8 m apart.
TEST(Generator, LargestFleetIsSpacedAndSparse) {
  GeneratorParams g;
  g.tasks = 50000;
  g.robots = 10000;
  Rng rng(11);
  const Scenario s = generate_scenario(g, rng);
  ASSERT_EQ(s.tasks.size(), 50000u);
  ASSERT_EQ(s.robots.size(), 10000u);
  expect_spaced(s, 1000.0, 2.0);
  int aerial = 0, chained = 0, aerial_tasks = 0;
  for (const Robot& r : s.robots) aerial += is_aerial(r.type) ? 1 : 0;
  for (const Task& t : s.tasks) {
    chained += t.prerequisites.empty() ? 0 : 1;
    aerial_tasks += t.location.z() > 0.0 ? 1 : 0;
    ASSERT_LE(t.prerequisites.size(), 1u);
  }
  EXPECT_EQ(aerial, 5000);
  // chained_share 0.1: 5000 tasks in chains, all but each chain's head (2-4 long) wait.
  EXPECT_GT(chained, 2500);
  EXPECT_LT(chained, 3900);
  EXPECT_GT(aerial_tasks, 10000);  // A2, B, C fly: 3 of the 7 types
  EXPECT_LT(aerial_tasks, 40000);
}

// A medium fleet through YAML and the scenario reader (validation, ids, prerequisites),
// spaced, deterministic by seed; the spacing rule only redraws starts that would overlap.
TEST(Generator, MediumFleetReadsBackSpaced) {
  GeneratorParams g;
  g.tasks = 4000;
  g.robots = 1000;
  Rng a(7), b(7);
  const std::string text = to_yaml(generate_scenario(g, a));
  EXPECT_EQ(text, to_yaml(generate_scenario(g, b)));
  const Scenario back = parse_scenario(text, default_config_dir() / "generated.yaml");
  EXPECT_EQ(back.tasks.size(), 4000u);
  EXPECT_EQ(back.robots.size(), 1000u);
  expect_spaced(back, auto_area_m(4000, 1000), 2.0);
  g.start_spacing = 0.0;  // free draws: some of 1000 starts on 316 m overlap
  Rng c(7);
  const Scenario free = generate_scenario(g, c);
  int close = 0;
  for (std::size_t i = 0; i < free.robots.size(); ++i) {
    for (std::size_t k = i + 1; k < free.robots.size(); ++k) {
      close += (free.robots[i].start - free.robots[k].start).norm() < 1.2 ? 1 : 0;
    }
  }
  EXPECT_GT(close, 0);
}

}  // namespace
}  // namespace tcf::alloc

namespace tcf::alloc {
namespace {

// Spacing moves only the robots that would have overlapped an earlier one; every other start
// and every task is the same as with free draws (1000 tasks x 50 robots, seed 11: robots 30
// and 46 move).
TEST(Generator, SpacingMovesOnlyOverlappingRobots) {
  GeneratorParams g;
  g.tasks = 1000;
  g.robots = 50;
  Rng a(11), b(11);
  const Scenario spaced = generate_scenario(g, a);
  g.start_spacing = 0.0;
  const Scenario free = generate_scenario(g, b);
  ASSERT_EQ(spaced.tasks.size(), free.tasks.size());
  for (std::size_t j = 0; j < spaced.tasks.size(); ++j) {
    ASSERT_EQ(spaced.tasks[j].location, free.tasks[j].location) << "task " << j;
  }
  std::vector<int> moved;
  for (std::size_t i = 0; i < spaced.robots.size(); ++i) {
    if (spaced.robots[i].start == free.robots[i].start) continue;
    moved.push_back(static_cast<int>(i));
    bool overlapped = false;  // the free draw was too close to an earlier (kept) start
    for (std::size_t k = 0; k < i; ++k) {
      const double least = 2.0 * (spaced.params(spaced.robots[i].type).radius_m +
                                  spaced.params(spaced.robots[k].type).radius_m);
      overlapped |= (free.robots[i].start - spaced.robots[k].start).norm() < least;
    }
    EXPECT_TRUE(overlapped) << "robot " << i;
  }
  EXPECT_EQ(moved, (std::vector<int>{30, 46}));
}

}  // namespace
}  // namespace tcf::alloc

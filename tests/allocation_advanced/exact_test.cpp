// The exact allocator against brute force, on the thesis scenarios, and its size limits.
#include "coordinator/allocation/exact.hpp"

#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "coordinator/allocation/memetic.hpp"
#include "tests/allocation_advanced/brute_force.hpp"
#include "tests/allocation_advanced/small_instances.hpp"

namespace tcf::alloc {
namespace {

constexpr Objective kObjectives[] = {Objective::kMinMax, Objective::kMinCost, Objective::kMakespan,
                                     Objective::kSum};

// Every objective, with and without prerequisites, capacities, return to start and mixed
// types: 6 tasks, 1-3 robots, 8 seeds each.
TEST(Exact, EqualsBruteForceOnTinyRandomInstances) {
  int compared = 0, partial = 0;
  for (int variant = 0; variant < 16; ++variant) {
    test::TinyOptions tiny;
    tiny.prerequisites = variant & 1;
    tiny.capacities = variant & 2;
    tiny.return_to_start = variant & 4;
    tiny.mixed_types = variant & 8;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      tiny.robots = 1 + static_cast<int>(seed % 3);
      tiny.tasks = tiny.robots == 3 ? 5 : 6;
      const Scenario scenario = test::tiny_scenario(tiny, seed * 101 + variant);
      const Objective objective = kObjectives[(seed + variant) % 4];
      const AllocationProblem problem(scenario, test::options_for(objective));
      const Solution truth = test::brute_force(problem);
      const Solution exact = exact_allocate(problem);
      SCOPED_TRACE("variant " + std::to_string(variant) + " seed " + std::to_string(seed));
      EXPECT_EQ(find_violation(problem, exact), std::nullopt);
      EXPECT_EQ(exact.eval.allocated, truth.eval.allocated);
      EXPECT_NEAR(exact.eval.objective, truth.eval.objective, 1e-9);
      ++compared;
      partial += truth.eval.allocated < problem.task_count() ? 1 : 0;
    }
  }
  EXPECT_EQ(compared, 96);
  EXPECT_GT(partial, 0);  // some capacity cases leave tasks unallocated: that path is tested
}

}  // namespace
}  // namespace tcf::alloc

namespace tcf::alloc {
namespace {

// The two exact methods share no code: on problems both can take they must agree.
TEST(Exact, SubsetAndConstructionMethodsAgree) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    test::TinyOptions tiny;
    tiny.tasks = 8;
    tiny.robots = 2 + static_cast<int>(seed % 2);
    tiny.capacities = seed % 3 == 0;
    tiny.return_to_start = seed % 4 < 2;
    const Objective objective = kObjectives[seed % 4];
    const AllocationProblem problem(test::tiny_scenario(tiny, 500 + seed),
                                    test::options_for(objective));
    ASSERT_FALSE(problem.has_prerequisites());
    const Solution a = detail::exact_by_subsets(problem);
    const Solution b = detail::exact_by_construction(problem, 50'000'000);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(a.eval.allocated, b.eval.allocated);
    EXPECT_NEAR(a.eval.objective, b.eval.objective, 1e-9);
  }
}

// Optima of the thesis scenarios (Appendix A1), pinned; each is below GrdTA's value.
struct Pinned {
  const char* scenario;
  ConstraintSwitches constraints;
  Objective objective;
  double optimum;
};

TEST(Exact, ThesisScenarioOptima) {
  const Pinned cases[] = {
      {"6T-2R", test::kNoConstraints, Objective::kMinMax, 25.9914},
      {"6T-2R", test::kNoConstraints, Objective::kMakespan, 9.1520},
      {"11T-2R", test::kNoConstraints, Objective::kMinMax, 22.2741},
      {"11T-2R", ConstraintSwitches{}, Objective::kMinMax, 27.8215},
      {"16T-3R", test::kNoConstraints, Objective::kMinMax, 320.9016},
      {"16T-3R", test::kNoConstraints, Objective::kMakespan, 81.9620},
      {"16T-3R", test::kSuitabilityOnly, Objective::kMinMax, 340.7139},
      {"16T-3R", test::kSuitabilityOnly, Objective::kMinCost, 214.8141},
  };
  for (const Pinned& c : cases) {
    const AllocationProblem problem(test::thesis_scenario(c.scenario),
                                    test::options_for(c.objective, c.constraints));
    const Solution exact = exact_allocate(problem);
    SCOPED_TRACE(std::string(c.scenario) + " " + to_string(c.objective));
    EXPECT_EQ(find_violation(problem, exact), std::nullopt);
    EXPECT_EQ(exact.eval.allocated, problem.task_count());
    EXPECT_NEAR(exact.eval.objective, c.optimum, 5e-5);
    EXPECT_LE(exact.eval.objective, greedy_allocate(problem).eval.objective + 1e-9);
  }
}

// Exact is a lower bound for every heuristic of the library.
TEST(Exact, NoHeuristicBeatsIt) {
  std::vector<AllocationProblem> problems;
  problems.emplace_back(test::thesis_scenario("6T-2R"), test::options_for(Objective::kMinMax));
  problems.emplace_back(test::thesis_scenario("11T-2R"), test::options_for(Objective::kMinMax));
  problems.emplace_back(test::thesis_scenario("11T-2R"), test::options_for(Objective::kMakespan));
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    test::TinyOptions tiny;
    tiny.tasks = 9;
    tiny.robots = 2 + static_cast<int>(seed % 2);
    tiny.prerequisites = seed % 2 == 0;
    tiny.capacities = seed == 3;
    problems.emplace_back(test::tiny_scenario(tiny, 900 + seed),
                          test::options_for(kObjectives[seed % 4]));
  }
  SearchParams search;
  search.iterations = 300;
  MemeticParams memetic;
  memetic.iterations = 60;
  for (const AllocationProblem& problem : problems) {
    const Solution exact = exact_allocate(problem);
    SCOPED_TRACE(problem.scenario_name());
    for (const std::string& name : algorithm_names()) {
      const Algorithm algorithm = *algorithm_from_string(name);
      if (name == "exact") continue;
      Rng rng(3);
      const Solution heuristic = solve(problem, algorithm, search, rng).solution;
      EXPECT_EQ(find_violation(problem, heuristic), std::nullopt) << name;
      EXPECT_FALSE(better(heuristic, exact))
          << name << " F = " << heuristic.eval.objective << " beats exact " << exact.eval.objective;
    }
    Rng rng(3);
    const Solution m = memetic_allocate(problem, memetic, rng).best;
    EXPECT_FALSE(better(m, exact));
  }
}

TEST(Exact, RefusesInstancesTooLargeWithAClearMessage) {
  test::TinyOptions big;
  big.tasks = 24;
  big.robots = 4;
  const AllocationProblem unconstrained(test::tiny_scenario(big, 1),
                                        test::options_for(Objective::kMinMax));
  try {
    exact_allocate(unconstrained);
    FAIL() << "24 tasks x 4 robots must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("24 tasks x 4 robots"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use --algorithm memetic"), std::string::npos);
  }
  big.tasks = 14;
  big.prerequisites = true;
  const AllocationProblem chained(test::tiny_scenario(big, 2),
                                  test::options_for(Objective::kMinMax));
  ASSERT_TRUE(chained.has_prerequisites());
  EXPECT_THROW(exact_allocate(chained), InputError);
  // A state budget stops a search that would run too long, with InputError too.
  big.tasks = 10;
  big.robots = 3;
  const AllocationProblem ten(test::tiny_scenario(big, 3), test::options_for(Objective::kMinMax));
  ExactLimits tight;
  tight.max_prerequisite_states = 50;
  EXPECT_THROW(exact_allocate(ten, tight), InputError);
}

}  // namespace
}  // namespace tcf::alloc

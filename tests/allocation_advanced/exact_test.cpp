// The exact allocator against brute force, on the thesis scenarios, and its size limits.
#include "coordinator/allocation/exact.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "common/core/error.hpp"
#include "coordinator/allocation/greedy.hpp"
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

TEST(Exact, ThesisScenariosTiming) {
  for (const char* name : {"6T-2R", "11T-2R", "16T-3R"}) {
    for (auto c : {test::kNoConstraints, test::kSuitabilityOnly, ConstraintSwitches{}}) {
      for (Objective o : kObjectives) {
        const AllocationProblem problem(test::thesis_scenario(name), test::options_for(o, c));
        if (problem.has_prerequisites() && problem.task_count() > 12) continue;
        const auto t0 = std::chrono::steady_clock::now();
        const Solution s = exact_allocate(problem);
        const double dt =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const Solution g = greedy_allocate(problem);
        printf("%s c=%d%d%d %s exact %.4f (alloc %d) greedy %.4f  %.3fs\n", name, c.prerequisites,
               c.suitability, c.capacity, to_string(o), s.eval.objective, s.eval.allocated,
               g.eval.objective, dt);
      }
    }
  }
}

}  // namespace
}  // namespace tcf::alloc

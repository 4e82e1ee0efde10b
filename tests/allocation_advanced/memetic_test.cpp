// The memetic allocator: optimal on the thesis's small scenarios, always admissible,
// deterministic per seed, honouring its iteration budget and reporting its progress.
#include "coordinator/allocation/memetic.hpp"

#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "coordinator/allocation/exact.hpp"
#include "coordinator/allocation/generator.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "tests/allocation_advanced/small_instances.hpp"

namespace tcf::alloc {
namespace {

// An iteration budget, not wall time, so the test does not depend on machine speed.
MemeticParams budget(long iterations) {
  MemeticParams p;
  p.iterations = iterations;
  return p;
}

// Thesis scenarios 6T-2R, 11T-2R, 16T-3R (Appendix A1), unconstrained and with suitability,
// for each objective: the memetic result equals the exact optimum.
TEST(Memetic, ReachesTheExactOptimumOnThesisScenarios) {
  for (const char* name : {"6T-2R", "11T-2R", "16T-3R"}) {
    for (const ConstraintSwitches c : {test::kNoConstraints, test::kSuitabilityOnly}) {
      for (Objective o : {Objective::kMinMax, Objective::kMinCost, Objective::kMakespan}) {
        const AllocationProblem problem(test::thesis_scenario(name), test::options_for(o, c));
        const Solution exact = exact_allocate(problem);
        Rng rng(11);
        const Solution found = memetic_allocate(problem, budget(400), rng).best;
        SCOPED_TRACE(std::string(name) + (c.suitability ? " suitability " : " unconstrained ") +
                     to_string(o));
        EXPECT_EQ(find_violation(problem, found), std::nullopt);
        EXPECT_EQ(found.eval.allocated, exact.eval.allocated);
        EXPECT_NEAR(found.eval.objective, exact.eval.objective, 1e-6);
      }
    }
  }
}

// With prerequisites (11T-2R, Table A.13) the optimum too.
TEST(Memetic, ReachesTheExactOptimumWithPrerequisites) {
  for (Objective o : {Objective::kMinMax, Objective::kMakespan}) {
    const AllocationProblem problem(test::thesis_scenario("11T-2R"), test::options_for(o));
    ASSERT_TRUE(problem.has_prerequisites());
    Rng rng(5);
    const Solution found = memetic_allocate(problem, budget(200), rng).best;
    EXPECT_EQ(find_violation(problem, found), std::nullopt);
    EXPECT_NEAR(found.eval.objective, exact_allocate(problem).eval.objective, 1e-6);
  }
}

// Seeded generator instances with every constraint kind: each reported best is admissible
// (capacity, suitability, prerequisites, deadlock-free), its numbers recompute, it is never
// worse than GrdTA, and the progress callback reports a strictly improving sequence ending
// at the result.
TEST(Memetic, EverySolutionIsAdmissibleAndDeadlockFree) {
  const Objective objectives[] = {Objective::kMinMax, Objective::kMinCost, Objective::kMakespan,
                                  Objective::kSum};
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    GeneratorParams g;
    g.tasks = 25 + 5 * static_cast<int>(seed);
    g.robots = 2 + static_cast<int>(seed % 4);
    g.area_m = 50.0;
    g.chained_share = seed % 2 ? 0.4 : 0.0;
    g.capacity_factor = seed % 3 == 0 ? 1.3 : 0.0;
    g.return_to_start = seed % 4 == 1;
    Rng grng(seed);
    const Scenario scenario = generate_scenario(g, grng);
    const AllocationProblem problem(scenario, test::options_for(objectives[seed % 4]));
    std::vector<Evaluation> reported;
    Rng rng(seed);
    const MemeticResult result =
        memetic_allocate(problem, budget(30), rng, [&](double, double f, int allocated) {
          Evaluation e;
          e.objective = f;
          e.allocated = allocated;
          reported.push_back(e);
        });
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Solution& best = result.best;
    EXPECT_EQ(find_violation(problem, best), std::nullopt);
    EXPECT_TRUE(deadlock_free(problem, best));
    EXPECT_TRUE(compute_timeline(problem, best).has_value());
    Solution recomputed = best;
    evaluate(problem, recomputed);
    EXPECT_NEAR(recomputed.eval.objective, best.eval.objective, 1e-9);
    EXPECT_EQ(recomputed.eval.allocated, best.eval.allocated);
    EXPECT_FALSE(better(greedy_allocate(problem), best));
    ASSERT_FALSE(reported.empty());
    for (std::size_t k = 1; k < reported.size(); ++k) {
      EXPECT_TRUE(better(reported[k], reported[k - 1]));
    }
    EXPECT_EQ(reported.back().allocated, best.eval.allocated);
    EXPECT_DOUBLE_EQ(reported.back().objective, best.eval.objective);
    EXPECT_EQ(result.iterations, 30);
  }
}

TEST(Memetic, SameSeedSameResult) {
  GeneratorParams g;
  g.tasks = 60;
  g.robots = 4;
  g.chained_share = 0.3;
  Rng grng(42);
  const AllocationProblem problem(generate_scenario(g, grng),
                                  test::options_for(Objective::kMakespan));
  Rng a(9), b(9), c(10);
  const MemeticResult first = memetic_allocate(problem, budget(80), a);
  const MemeticResult second = memetic_allocate(problem, budget(80), b);
  EXPECT_EQ(first.best.sequences, second.best.sequences);
  EXPECT_EQ(first.best.eval.objective, second.best.eval.objective);
  EXPECT_EQ(first.moves, second.moves);
  const MemeticResult other = memetic_allocate(problem, budget(80), c);
  EXPECT_EQ(find_violation(problem, other.best), std::nullopt);
}

TEST(Memetic, RejectsBadParameters) {
  const AllocationProblem problem(test::thesis_scenario("6T-2R"),
                                  test::options_for(Objective::kMinMax));
  MemeticParams p;
  p.population_size = 1;
  Rng rng(1);
  EXPECT_THROW(memetic_allocate(problem, p, rng), InputError);
}

}  // namespace
}  // namespace tcf::alloc

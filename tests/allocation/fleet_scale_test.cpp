// GrdTA at fleet scale (hundreds of robots): a generated 2500 tasks x 500 robots mission, large
// enough that the problem computes its distances on demand and GrdTA searches its task grids, gives
// exactly the allocation of the direct implementation (the values below were printed by
// `tcf allocate FILE --algorithm grdta --json` built from main before the grids, on the file
// `tcf generate --tasks 2500 --robots 500 --seed 11 [...]` writes), and that allocation is
// admissible: every constraint, deadlock-free, numbers that recompute.
#include <gtest/gtest.h>

#include <cmath>

#include "coordinator/allocation/generator.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {
namespace {

Scenario generated(double capacity_factor, double chained_share) {
  GeneratorParams params;
  params.tasks = 2500;
  params.robots = 500;
  params.capacity_factor = capacity_factor;
  params.chained_share = chained_share;
  Rng rng(11);
  return generate_scenario(params, rng);
}

struct Expected {
  Objective objective;
  double capacity_factor, chained_share;
  double objective_value, total_cost;
  int allocated;
};

TEST(FleetScale, GrdTAEqualsTheDirectImplementationAndIsAdmissible) {
  const Expected cases[] = {
      {Objective::kMinMax, 0.0, 0.1, 22529.795059458524, 22423.692796756186, 2500},
      {Objective::kSum, 0.0, 0.1, 19161.71274896667, 19161.71274896667, 2500},
      {Objective::kMinMax, 1.5, 0.3, 14503.012355130852, 14462.491436939044, 2027},
      {Objective::kSum, 1.5, 0.3, 14590.789641671321, 14590.789641671321, 2090},
  };
  for (const Expected& e : cases) {
    SCOPED_TRACE(std::string(to_string(e.objective)) + " capacity " +
                 std::to_string(e.capacity_factor));
    ProblemOptions options;
    options.objective = e.objective;
    const AllocationProblem problem(generated(e.capacity_factor, e.chained_share), options);
    // distances on demand equal the planar distance of eq. 3.9
    EXPECT_EQ(problem.task_distance(3, 2400), std::hypot(problem.task_x(2400) - problem.task_x(3),
                                                         problem.task_y(2400) - problem.task_y(3)));
    Solution s = greedy_allocate(problem);
    EXPECT_NEAR(s.eval.objective, e.objective_value, 1e-9 * e.objective_value);
    EXPECT_NEAR(s.eval.total_cost, e.total_cost, 1e-9 * e.total_cost);
    EXPECT_EQ(s.eval.allocated, e.allocated);
    EXPECT_EQ(find_violation(problem, s), std::nullopt);
    const Evaluation reported = s.eval;
    evaluate(problem, s);
    EXPECT_EQ(s.eval.objective, reported.objective);
    EXPECT_TRUE(compute_timeline(problem, s).has_value());  // deadlock-free
  }
}

}  // namespace
}  // namespace tcf::alloc

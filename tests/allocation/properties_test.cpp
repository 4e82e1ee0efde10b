// Properties of every allocator over seeded random scenarios: results are admissible and
// deadlock-free, the reported numbers recompute, the greedy-seeded metaheuristics are never
// worse than GrdTA, and the same seed gives the same result.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "coordinator/allocation/allocator.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "tests/allocation/random_scenarios.hpp"

namespace tcf::alloc {
namespace {

constexpr int kScenarios = 60;
// The thesis's algorithms (Section 3.2); exact and memetic are tested in allocation_advanced.
constexpr Algorithm kThesisAlgorithms[] = {Algorithm::kGrdTA, Algorithm::kHCTA, Algorithm::kGenTA,
                                           Algorithm::kGrdHCTA, Algorithm::kGrdGenTA};

AllocatorOptions options_for(Algorithm algorithm, std::uint64_t seed) {
  AllocatorOptions o;
  o.algorithm = algorithm;
  o.search.iterations = 150;
  // Vary the switches and objective across scenarios.
  o.problem.constraints.prerequisites = seed % 5 != 1;
  o.problem.constraints.suitability = seed % 7 != 2;
  o.problem.constraints.capacity = seed % 3 != 0;
  o.problem.objective = seed % 4 == 3 ? Objective::kMinCost : Objective::kMinMax;
  return o;
}

// The solution the result describes, rebuilt from its ids.
Solution rebuild(const AllocationProblem& problem, const AllocationResult& r) {
  Solution s;
  s.sequences.resize(problem.robot_count());
  for (const RobotPlan& plan : r.robots) {
    const int i = problem.robot_index(plan.robot_id);
    for (int id : plan.task_ids) s.sequences[i].push_back(problem.task_index(id));
  }
  evaluate(problem, s);
  return s;
}

void expect_recomputes(const Scenario& scenario, const AllocationProblem& problem,
                       const AllocationResult& r) {
  const Solution s = rebuild(problem, r);
  EXPECT_EQ(find_violation(problem, s), std::nullopt);
  double total = 0.0, max_usage = 0.0;
  for (size_t i = 0; i < r.robots.size(); ++i) {
    EXPECT_EQ(r.robots[i].usage, s.eval.usage[i]);
    total += r.robots[i].usage;
    max_usage = std::max(max_usage, r.robots[i].usage);
  }
  EXPECT_DOUBLE_EQ(r.total_cost, total);
  EXPECT_DOUBLE_EQ(r.max_usage, max_usage);
  EXPECT_DOUBLE_EQ(r.objective_value, objective_of(problem.objective(), total, max_usage));
  EXPECT_DOUBLE_EQ(r.equality_index, equality_index(s.eval.usage));
  EXPECT_EQ(r.allocated_tasks + static_cast<int>(r.unallocated.size()),
            static_cast<int>(scenario.tasks.size()));
  EXPECT_EQ(static_cast<int>(r.timeline.size()), r.allocated_tasks);
  // Timeline: arrive after the previous task at V_max, start after arrival and after every
  // prerequisite's finish, finish after c_j / V_max.
  std::map<int, TaskTime> when;
  for (const TaskTime& t : r.timeline) when[t.task_id] = t;
  double makespan = 0.0;
  for (const RobotPlan& plan : r.robots) {
    const int i = problem.robot_index(plan.robot_id);
    const double v = problem.max_speed_mps(i);
    double free_s = 0.0;
    int from = -1;
    for (int id : plan.task_ids) {
      const int j = problem.task_index(id);
      const TaskTime& t = when.at(id);
      EXPECT_EQ(t.robot_id, plan.robot_id);
      EXPECT_NEAR(t.arrive_s, free_s + problem.leg_distance(i, from, j) / v, 1e-9);
      double ready = t.arrive_s;
      for (int p : problem.prerequisites(j))
        ready = std::max(ready, when.at(problem.task_id(p)).finish_s);
      EXPECT_NEAR(t.start_s, ready, 1e-9);
      EXPECT_NEAR(t.finish_s, t.start_s + problem.task_cost(j) / v, 1e-9);
      free_s = t.finish_s;
      from = j;
    }
    if (problem.return_to_start() && from >= 0) free_s += problem.start_distance(i, from) / v;
    EXPECT_NEAR(plan.finish_s, free_s, 1e-9);
    makespan = std::max(makespan, free_s);
  }
  EXPECT_NEAR(r.makespan_s, makespan, 1e-9);
}

TEST(allocation, every_algorithm_gives_admissible_results_whose_numbers_recompute) {
  for (std::uint64_t seed = 1; seed <= kScenarios; ++seed) {
    const Scenario scenario = test::random_scenario(seed);
    for (Algorithm algorithm : kThesisAlgorithms) {
      SCOPED_TRACE(scenario.name + " " + to_string(algorithm));
      const AllocatorOptions o = options_for(algorithm, seed);
      Rng rng(seed);
      const AllocationResult r = allocate(scenario, o, rng);
      expect_recomputes(scenario, AllocationProblem(scenario, o.problem), r);
    }
  }
}

TEST(allocation, greedy_seeded_metaheuristics_are_never_worse_than_greedy) {
  for (std::uint64_t seed = 1; seed <= kScenarios; ++seed) {
    const Scenario scenario = test::random_scenario(seed);
    const AllocatorOptions o = options_for(Algorithm::kGrdTA, seed);
    const AllocationProblem problem(scenario, o.problem);
    const Solution greedy = greedy_allocate(problem);
    for (Algorithm a : {Algorithm::kGrdHCTA, Algorithm::kGrdGenTA}) {
      Rng rng(seed);
      const SolveOutcome refined = solve(problem, a, o.search, rng);
      EXPECT_FALSE(better(greedy, refined.solution)) << scenario.name << " " << to_string(a);
    }
  }
}

TEST(allocation, same_seed_same_result) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scenario scenario = test::random_scenario(seed);
    for (Algorithm a : {Algorithm::kHCTA, Algorithm::kGenTA, Algorithm::kGrdGenTA}) {
      const AllocatorOptions o = options_for(a, seed);
      Rng first(seed), second(seed);
      const AllocationResult x = allocate(scenario, o, first);
      const AllocationResult y = allocate(scenario, o, second);
      ASSERT_EQ(x.robots.size(), y.robots.size());
      for (size_t i = 0; i < x.robots.size(); ++i) {
        EXPECT_EQ(x.robots[i].task_ids, y.robots[i].task_ids) << scenario.name;
      }
      EXPECT_EQ(x.objective_value, y.objective_value);
    }
  }
}

TEST(allocation, genetic_allocates_more_tasks_than_greedy_under_tight_capacity) {
  // Section 3.1.3: more allocated tasks beats a lower F. With tight capacities GrdTA strands
  // tasks; GrdGenTA keeps GrdTA's count or raises it (31T-6R50: 27 -> 31 here).
  const double capacity[6] = {50, 50, 50, 50, 50, 50};
  const Scenario scenario = test::scenario_31t_6r_capacities(capacity);
  AllocatorOptions o;
  o.algorithm = Algorithm::kGrdGenTA;
  o.search.iterations = 1000;
  Rng rng(7);
  const AllocationResult r = allocate(scenario, o, rng);
  EXPECT_EQ(r.allocated_tasks, 31);
  for (const RobotPlan& plan : r.robots) EXPECT_LE(plan.usage, 50.0);
}

}  // namespace
}  // namespace tcf::alloc

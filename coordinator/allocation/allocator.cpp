#include "coordinator/allocation/allocator.hpp"

#include <algorithm>
#include <chrono>

#include "common/core/error.hpp"
#include "coordinator/allocation/exact.hpp"
#include "coordinator/allocation/genetic.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "coordinator/allocation/hill_climbing.hpp"
#include "coordinator/allocation/memetic.hpp"
#include "coordinator/allocation/progress.hpp"
#include "coordinator/allocation/refine.hpp"

namespace tcf::alloc {
namespace {
constexpr Algorithm kAlgorithms[] = {Algorithm::kGrdTA,   Algorithm::kHCTA,     Algorithm::kGenTA,
                                     Algorithm::kGrdHCTA, Algorithm::kGrdGenTA, Algorithm::kExact,
                                     Algorithm::kMemetic};
}  // namespace

const char* to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kGrdTA:
      return "grdta";
    case Algorithm::kHCTA:
      return "hcta";
    case Algorithm::kGenTA:
      return "genta";
    case Algorithm::kGrdHCTA:
      return "grdhcta";
    case Algorithm::kGrdGenTA:
      return "grdgenta";
    case Algorithm::kExact:
      return "exact";
    case Algorithm::kMemetic:
      return "memetic";
  }
  return "?";
}

std::optional<Algorithm> algorithm_from_string(const std::string& name) {
  for (Algorithm a : kAlgorithms) {
    if (name == to_string(a)) return a;
  }
  return std::nullopt;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (Algorithm a : kAlgorithms) names.emplace_back(to_string(a));
  return names;
}

SolveOutcome solve(const AllocationProblem& problem, Algorithm algorithm,
                   const SearchParams& params, Rng& rng, const ProgressCallback& progress) {
  if (const auto error = validate(params)) throw InputError(*error);
  ProgressReporter reporter(progress);
  SearchResult r;
  switch (algorithm) {
    case Algorithm::kGrdTA:
      r = {greedy_allocate(problem), 1};
      reporter.offer(r.best.eval);  // one line: the only solution
      break;
    case Algorithm::kHCTA:
      r = hill_climb(problem, params, rng, &reporter);
      break;
    case Algorithm::kGenTA:
      r = genetic(problem, params, rng, &reporter);
      break;
    case Algorithm::kGrdHCTA:
      r = greedy_hill_climb(problem, params, rng, &reporter);
      break;
    case Algorithm::kGrdGenTA:
      r = greedy_genetic(problem, params, rng, &reporter);
      break;
    case Algorithm::kExact:
      r = {exact_allocate(problem), 1};
      reporter.offer(r.best.eval);  // one line: the optimum
      break;
    case Algorithm::kMemetic: {
      MemeticParams memetic;
      memetic.iterations = params.iterations;
      memetic.time_limit_s = params.time_limit_s;
      MemeticResult m = memetic_allocate(problem, memetic, rng, progress);
      r = {std::move(m.best), m.iterations};
      break;
    }
  }
  return {std::move(r.best), r.iterations};
}

AllocationResult describe(const AllocationProblem& problem, const Solution& solution,
                          Algorithm algorithm) {
  AllocationResult result;
  result.scenario = problem.scenario_name();
  result.algorithm = algorithm;
  result.objective = problem.objective();
  result.objective_value = solution.eval.objective;
  result.total_cost = solution.eval.total_cost;
  result.max_usage = solution.eval.max_usage;
  result.equality_index = equality_index(solution.eval.usage);
  result.allocated_tasks = solution.eval.allocated;
  for (int j : unallocated_tasks(problem, solution)) {
    result.unallocated.push_back(problem.task_id(j));
  }
  const std::optional<Timeline> timeline = compute_timeline(problem, solution);
  for (int i = 0; i < problem.robot_count(); ++i) {
    RobotPlan plan;
    plan.robot_id = problem.robot_id(i);
    for (int j : solution.sequences[i]) plan.task_ids.push_back(problem.task_id(j));
    plan.usage = solution.eval.usage[i];
    if (timeline) plan.finish_s = timeline->robot_finish_s[i];
    result.robots.push_back(std::move(plan));
  }
  if (timeline) {
    result.makespan_s = timeline->makespan_s;
    for (int j = 0; j < problem.task_count(); ++j) {
      const TaskTiming& t = timeline->tasks[j];
      if (t.robot < 0) continue;
      result.timeline.push_back(
          {problem.task_id(j), problem.robot_id(t.robot), t.arrive_s, t.start_s, t.finish_s});
    }
    std::stable_sort(result.timeline.begin(), result.timeline.end(),
                     [](const TaskTime& a, const TaskTime& b) { return a.start_s < b.start_s; });
  }
  return result;
}

AllocationResult allocate(const Scenario& scenario, const AllocatorOptions& options, Rng& rng) {
  const auto started = std::chrono::steady_clock::now();
  const AllocationProblem problem(scenario, options.problem);
  SolveOutcome outcome = solve(problem, options.algorithm, options.search, rng, options.progress);
  const auto stopped = std::chrono::steady_clock::now();
  AllocationResult result = describe(problem, outcome.solution, options.algorithm);
  result.iterations = outcome.iterations;
  result.runtime_s = std::chrono::duration<double>(stopped - started).count();
  return result;
}

}  // namespace tcf::alloc

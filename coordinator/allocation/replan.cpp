// replan(): the remainder (replan_remainder.hpp), two constructions, each improved by the
// memetic local search, the better kept, its makespan polished, described by scenario ids.
#include "coordinator/allocation/replan.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <unordered_map>

#include "common/core/clock.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "coordinator/allocation/memetic_insert.hpp"
#include "coordinator/allocation/memetic_local_search.hpp"
#include "coordinator/allocation/memetic_routes.hpp"
#include "coordinator/allocation/replan_polish.hpp"
#include "coordinator/allocation/replan_remainder.hpp"

namespace tcf::alloc {
namespace {

using memetic::Inserter;
using memetic::Routes;

// Inserts every unallocated task it can (cheapest feasible insertion, eq. 3.14-3.16 and the
// deadlock-free rule), prerequisites first, then drops any task whose prerequisite stayed
// unallocated (a tail task waiting on an orphan nobody could take).
void insert_orphans(const AllocationProblem& problem, Routes& routes) {
  std::vector<int> all(problem.task_count());
  std::iota(all.begin(), all.end(), 0);
  const std::vector<int> order = memetic::topological_order(problem, all);
  Inserter(problem).insert_all(routes, order);
  for (int j : order) {
    if (routes.route_of(j) < 0) continue;
    for (int p : problem.prerequisites(j)) {
      if (routes.route_of(p) < 0) {
        routes.remove(j);
        break;
      }
    }
  }
}

// (a) The current plan's surviving tails on their live robots, in their order, without the
// entries no longer in the problem or no longer admissible (not allowed, after a dependant,
// beyond the capacity left); then the orphans by cheapest feasible insertion.
Solution warm_start(const AllocationProblem& problem,
                    const std::map<int, std::vector<int>>& current, Routes& routes) {
  const int n = problem.task_count(), m = problem.robot_count();
  std::unordered_map<int, int> index_of;
  for (int j = 0; j < n; ++j) index_of[problem.task_id(j)] = j;
  std::vector<std::vector<int>> tails(m);
  std::vector<char> placed(n, 0);
  for (int r = 0; r < m; ++r) {
    const auto it = current.find(problem.robot_id(r));
    if (it == current.end()) continue;
    std::vector<int>& tail = tails[r];
    for (int id : it->second) {
      const auto found = index_of.find(id);
      if (found == index_of.end()) continue;  // done, excluded, frozen or unallocatable
      const int j = found->second;
      if (placed[j] || !problem.allowed(r, j)) continue;  // eq. 3.15
      placed[j] = 1;
      tail.push_back(j);
    }
    // eq. 3.25: keep a task only after its same-robot prerequisites (a valid plan always is).
    std::vector<char> seen(n, 0);
    std::vector<int> ordered;
    for (int j : tail) {
      bool early = false;
      for (int p : problem.prerequisites(j)) {
        early = early || (!seen[p] && std::find(tail.begin(), tail.end(), p) != tail.end());
      }
      if (early) continue;
      seen[j] = 1;
      ordered.push_back(j);
    }
    tail = std::move(ordered);
    while (!tail.empty() && sequence_usage(problem, r, tail) > problem.capacity(r)) {
      tail.pop_back();  // eq. 3.14: the last tasks become orphans
    }
  }
  routes.assign(tails);
  if (!deadlock_free(problem, routes.solution())) {  // only for an inconsistent `current`
    routes.assign(std::vector<std::vector<int>>(m));
  }
  insert_orphans(problem, routes);
  return routes.evaluated();
}

// Why task j is unallocated in the final plan (its prerequisites are judged first).
std::string reason_unplaced(const AllocationProblem& problem, const Routes& routes, int j) {
  std::vector<int> missing;
  for (int p : problem.prerequisites(j)) {
    if (routes.route_of(p) < 0) missing.push_back(problem.task_id(p));
  }
  if (!missing.empty()) {
    return "prerequisite " + std::to_string(*std::min_element(missing.begin(), missing.end())) +
           " is unallocatable";
  }
  for (int r : problem.allowed_robots(j)) {
    for (int k = 0; k <= routes.size(r); ++k) {
      const int before = routes.node(r, k - 1), after = routes.node(r, k);
      const double added = routes.leg(r, before, j) + problem.task_cost(j) +
                           routes.leg(r, j, after) - routes.leg(r, before, after);
      if (routes.usage(r) + added <= problem.capacity(r)) {
        return "no place keeps prerequisite order and the wait-for graph acyclic";
      }
    }
  }
  return "exceeds the capacity every live robot has left after its other tasks";
}

}  // namespace

ReplanResult replan(const ReplanRequest& request, Rng& rng) {
  const auto started = std::chrono::steady_clock::now();
  Remainder remainder = build_remainder(request);
  ReplanResult result;
  std::vector<Unallocatable> unallocatable = std::move(remainder.unallocatable);
  std::unordered_map<int, int> new_robot;  // task id -> robot id in the new plan
  if (remainder.problem) {
    const AllocationProblem& problem = *remainder.problem;
    Routes routes(problem);
    Solution warm = warm_start(problem, request.current, routes);
    Solution greedy = greedy_allocate(problem);  // (b) Algorithm 1 from scratch
    Routes scratch(problem);
    scratch.assign(greedy.sequences);
    insert_orphans(problem, scratch);
    // Both are improved: plans of nearly the same F can differ much in makespan (waits for
    // prerequisites are not in F), and the better start does not always end better.
    if (request.improve_iterations > 0 && problem.task_count() > 0) {
      MemeticParams params;
      params.max_moves_per_search = request.improve_iterations;
      memetic::LocalSearch search(problem, params);
      search.run(routes, rng, {});
      const long warm_moves = search.moves_applied();
      search.run(scratch, rng, {});
      warm = routes.evaluated();
      greedy = scratch.evaluated();
      result.improve_moves =
          static_cast<int>(better(greedy, warm) ? search.moves_applied() - warm_moves : warm_moves);
    } else {
      greedy = scratch.evaluated();
    }
    const bool warm_wins = !better(greedy, warm);  // ties: the plan that moves less
    result.method = warm_wins ? "warm-start" : "greedy";
    if (!warm_wins) routes.assign(greedy.sequences);
    if (request.makespan_f_tolerance >= 0.0) {
      PolishLimits limits;
      limits.moves = request.improve_iterations;
      limits.f_tolerance = request.makespan_f_tolerance;
      result.polish_moves = polish_makespan(problem, routes, limits);
    }
    const Solution plan = routes.evaluated();
    for (int j = 0; j < problem.task_count(); ++j) {
      if (routes.route_of(j) < 0) {
        unallocatable.push_back({problem.task_id(j), reason_unplaced(problem, routes, j)});
      }
    }
    for (int r = 0; r < problem.robot_count(); ++r) {
      result.usage_m[problem.robot_id(r)] = problem.committed_usage(r) + plan.eval.usage[r];
      std::vector<int>& ids = result.sequences[problem.robot_id(r)];
      if (remainder.frozen[r] >= 0) ids.push_back(remainder.frozen[r]);
      for (int j : plan.sequences[r]) {
        ids.push_back(problem.task_id(j));
        new_robot[problem.task_id(j)] = problem.robot_id(r);
      }
    }
    result.objective = plan.eval.objective;
    if (const auto timeline = compute_timeline(problem, plan)) {
      result.makespan_s = timeline->makespan_s;
    }
  } else {
    result.method = "none";
  }
  std::sort(unallocatable.begin(), unallocatable.end(),
            [](const Unallocatable& a, const Unallocatable& b) { return a.task_id < b.task_id; });
  result.unallocatable = std::move(unallocatable);

  std::unordered_map<int, int> old_robot;  // a task listed twice: the lowest robot id
  for (const auto& [robot_id, ids] : request.current) {
    for (int id : ids) old_robot.emplace(id, robot_id);
  }
  for (int id : remainder.open) {
    const auto a = old_robot.find(id), b = new_robot.find(id);
    const int was = a == old_robot.end() ? -1 : a->second;
    const int now = b == new_robot.end() ? -1 : b->second;
    if (was != now) result.moved.push_back(id);
  }
  result.runtime_s = seconds_since(started);
  return result;
}

}  // namespace tcf::alloc

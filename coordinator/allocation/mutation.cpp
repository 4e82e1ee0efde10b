#include "coordinator/allocation/mutation.hpp"

#include <algorithm>
#include <vector>

#include "coordinator/allocation/random_pick.hpp"

namespace tcf::alloc {
namespace {

// The evaluation `solution` would have with robot sequences a and b replaced (a == b allowed).
Evaluation evaluate_with(const AllocationProblem& problem, const Solution& solution, int a,
                         double usage_a, int b, double usage_b, int allocated) {
  Evaluation e;
  e.usage = solution.eval.usage;
  e.usage[a] = usage_a;
  e.usage[b] = usage_b;
  e.allocated = allocated;
  total_up(problem, e);
  return e;
}

}  // namespace

bool mutate(const AllocationProblem& problem, Solution& solution, Rng& rng, Acceptance acceptance,
            TargetRobot target_rule) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  thread_local std::vector<int> sources, pool, targets, source_seq, target_seq;
  thread_local std::vector<char> mark;  // per task: 1 allocated / prerequisite, 2 dependant

  // Step 1: a random sequence TS_i; the pool of unallocated tasks counts as one more.
  sources.clear();
  for (int i = 0; i < m; ++i) {
    if (!solution.sequences[i].empty()) sources.push_back(i);
  }
  const bool has_pool = solution.eval.allocated < n;
  const int choices = static_cast<int>(sources.size()) + (has_pool ? 1 : 0);
  if (choices == 0) return false;  // nothing allocated and nothing to allocate
  const int choice = pick(rng, choices);
  const bool from_pool = choice == static_cast<int>(sources.size());
  mark.assign(n, 0);

  // Step 2: a random task T_j of TS_i (or of the pool, if its prerequisites are allocated).
  int source = -1;
  int task = -1;
  if (from_pool) {
    for (const auto& sequence : solution.sequences) {
      for (int t : sequence) mark[t] = 1;
    }
    pool.clear();
    for (int j = 0; j < n; ++j) {
      if (!mark[j]) pool.push_back(j);
    }
    task = pool[pick(rng, static_cast<int>(pool.size()))];
    for (int p : problem.prerequisites(task)) {
      if (!mark[p]) return false;  // eq. 3.16: a prerequisite is unallocated
    }
    std::fill(mark.begin(), mark.end(), 0);
  } else {
    source = sources[choice];
    const auto& sequence = solution.sequences[source];
    task = sequence[pick(rng, static_cast<int>(sequence.size()))];
  }

  // Step 3: another robot r_h allowed to take T_j (eq. 3.15 and only_robots), or any.
  targets.clear();
  for (int h : problem.allowed_robots(task)) {
    if (h != source || target_rule == TargetRobot::kAny) targets.push_back(h);
  }
  int target = -1;
  if (!targets.empty()) {
    target = targets[pick(rng, static_cast<int>(targets.size()))];
  } else if (source >= 0) {
    target = source;  // beyond the thesis: re-order within its own sequence
  } else {
    return false;
  }

  if (source >= 0) {
    const auto& sequence = solution.sequences[source];
    source_seq.clear();
    for (int t : sequence) {
      if (t != task) source_seq.push_back(t);
    }
  }
  const std::vector<int>& base = target == source ? source_seq : solution.sequences[target];

  // Step 4: k1 = latest prerequisite, k2 = earliest dependant of T_j within TS_h.
  for (int p : problem.prerequisites(task)) mark[p] = 1;
  for (int d : problem.dependants(task)) mark[d] = 2;
  int k1 = -1;
  int k2 = static_cast<int>(base.size());
  for (int k = 0; k < static_cast<int>(base.size()); ++k) {
    if (mark[base[k]] == 1) k1 = k;
    if (mark[base[k]] == 2 && k < k2) k2 = k;
  }
  if (k1 >= k2) return false;  // TS_h itself orders a dependant before a prerequisite

  // Step 5: insert T_j at a random order q with k1 < q <= k2 (before the task now at q).
  const int q = pick_between(rng, k1 + 1, k2);
  target_seq.assign(base.begin(), base.begin() + q);
  target_seq.push_back(task);
  target_seq.insert(target_seq.end(), base.begin() + q, base.end());

  const double target_usage = sequence_usage(problem, target, target_seq);
  if (target_usage > problem.capacity(target)) return false;  // eq. 3.14
  const double source_usage =
      source < 0 || source == target ? target_usage : sequence_usage(problem, source, source_seq);
  const int updated_source = source < 0 ? target : source;
  Evaluation candidate = evaluate_with(problem, solution, updated_source, source_usage, target,
                                       target_usage, solution.eval.allocated + (from_pool ? 1 : 0));
  if (acceptance == Acceptance::kImprovementOnly && !better(candidate, solution.eval)) {
    return false;
  }

  // Apply; undo if robots would now wait on each other forever.
  std::swap(solution.sequences[target], target_seq);
  if (source >= 0 && source != target) std::swap(solution.sequences[source], source_seq);
  if (!deadlock_free(problem, solution)) {
    std::swap(solution.sequences[target], target_seq);
    if (source >= 0 && source != target) std::swap(solution.sequences[source], source_seq);
    return false;
  }
  solution.eval = std::move(candidate);
  return true;
}

}  // namespace tcf::alloc

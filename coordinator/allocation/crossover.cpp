#include "coordinator/allocation/crossover.hpp"

#include <algorithm>
#include <vector>

namespace tcf::alloc {
namespace {

// Swaps the tasks at orders a and b of `sequence` (robot `robot`) if both stay after their
// prerequisites and before their dependants on this robot. `position` maps task -> order in
// its sequence and `robot_of` task -> robot, for the child being built.
bool try_swap(const AllocationProblem& problem, int robot, std::vector<int>& sequence, int a, int b,
              std::vector<int>& position, const std::vector<int>& robot_of) {
  if (a == b) return false;
  if (a > b) std::swap(a, b);
  const int later = sequence[a];    // moves from a to b
  const int earlier = sequence[b];  // moves from b to a
  for (int d : problem.dependants(later)) {
    if (robot_of[d] == robot && position[d] > a && position[d] <= b) return false;
  }
  for (int p : problem.prerequisites(earlier)) {
    if (robot_of[p] == robot && position[p] >= a && position[p] < b) return false;
  }
  std::swap(sequence[a], sequence[b]);
  position[later] = b;
  position[earlier] = a;
  return true;
}

}  // namespace

void cm_pmx(const AllocationProblem& problem, const Solution& p, const Solution& q,
            Solution& child_p, Solution& child_q) {
  child_p.sequences = p.sequences;
  child_q.sequences = q.sequences;
  thread_local Placement in_p, in_q;  // placements in child_p / child_q as they change
  locate(problem, p, in_p);
  locate(problem, q, in_q);
  const int m = problem.robot_count();
  // Steps 3-7 for child_p: for each task of TS_p,i that r_i also does in TA_q (an identical
  // OIATA, step 3), move it to its order k_q in TS_q,i. in_q is still q's placement here.
  for (int i = 0; i < m; ++i) {
    auto& sequence = child_p.sequences[i];
    const int length = static_cast<int>(sequence.size());
    for (int j : p.sequences[i]) {
      if (in_q.robot[j] != i) continue;
      const int k_q = in_q.position[j];
      if (k_q < length)
        try_swap(problem, i, sequence, in_p.position[j], k_q, in_p.position, in_p.robot);
    }
  }
  // The same for child_q, moving each identical OIATA to its order k_p in TS_p,i.
  for (int i = 0; i < m; ++i) {
    auto& sequence = child_q.sequences[i];
    const int length = static_cast<int>(sequence.size());
    const auto& tasks_p = p.sequences[i];
    for (int k_p = 0; k_p < static_cast<int>(tasks_p.size()); ++k_p) {
      const int j = tasks_p[k_p];
      if (in_q.robot[j] != i) continue;
      if (k_p < length)
        try_swap(problem, i, sequence, in_q.position[j], k_p, in_q.position, in_q.robot);
    }
  }
  evaluate(problem, child_p);
  evaluate(problem, child_q);
}

bool reorder_admissible(const AllocationProblem& problem, const Solution& solution) {
  for (int i = 0; i < problem.robot_count(); ++i) {
    if (solution.eval.usage[i] > problem.capacity(i)) return false;  // eq. 3.14
  }
  return deadlock_free(problem, solution);
}

}  // namespace tcf::alloc

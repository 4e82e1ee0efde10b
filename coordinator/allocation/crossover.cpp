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
  thread_local Placement in_p, in_q, original_p, original_q;
  locate(problem, p, in_p);
  locate(problem, q, in_q);
  original_p = in_p;
  original_q = in_q;
  for (int i = 0; i < problem.robot_count(); ++i) {
    // Step 3: identical OIATA are the tasks of TS_p,i that r_i also does in TA_q.
    for (int j : p.sequences[i]) {
      if (original_q.robot[j] != i) continue;
      const int k_p = original_p.position[j];
      const int k_q = original_q.position[j];
      if (k_p == k_q) continue;
      // Steps 4-6 in child_p: T_j to order k_q (if TS_p,i is that long), and in child_q to k_p.
      auto& seq_p = child_p.sequences[i];
      if (k_q < static_cast<int>(seq_p.size())) {
        try_swap(problem, i, seq_p, in_p.position[j], k_q, in_p.position, in_p.robot);
      }
      auto& seq_q = child_q.sequences[i];
      if (k_p < static_cast<int>(seq_q.size())) {
        try_swap(problem, i, seq_q, in_q.position[j], k_p, in_q.position, in_q.robot);
      }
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

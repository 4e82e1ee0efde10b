#include "tests/allocation_advanced/brute_force.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace tcf::test {
namespace {

// Tries every order of every robot's task set, robot by robot.
void permute_robots(const alloc::AllocationProblem& problem, alloc::Solution& current, int robot,
                    alloc::Solution& best, bool& found) {
  if (robot == problem.robot_count()) {
    if (alloc::find_violation(problem, current)) return;
    alloc::evaluate(problem, current);
    if (!found || alloc::better(current, best)) {
      best = current;
      found = true;
    }
    return;
  }
  auto& sequence = current.sequences[robot];
  std::sort(sequence.begin(), sequence.end());
  do {
    permute_robots(problem, current, robot + 1, best, found);
  } while (std::next_permutation(sequence.begin(), sequence.end()));
}

}  // namespace

alloc::Solution brute_force(const alloc::AllocationProblem& problem) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  if (n > 8) throw std::logic_error("brute_force: too many tasks");
  std::vector<int> owner(n, -1);  // -1: unallocated
  alloc::Solution best;
  bool found = false;
  while (true) {
    alloc::Solution current;
    current.sequences.assign(m, {});
    for (int j = 0; j < n; ++j) {
      if (owner[j] >= 0) current.sequences[owner[j]].push_back(j);
    }
    permute_robots(problem, current, 0, best, found);
    int j = 0;  // next assignment, odometer style over {-1, 0, .., m-1}^n
    while (j < n && owner[j] == m - 1) owner[j++] = -1;
    if (j == n) break;
    ++owner[j];
  }
  return best;
}

}  // namespace tcf::test

#include "coordinator/allocation/random_allocation.hpp"

#include <cmath>
#include <vector>

namespace tcf::alloc {

void random_allocation(const AllocationProblem& problem, Rng& rng, Solution& out) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  out.sequences.resize(m);
  for (auto& sequence : out.sequences) sequence.clear();
  thread_local std::vector<int> missing, eligible, candidates, position;
  thread_local std::vector<double> usage;
  missing.resize(n);
  eligible.clear();
  for (int j = 0; j < n; ++j) {
    missing[j] = static_cast<int>(problem.prerequisites(j).size());
    if (missing[j] == 0) eligible.push_back(j);
  }
  usage.assign(m, 0.0);
  position.assign(m, -1);
  bool limited = false;
  for (int i = 0; i < m; ++i) limited = limited || std::isfinite(problem.capacity(i));

  while (!eligible.empty()) {
    const int slot = uniform_int(rng, 0, static_cast<int>(eligible.size()) - 1);
    const int j = eligible[slot];
    const auto allowed = problem.allowed_robots(j);
    int robot = -1;
    if (!limited) {
      if (!allowed.empty())
        robot = allowed[uniform_int(rng, 0, static_cast<int>(allowed.size()) - 1)];
    } else {
      candidates.clear();
      for (int i : allowed) {
        const double home = problem.return_to_start() ? problem.start_distance(i, j) : 0.0;
        const double cost = problem.leg_distance(i, position[i], j) + problem.task_cost(j);
        if (usage[i] + cost + home <= problem.capacity(i)) candidates.push_back(i);  // eq. 3.14
      }
      if (!candidates.empty()) {
        robot = candidates[uniform_int(rng, 0, static_cast<int>(candidates.size()) - 1)];
      }
    }
    eligible[slot] = eligible.back();
    eligible.pop_back();
    // A task no robot can take now stays impossible: by the triangle inequality a robot's
    // usage plus its distance to the task never shrinks as it does more tasks.
    if (robot < 0) continue;
    usage[robot] += problem.leg_distance(robot, position[robot], j) + problem.task_cost(j);
    position[robot] = j;
    out.sequences[robot].push_back(j);
    for (int d : problem.dependants(j)) {
      if (--missing[d] == 0) eligible.push_back(d);
    }
  }
  evaluate(problem, out);
}

Solution random_allocation(const AllocationProblem& problem, Rng& rng) {
  Solution solution;
  random_allocation(problem, rng, solution);
  return solution;
}

}  // namespace tcf::alloc

#include "coordinator/allocation/random_allocation.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include "coordinator/allocation/random_pick.hpp"

namespace tcf::alloc {
namespace {
struct Scratch {
  std::vector<int> missing, eligible, candidates, position;
  std::vector<double> usage;
};
}  // namespace

void random_allocation(const AllocationProblem& problem, Rng& rng, Solution& out) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  out.sequences.resize(m);
  for (auto& sequence : out.sequences) sequence.clear();
  thread_local Scratch scratch;
  scratch.missing.resize(n);
  scratch.eligible.resize(n);
  scratch.candidates.resize(m);
  scratch.position.assign(m, -1);
  scratch.usage.assign(m, 0.0);
  int* const missing = scratch.missing.data();
  int* const eligible = scratch.eligible.data();  // a task enters at most once: size n
  int* const candidates = scratch.candidates.data();
  int* const position = scratch.position.data();
  double* const usage = scratch.usage.data();
  int eligible_count = 0;
  for (int j = 0; j < n; ++j) {
    missing[j] = static_cast<int>(problem.prerequisites(j).size());
    if (missing[j] == 0) eligible[eligible_count++] = j;
  }
  bool limited = false;
  for (int i = 0; i < m; ++i) limited = limited || std::isfinite(problem.capacity(i));

  while (eligible_count > 0) {
    // One draw picks the task (high bits) and, where all allowed robots qualify, the robot.
    const std::uint64_t draw = rng();
    const int slot =
        static_cast<int>(((draw >> 32) * static_cast<std::uint64_t>(eligible_count)) >> 32);
    const int j = eligible[slot];
    eligible[slot] = eligible[--eligible_count];
    const auto allowed = problem.allowed_robots(j);
    int robot = -1;
    if (!limited) {
      if (!allowed.empty()) {
        const auto count = static_cast<std::uint64_t>(allowed.size());
        robot = allowed[((draw & 0xffffffffu) * count) >> 32];
      }
    } else {
      int count = 0;
      for (int i : allowed) {
        const double home = problem.return_to_start() ? problem.start_distance(i, j) : 0.0;
        const double cost = problem.leg_distance(i, position[i], j) + problem.task_cost(j);
        if (usage[i] + cost + home <= problem.capacity(i)) candidates[count++] = i;  // eq. 3.14
      }
      if (count > 0) robot = candidates[pick(rng, count)];
    }
    // A task no robot can take now stays impossible: by the triangle inequality a robot's
    // usage plus its distance to the task never shrinks as it does more tasks.
    if (robot < 0) continue;
    if (limited) {
      usage[robot] += problem.leg_distance(robot, position[robot], j) + problem.task_cost(j);
    }
    position[robot] = j;
    out.sequences[robot].push_back(j);
    for (int d : problem.dependants(j)) {
      if (--missing[d] == 0) eligible[eligible_count++] = d;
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

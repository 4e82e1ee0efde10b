// Algorithm 1 (GrdTA). Each local choice iteration: every robot picks, among its admissible
// agent-task matchings, the one with the lowest task debit c'_ij = K_p (Δs_ij + c_j)
// (eq. 3.19, 3.22); of those, the matching with the lowest local objective f (eq. 3.17 or
// 3.27) is allocated (eq. 3.23) and its execution simulated. K_p (eq. 3.20) is recomputed
// at every iteration over the still-unallocated tasks. Ties go to the lowest task index,
// then the lowest robot index. These readings reproduce the thesis's GrdTA tables exactly.
#include "coordinator/allocation/greedy.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace tcf::alloc {
namespace {

// Running sums behind the dependency coefficient K_p (eq. 3.20), over unallocated tasks:
// distance to all other unallocated tasks, and count and distance of unallocated dependants.
// Updated in O(N + |P_t|) when a task t is allocated instead of recomputed in O(N^2).
class DependencyCoefficients {
 public:
  explicit DependencyCoefficients(const AllocationProblem& problem)
      : problem_(problem),
        sum_to_others_(problem.task_count(), 0.0),
        sum_to_dependants_(problem.task_count(), 0.0),
        dependant_count_(problem.task_count(), 0) {
    const int n = problem.task_count();
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        if (k != j) sum_to_others_[j] += problem.task_distance(j, k);
      }
      for (int d : problem.dependants(j)) sum_to_dependants_[j] += problem.task_distance(j, d);
      dependant_count_[j] = static_cast<int>(problem.dependants(j).size());
    }
  }

  /// K_p of task j when `open_count` tasks (N_T, j included) are still unallocated.
  double coefficient(int j, int open_count) const {
    const int n_d = dependant_count_[j];
    if (n_d == 0) return 1.0;
    if (n_d == open_count - 1) return 0.0;
    const double mean_d = sum_to_dependants_[j] / n_d;           // |Δs_d|
    const double mean_n = sum_to_others_[j] / (open_count - 1);  // |Δs_n|
    const double share = mean_d + mean_n > 0.0 ? mean_d / (mean_d + mean_n) : 0.5;
    return 1.0 - static_cast<double>(n_d) / open_count * (1.0 - share);
  }

  /// Task t has been allocated: it no longer counts for the tasks in `open`.
  void remove(int t, const std::vector<int>& open) {
    for (int j : open) sum_to_others_[j] -= problem_.task_distance(j, t);
    for (int p : problem_.prerequisites(t)) {
      --dependant_count_[p];
      sum_to_dependants_[p] -= problem_.task_distance(p, t);
    }
  }

 private:
  const AllocationProblem& problem_;
  std::vector<double> sum_to_others_;
  std::vector<double> sum_to_dependants_;
  std::vector<int> dependant_count_;
};

struct Matching {  // T_ij of eq. 3.18, the part the selection needs
  int robot = -1;
  int task = -1;
  double cost = 0.0;                                       // c_ij
  double local = std::numeric_limits<double>::infinity();  // f
};

}  // namespace

Solution greedy_allocate(const AllocationProblem& problem) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  // Step 1: empty TA, every task unallocated.
  Solution solution;
  solution.sequences.assign(m, {});
  std::vector<double> usage(m, 0.0);
  std::vector<int> position(m, -1);  // last task done, -1: at the start
  std::vector<int> open(n);          // unallocated tasks, ascending
  for (int j = 0; j < n; ++j) open[j] = j;
  std::vector<int> missing_prerequisites(n);
  for (int j = 0; j < n; ++j) {
    missing_prerequisites[j] = static_cast<int>(problem.prerequisites(j).size());
  }
  DependencyCoefficients dependency(problem);
  std::vector<int> eligible;  // open tasks whose prerequisites are all allocated (eq. 3.16)
  std::vector<double> debit_factor(n, 1.0);
  // Local objective: with a usage term (eq. 3.17) for MinMax and Makespan, cost only
  // (eq. 3.27) for MinCost and Sum.
  const bool with_usage =
      problem.objective() == Objective::kMinMax || problem.objective() == Objective::kMakespan;

  while (!open.empty()) {
    eligible.clear();
    for (int j : open) {
      if (missing_prerequisites[j] > 0) continue;
      eligible.push_back(j);
      debit_factor[j] = dependency.coefficient(j, static_cast<int>(open.size()));  // eq. 3.20
    }
    // Steps 2-5: per robot the admissible matching of least debit (T^min, eq. 3.22), then
    // the one of least local objective (eq. 3.23).
    Matching chosen;
    for (int i = 0; i < m; ++i) {
      Matching best{i, -1, 0.0, 0.0};
      double best_debit = std::numeric_limits<double>::infinity();
      for (int j : eligible) {
        if (!problem.allowed(i, j)) continue;  // eq. 3.15
        const double cost = problem.leg_distance(i, position[i], j) + problem.task_cost(j);
        const double home = problem.return_to_start() ? problem.start_distance(i, j) : 0.0;
        if (usage[i] + cost + home > problem.capacity(i)) continue;  // eq. 3.14
        const double debit = debit_factor[j] * cost;                 // eq. 3.19
        if (debit < best_debit) {
          best_debit = debit;
          best.task = j;
          best.cost = cost;
        }
      }
      if (best.task < 0) continue;
      best.local = with_usage ? best.cost + usage[i] : best.cost;  // eq. 3.17 / 3.27
      if (best.local < chosen.local || (best.local == chosen.local && best.task < chosen.task)) {
        chosen = best;
      }
    }
    if (chosen.task < 0) break;  // step 9: constraints can no longer be satisfied
    // Steps 6-8: allocate, mark allocated, simulate the robot doing the task.
    solution.sequences[chosen.robot].push_back(chosen.task);
    usage[chosen.robot] += chosen.cost;
    position[chosen.robot] = chosen.task;
    open.erase(std::find(open.begin(), open.end(), chosen.task));
    dependency.remove(chosen.task, open);
    for (int d : problem.dependants(chosen.task)) --missing_prerequisites[d];
  }
  evaluate(problem, solution);
  return solution;
}

}  // namespace tcf::alloc

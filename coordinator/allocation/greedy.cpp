// Algorithm 1 (GrdTA). Each local choice iteration: every robot picks, among its admissible
// agent-task matchings, the one with the lowest task debit c'_ij = K_p (Δs_ij + c_j)
// (eq. 3.19, 3.22); of those, the matching with the lowest local objective f (eq. 3.17 or
// 3.27) is allocated (eq. 3.23) and its execution simulated. K_p (eq. 3.20) is recomputed
// at every iteration over the still-unallocated tasks. Ties go to the lowest task index,
// then the lowest robot index. These readings reproduce the thesis's GrdTA tables exactly.
#include "coordinator/allocation/greedy.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "coordinator/allocation/task_grid.hpp"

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
      if (problem.dependants(j).empty()) continue;  // K_p = 1 throughout: no sums needed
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

  /// Task t has been allocated: it no longer counts for the tasks in `open` (only tasks
  /// with dependants need their sums; the others have K_p = 1).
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
  double debit = std::numeric_limits<double>::infinity();  // c'_ij
  double local = std::numeric_limits<double>::infinity();  // f
};

// True if (debit, task) beats the matching: lower debit, ties to the lower task index.
bool beats(double debit, int task, const Matching& m) {
  return debit < m.debit || (debit == m.debit && m.task >= 0 && task < m.task);
}

}  // namespace

Solution greedy_allocate(const AllocationProblem& problem) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  // Step 1: empty TA, every task unallocated.
  Solution solution;
  solution.sequences.assign(m, {});
  std::vector<double> usage(m, 0.0);
  std::vector<int> position(m, -1);  // last task done, -1: at the start
  std::vector<int> missing_prerequisites(n);
  for (int j = 0; j < n; ++j) {
    missing_prerequisites[j] = static_cast<int>(problem.prerequisites(j).size());
  }
  DependencyCoefficients dependency(problem);
  // A task without dependants has K_p = 1 for the whole run (eq. 3.20, N_d = 0), so its debit
  // is its cost, which changes only when the robot moves: each robot caches its best such
  // "plain" task. Tasks with dependants ("weighted") are re-scored at every iteration. Both
  // sets hold only eligible tasks: unallocated, every prerequisite allocated (eq. 3.16).
  int with_dependants = 0;
  for (int j = 0; j < n; ++j) with_dependants += problem.dependants(j).empty() ? 0 : 1;
  TaskGrid plain(problem, n - with_dependants), weighted(problem, with_dependants);
  std::vector<int> open_weighted;  // unallocated tasks with dependants, for K_p's sums
  std::vector<double> debit_factor(n, 1.0);
  int open_count = n;
  // Local objective: with a usage term (eq. 3.17) for MinMax and Makespan, cost only
  // (eq. 3.27) for MinCost and Sum.
  const bool with_usage =
      problem.objective() == Objective::kMinMax || problem.objective() == Objective::kMakespan;

  // c_ij if robot i may take task j now (eq. 3.14, 3.15), else a negative value.
  auto admissible_cost = [&](int i, int j) {
    if (!problem.allowed(i, j)) return -1.0;
    const double cost = problem.leg_distance(i, position[i], j) + problem.task_cost(j);
    const double home = problem.return_to_start() ? problem.start_distance(i, j) : 0.0;
    return usage[i] + cost + home <= problem.capacity(i) ? cost : -1.0;
  };
  auto at_x = [&](int i) {
    return position[i] < 0 ? problem.start_x(i) : problem.task_x(position[i]);
  };
  auto at_y = [&](int i) {
    return position[i] < 0 ? problem.start_y(i) : problem.task_y(position[i]);
  };
  std::vector<Matching> cache(m);  // per robot: least-debit admissible plain task
  auto offer = [&](int i, int j) {
    const double cost = admissible_cost(i, j);
    if (cost >= 0.0 && beats(cost, j, cache[i])) cache[i] = {i, j, cost, cost};
  };
  // c_ij >= Δs_ij: tasks farther than the best cost so far cannot beat it.
  auto rescan = [&](int i) {
    cache[i] = Matching{i};
    plain.visit_rings(
        at_x(i), at_y(i), [&](int j) { offer(i, j); }, [&] { return cache[i].debit; });
  };
  // Per robot its least cost c_ij over the eligible weighted tasks it may take: with the
  // plain cache, the least c_ij of any matching, so f_i >= that (+ u_i): robots are visited
  // by this bound and the search stops at the first bound above the best f found.
  constexpr double kNone = std::numeric_limits<double>::infinity();
  std::vector<double> weighted_least(m, kNone);
  std::vector<int> weighted_least_task(m, -1);
  auto weighted_offer = [&](int i, int j) {
    const double cost = admissible_cost(i, j);
    if (cost < 0.0) return false;
    if (cost < weighted_least[i] || (cost == weighted_least[i] && j < weighted_least_task[i])) {
      weighted_least[i] = cost;
      weighted_least_task[i] = j;
      return true;
    }
    return false;
  };
  auto weighted_rescan = [&](int i) {
    weighted_least[i] = kNone;
    weighted_least_task[i] = -1;
    for (int j : weighted.items()) weighted_offer(i, j);
  };
  std::set<std::pair<double, int>> by_bound;
  std::vector<double> bound(m, kNone);
  auto refresh = [&](int i) {  // f_i >= (least c_ij + u_i) + committed (rounding is monotone)
    by_bound.erase({bound[i], i});
    const double least = std::min(cache[i].task >= 0 ? cache[i].cost : kNone, weighted_least[i]);
    bound[i] = with_usage ? least + usage[i] + problem.committed_usage(i) : least;
    by_bound.emplace(bound[i], i);
  };
  bool starting = true;  // the first eligible tasks are offered by one rescan per robot
  auto make_eligible = [&](int j) {
    const bool is_plain = problem.dependants(j).empty();
    (is_plain ? plain : weighted).insert(j);
    if (starting) return;
    for (int i = 0; i < m; ++i) {
      const int before = cache[i].task;
      if (is_plain) offer(i, j);
      if (is_plain ? cache[i].task != before : weighted_offer(i, j)) refresh(i);
    }
  };
  for (int j = 0; j < n; ++j) {
    if (!problem.dependants(j).empty()) open_weighted.push_back(j);
    if (missing_prerequisites[j] == 0) make_eligible(j);
  }
  starting = false;
  for (int i = 0; i < m; ++i) {
    rescan(i);
    weighted_rescan(i);
    by_bound.emplace(bound[i], i);  // kNone: placeholder that refresh() replaces
    refresh(i);
  }

  while (open_count > 0) {
    double least_factor = 1.0;  // K_p >= this for every eligible weighted task
    for (int j : open_weighted) {
      if (!weighted.contains(j)) continue;
      debit_factor[j] = dependency.coefficient(j, open_count);
      least_factor = std::min(least_factor, debit_factor[j]);
    }
    // Steps 2-5: per robot the admissible matching of least debit (T^min, eq. 3.22), then
    // the one of least local objective (eq. 3.23); ties to the lower task, then robot index.
    Matching chosen;
    auto consider = [&](int i) {
      Matching best = cache[i];
      // c'_ij >= K_min Δs_ij: weighted tasks beyond best debit / K_min cannot beat it.
      const double reach = best.task >= 0 && least_factor > 0.0
                               ? best.debit / least_factor * (1.0 + 1e-9) + 1e-9
                               : std::numeric_limits<double>::infinity();
      weighted.visit_square(at_x(i), at_y(i), reach, [&](int j) {
        const double cost = admissible_cost(i, j);
        if (cost < 0.0) return;
        const double debit = debit_factor[j] * cost;  // eq. 3.19
        if (beats(debit, j, best)) best = {i, j, cost, debit};
      });
      if (best.task < 0) return;
      // eq. 3.17 / 3.27; u_i includes committed usage when re-planning (0 otherwise)
      best.local = with_usage ? best.cost + usage[i] + problem.committed_usage(i) : best.cost;
      if (best.local < chosen.local ||
          (best.local == chosen.local &&
           (best.task < chosen.task || (best.task == chosen.task && i < chosen.robot)))) {
        chosen = best;
      }
    };
    for (const auto& [key, i] : by_bound) {
      if (key > chosen.local) break;  // f_i >= key
      consider(i);
    }
    if (chosen.task < 0) break;  // step 9: constraints can no longer be satisfied
    // Steps 6-8: allocate, mark allocated, simulate the robot doing the task.
    const int t = chosen.task;
    solution.sequences[chosen.robot].push_back(t);
    usage[chosen.robot] += chosen.cost;
    position[chosen.robot] = t;
    --open_count;
    if (plain.contains(t)) {
      plain.erase(t);
    } else {
      weighted.erase(t);
      open_weighted.erase(std::find(open_weighted.begin(), open_weighted.end(), t));
    }
    dependency.remove(t, open_weighted);
    for (int d : problem.dependants(t)) {
      if (--missing_prerequisites[d] == 0) make_eligible(d);
    }
    for (int i = 0; i < m; ++i) {
      const bool moved = i == chosen.robot;
      const bool plain_gone = moved || cache[i].task == t;
      const bool weighted_gone = moved || weighted_least_task[i] == t;
      if (plain_gone) rescan(i);
      if (weighted_gone) weighted_rescan(i);
      if (plain_gone || weighted_gone) refresh(i);
    }
  }
  evaluate(problem, solution);
  return solution;
}

}  // namespace tcf::alloc

#include "coordinator/allocation/solution.hpp"

#include <algorithm>

namespace tcf::alloc {

Solution empty_solution(const AllocationProblem& problem) {
  Solution solution;
  solution.sequences.assign(problem.robot_count(), {});
  evaluate(problem, solution);
  return solution;
}

double sequence_usage(const AllocationProblem& problem, int robot, std::span<const int> sequence) {
  double usage = 0.0;
  int from = -1;
  for (int task : sequence) {
    usage += problem.leg_distance(robot, from, task) + problem.task_cost(task);  // eq. 3.8
    from = task;
  }
  if (problem.return_to_start() && from >= 0) usage += problem.start_distance(robot, from);
  return usage;
}

double objective_of(Objective objective, double total_cost, double max_usage) {
  switch (objective) {
    case Objective::kMinMax:
      return total_cost + max_usage;  // eq. 3.12
    case Objective::kMakespan:
      return max_usage;
    case Objective::kMinCost:  // eq. 3.26
    case Objective::kSum:
      return total_cost;
  }
  return total_cost;
}

void total_up(const AllocationProblem& problem, Evaluation& e) {
  e.total_cost = 0.0;
  e.max_usage = 0.0;
  for (int i = 0; i < static_cast<int>(e.usage.size()); ++i) {
    const double u = problem.committed_usage(i) + e.usage[i];  // 0 + u_i unless re-planning
    e.total_cost += u;                                         // eq. 3.11
    e.max_usage = std::max(e.max_usage, u);
  }
  e.objective = objective_of(problem.objective(), e.total_cost, e.max_usage);
}

void evaluate(const AllocationProblem& problem, Solution& solution) {
  Evaluation& e = solution.eval;
  const int m = problem.robot_count();
  e.usage.resize(m);
  e.allocated = 0;
  for (int i = 0; i < m; ++i) {
    e.usage[i] = sequence_usage(problem, i, solution.sequences[i]);  // eq. 3.10
    e.allocated += static_cast<int>(solution.sequences[i].size());
  }
  total_up(problem, e);
}

bool better(const Evaluation& a, const Evaluation& b) {
  if (a.allocated != b.allocated) return a.allocated > b.allocated;
  return a.objective < b.objective;
}

double equality_index(std::span<const double> usage) {
  const int m = static_cast<int>(usage.size());
  std::vector<double> sorted(usage.begin(), usage.end());
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  double weighted = 0.0;
  for (int k = 0; k < m; ++k) {
    sum += sorted[k];
    weighted += (k + 1) * sorted[k];
  }
  if (m == 0 || sum <= 0.0) return 1.0;
  const double gini = 2.0 / m * weighted / sum - (m + 1.0) / m;  // eq. 3.29
  return 1.0 - gini;                                             // eq. 3.28
}

void locate(const AllocationProblem& problem, const Solution& solution, Placement& placement) {
  placement.robot.assign(problem.task_count(), -1);
  placement.position.assign(problem.task_count(), -1);
  for (int i = 0; i < static_cast<int>(solution.sequences.size()); ++i) {
    const auto& sequence = solution.sequences[i];
    for (int k = 0; k < static_cast<int>(sequence.size()); ++k) {
      placement.robot[sequence[k]] = i;
      placement.position[sequence[k]] = k;
    }
  }
}

std::vector<int> unallocated_tasks(const AllocationProblem& problem, const Solution& solution) {
  std::vector<char> seen(problem.task_count(), 0);
  for (const auto& sequence : solution.sequences) {
    for (int task : sequence) seen[task] = 1;
  }
  std::vector<int> missing;
  for (int j = 0; j < problem.task_count(); ++j) {
    if (!seen[j]) missing.push_back(j);
  }
  return missing;
}

namespace {

// Walks the wait-for graph in an order where every task comes after its sequence
// predecessor and its allocated prerequisites: each robot advances through its sequence while
// its next task has no prerequisite left undone; rounds repeat until nobody can advance.
// Calls visit(task) in that order; returns false if some allocated task is never reached
// (the graph has a cycle). Assumes each task appears at most once.
template <typename Visit>
bool walk_wait_for_graph(const AllocationProblem& problem, const Solution& solution,
                         Visit&& visit) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  thread_local std::vector<int> missing_buffer, next_buffer;
  missing_buffer.resize(n);
  next_buffer.assign(m, 0);
  int* const missing = missing_buffer.data();  // undone allocated prerequisites per task
  int* const next = next_buffer.data();        // per robot: first undone order
  int allocated = 0;
  for (const auto& sequence : solution.sequences) allocated += static_cast<int>(sequence.size());
  for (int j = 0; j < n; ++j) missing[j] = static_cast<int>(problem.prerequisites(j).size());
  if (allocated < n) {  // unallocated prerequisites are not waited for
    thread_local std::vector<char> in_buffer;
    in_buffer.assign(n, 0);
    for (const auto& sequence : solution.sequences) {
      for (int t : sequence) in_buffer[t] = 1;
    }
    for (int j = 0; j < n; ++j) {
      if (in_buffer[j]) continue;
      for (int d : problem.dependants(j)) --missing[d];
    }
  }
  int done = 0;
  bool progress = true;
  while (progress) {
    progress = false;
    for (int i = 0; i < m; ++i) {
      const auto& sequence = solution.sequences[i];
      const int length = static_cast<int>(sequence.size());
      int k = next[i];
      while (k < length && missing[sequence[k]] == 0) {
        const int j = sequence[k++];
        visit(j);
        for (int d : problem.dependants(j)) --missing[d];
      }
      if (k != next[i]) {
        done += k - next[i];
        next[i] = k;
        progress = true;
      }
    }
  }
  return done == allocated;
}

}  // namespace

bool deadlock_free(const AllocationProblem& problem, const Solution& solution) {
  if (!problem.has_prerequisites()) return true;  // only sequence edges: always acyclic
  return walk_wait_for_graph(problem, solution, [](int) {});
}

std::optional<std::string> find_violation(const AllocationProblem& problem,
                                          const Solution& solution) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  if (static_cast<int>(solution.sequences.size()) != m) return "wrong number of sequences";
  std::vector<int> robot_of(n, -1), pos_of(n, -1);
  for (int i = 0; i < m; ++i) {
    const auto& sequence = solution.sequences[i];
    const std::string robot = "robot " + std::to_string(problem.robot_id(i));
    for (int k = 0; k < static_cast<int>(sequence.size()); ++k) {
      const int j = sequence[k];
      if (j < 0 || j >= n) return robot + ": task index " + std::to_string(j) + " out of range";
      const std::string task = "task " + std::to_string(problem.task_id(j));
      if (robot_of[j] >= 0) return task + " is allocated twice";
      robot_of[j] = i;
      pos_of[j] = k;
      if (!problem.allowed(i, j)) return robot + " may not take " + task + " (eq. 3.15)";
    }
    const double usage = sequence_usage(problem, i, sequence);
    if (usage > problem.capacity(i)) {
      return robot + ": usage " + std::to_string(usage) + " exceeds capacity " +
             std::to_string(problem.capacity(i)) + " (eq. 3.14)";
    }
  }
  for (int j = 0; j < n; ++j) {
    if (robot_of[j] < 0) continue;
    for (int p : problem.prerequisites(j)) {
      const std::string which = "task " + std::to_string(problem.task_id(j)) +
                                " needs prerequisite " + std::to_string(problem.task_id(p));
      if (robot_of[p] < 0) return which + ", which is unallocated (eq. 3.16)";
      if (robot_of[p] == robot_of[j] && pos_of[p] > pos_of[j]) {
        return which + ", which its robot does later (eq. 3.25)";
      }
    }
  }
  if (!deadlock_free(problem, solution)) {
    return "robots wait on each other forever: the wait-for graph has a cycle";
  }
  return std::nullopt;
}

std::optional<Timeline> compute_timeline(const AllocationProblem& problem,
                                         const Solution& solution) {
  const int m = problem.robot_count();
  Timeline timeline;
  timeline.tasks.assign(problem.task_count(), TaskTiming{});
  timeline.robot_finish_s.assign(m, 0.0);
  std::vector<int> robot_of(problem.task_count(), -1), previous(problem.task_count(), -1);
  for (int i = 0; i < m; ++i) {
    int from = -1;
    for (int j : solution.sequences[i]) {
      robot_of[j] = i;
      previous[j] = from;
      from = j;
    }
  }
  const bool acyclic = walk_wait_for_graph(problem, solution, [&](int j) {
    const int i = robot_of[j];
    const double speed = problem.max_speed_mps(i);
    const double free_s =
        previous[j] < 0 ? problem.ready_s(i) : timeline.tasks[previous[j]].finish_s;
    TaskTiming& t = timeline.tasks[j];
    t.robot = i;
    t.arrive_s = free_s + problem.leg_distance(i, previous[j], j) / speed;
    t.start_s = std::max(t.arrive_s, problem.release_s(j));  // release: 0 unless re-planning
    for (int p : problem.prerequisites(j)) {
      if (robot_of[p] >= 0) t.start_s = std::max(t.start_s, timeline.tasks[p].finish_s);
    }
    t.finish_s = t.start_s + problem.task_cost(j) / speed;
  });
  if (!acyclic) return std::nullopt;
  for (int i = 0; i < m; ++i) {
    const auto& sequence = solution.sequences[i];
    if (sequence.empty()) {  // busy with committed work until ready_s (0 unless re-planning)
      timeline.robot_finish_s[i] = problem.ready_s(i);
      timeline.makespan_s = std::max(timeline.makespan_s, problem.ready_s(i));
      continue;
    }
    double finish = timeline.tasks[sequence.back()].finish_s;
    if (problem.return_to_start()) {
      finish += problem.start_distance(i, sequence.back()) / problem.max_speed_mps(i);
    }
    timeline.robot_finish_s[i] = finish;
    timeline.makespan_s = std::max(timeline.makespan_s, finish);
  }
  return timeline;
}

}  // namespace tcf::alloc

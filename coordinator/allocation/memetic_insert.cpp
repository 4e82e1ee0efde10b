#include "coordinator/allocation/memetic_insert.hpp"

#include <algorithm>
#include <functional>
#include <queue>

namespace tcf::alloc::memetic {

Inserter::Inserter(const AllocationProblem& problem) : problem_(problem) {}

bool Inserter::insert(Routes& routes, int task) {
  if (routes.route_of(task) >= 0) return false;
  for (int p : problem_.prerequisites(task)) {
    if (routes.route_of(p) < 0) return false;  // eq. 3.16
  }
  const int m = routes.route_count();
  double total = 0.0, top = 0.0;
  for (int r = 0; r < m; ++r) {  // u_i with committed usage (0 unless re-planning)
    const double u = routes.usage(r) + problem_.committed_usage(r);
    total += u;
    top = std::max(top, u);
  }
  options_.clear();
  for (int r : problem_.allowed_robots(task)) {  // eq. 3.15
    // Same-robot order (eq. 3.25): after its prerequisites, before its dependants.
    int lo = 0, hi = routes.size(r);
    for (int p : problem_.prerequisites(task)) {
      if (routes.route_of(p) == r) lo = std::max(lo, routes.position_of(p) + 1);
    }
    for (int d : problem_.dependants(task)) {
      if (routes.route_of(d) == r) hi = std::min(hi, routes.position_of(d));
    }
    const double usage = routes.usage(r);
    const double committed = problem_.committed_usage(r);
    for (int k = lo; k <= hi; ++k) {
      const int before = routes.node(r, k - 1);
      const int after = routes.node(r, k);
      const double added = routes.leg(r, before, task) + problem_.task_cost(task) +
                           routes.leg(r, task, after) - routes.leg(r, before, after);
      if (usage + added > problem_.capacity(r)) continue;  // eq. 3.14
      const double f = objective_of(problem_.objective(), total + added,
                                    std::max(top, usage + committed + added));
      options_.push_back({f, added, r, k});
    }
  }
  const auto order = [](const Option& a, const Option& b) {
    if (a.objective != b.objective) return a.objective < b.objective;
    if (a.added != b.added) return a.added < b.added;
    return a.route != b.route ? a.route < b.route : a.position < b.position;
  };
  if (options_.empty()) return false;
  bool has_allocated_dependant = false;
  for (int d : problem_.dependants(task)) has_allocated_dependant |= routes.route_of(d) >= 0;
  // The best option first; only if the wait-for graph rejects it, the next ones in order.
  std::iter_swap(options_.begin(), std::min_element(options_.begin(), options_.end(), order));
  constexpr int kMaxDeadlockTries = 32;
  for (int k = 0; k < static_cast<int>(options_.size()) && k < kMaxDeadlockTries; ++k) {
    if (k == 1) {
      const int keep = std::min<int>(kMaxDeadlockTries, static_cast<int>(options_.size()));
      std::partial_sort(options_.begin() + 1, options_.begin() + keep, options_.end(), order);
    }
    const Option& o = options_[k];
    const bool at_end = o.position == routes.size(o.route);
    routes.insert(task, o.route, o.position);
    // No allocated dependant: the task has no edge out but to its successor, so a cycle
    // through it needs a prerequisite edge into it and a successor (not at the end).
    const bool safe =
        !problem_.has_prerequisites() ||
        (!has_allocated_dependant && (problem_.prerequisites(task).empty() || at_end));
    if (safe || deadlock_free(problem_, routes.solution())) return true;
    routes.remove(task);
  }
  return false;
}

int Inserter::insert_all(Routes& routes, const std::vector<int>& order) {
  int placed = 0;
  for (bool progress = true; progress;) {
    progress = false;
    for (int task : order) {
      if (routes.route_of(task) < 0 && insert(routes, task)) {
        ++placed;
        progress = true;
      }
    }
  }
  return placed;
}

std::vector<int> topological_order(const AllocationProblem& problem,
                                   const std::vector<int>& preferred) {
  const int n = problem.task_count();
  std::vector<int> rank(n, n);
  for (int k = 0; k < static_cast<int>(preferred.size()); ++k) rank[preferred[k]] = k;
  std::vector<int> missing(n);
  using Entry = std::pair<int, int>;  // (rank, task)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> ready;
  for (int j = 0; j < n; ++j) {
    missing[j] = static_cast<int>(problem.prerequisites(j).size());
    if (missing[j] == 0) ready.push({rank[j], j});
  }
  std::vector<int> order;
  order.reserve(n);
  while (!ready.empty()) {
    const int j = ready.top().second;
    ready.pop();
    if (rank[j] < n) order.push_back(j);  // tasks absent from `preferred` are only passed
    for (int d : problem.dependants(j)) {
      if (--missing[d] == 0) ready.push({rank[d], d});
    }
  }
  return order;
}

}  // namespace tcf::alloc::memetic

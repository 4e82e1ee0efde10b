#include "coordinator/allocation/memetic_split.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tcf::alloc::memetic {

std::vector<int> giant_tour(const Solution& solution) {
  std::vector<int> tour;
  for (const auto& seq : solution.sequences) tour.insert(tour.end(), seq.begin(), seq.end());
  return tour;
}

Splitter::Splitter(const AllocationProblem& problem)
    : problem_(problem), taken_(problem.task_count(), 0), sequences_(problem.robot_count()) {}

bool Splitter::better_cut(const Cut& a, const Cut& b) const {
  if (a.covered != b.covered) return a.covered > b.covered;
  return a.objective < b.objective - 1e-12 * std::max(1.0, std::abs(b.objective));
}

Splitter::Cut Splitter::cut(const std::vector<int>& tour, double bound, bool keep) {
  const int m = problem_.robot_count();
  const bool home = problem_.return_to_start();
  for (int t : tour) taken_[t] = 0;
  if (keep) {
    for (auto& s : sequences_) s.clear();
  }
  Cut result;
  double total = 0.0, top = 0.0;
  std::size_t first = 0;  // first tour position not yet taken
  for (int k = 0; k < m && first < tour.size(); ++k) {
    const double limit = std::min(bound, problem_.capacity(k));
    double usage = 0.0;
    int last = -1;
    for (std::size_t at = first; at < tour.size(); ++at) {
      const int t = tour[at];
      if (taken_[t] || !problem_.allowed(k, t)) continue;  // eq. 3.15: left for later robots
      const double added = problem_.leg_distance(k, last, t) + problem_.task_cost(t);
      const double closed = usage + added + (home ? problem_.start_distance(k, t) : 0.0);
      if (closed > limit) break;  // eq. 3.14 / bound: robot k is done
      usage += added;
      last = t;
      taken_[t] = 1;
      ++result.covered;
      if (keep) sequences_[k].push_back(t);
    }
    if (last >= 0 && home) usage += problem_.start_distance(k, last);
    total += usage;
    top = std::max(top, usage);
    while (first < tour.size() && taken_[tour[first]]) ++first;
  }
  result.objective = objective_of(problem_.objective(), total, top);
  return result;
}

void Splitter::split(const std::vector<int>& tour, Routes& routes) {
  constexpr double kUnlimited = std::numeric_limits<double>::infinity();
  Cut best = cut(tour, kUnlimited, false);
  double best_bound = kUnlimited;
  const int coverable = best.covered;
  // Bisection on the least bound that still covers as many tasks as an unlimited bound.
  double lo = 0.0, hi = 0.0;
  for (int t : tour) hi += problem_.task_cost(t);
  {
    // hi: usage of a single route through the whole tour, an upper bound on any usage.
    int last = -1;
    for (int t : tour) {
      hi += problem_.max_task_distance(last < 0 ? t : last, t);
      last = t;
    }
    double far = 0.0;
    for (int k = 0; k < problem_.robot_count(); ++k) {
      for (int t : tour) far = std::max(far, problem_.start_distance(k, t));
    }
    hi += 2.0 * far;
  }
  for (int step = 0; step < 30 && hi - lo > 1e-6 * hi; ++step) {
    const double mid = 0.5 * (lo + hi);
    const Cut c = cut(tour, mid, false);
    if (c.covered >= coverable) {
      hi = mid;
      if (better_cut(c, best)) best = c, best_bound = mid;
    } else {
      lo = mid;
    }
  }
  for (double factor : {1.0, 1.03, 1.07, 1.15, 1.3, 1.6, 2.0, 3.0}) {
    const Cut c = cut(tour, hi * factor, false);
    if (better_cut(c, best)) best = c, best_bound = hi * factor;
  }
  cut(tour, best_bound, true);
  routes.assign(sequences_);
  if (problem_.has_prerequisites()) repair_prerequisites(problem_, routes);
}

void drop_with_dependants(const AllocationProblem& problem, Routes& routes, int task) {
  std::vector<int> stack{task};
  while (!stack.empty()) {
    const int t = stack.back();
    stack.pop_back();
    if (routes.route_of(t) < 0) continue;
    routes.remove(t);
    for (int d : problem.dependants(t)) {
      if (routes.route_of(d) >= 0) stack.push_back(d);
    }
  }
}

void repair_prerequisites(const AllocationProblem& problem, Routes& routes) {
  const int n = problem.task_count();
  const int m = routes.route_count();
  // eq. 3.16: an allocated task needs its prerequisites allocated.
  for (int j = 0; j < n; ++j) {
    if (routes.route_of(j) < 0) continue;
    for (int p : problem.prerequisites(j)) {
      if (routes.route_of(p) < 0) {
        drop_with_dependants(problem, routes, j);
        break;
      }
    }
  }
  // A cycle: run the robots as far as they get, then drop the first blocked task.
  std::vector<int> next(m);
  std::vector<char> done(n);
  while (!deadlock_free(problem, routes.solution())) {
    std::fill(next.begin(), next.end(), 0);
    std::fill(done.begin(), done.end(), 0);
    for (bool progress = true; progress;) {
      progress = false;
      for (int r = 0; r < m; ++r) {
        while (next[r] < routes.size(r)) {
          const int t = routes.route(r)[next[r]];
          bool ready = true;
          for (int p : problem.prerequisites(t)) ready = ready && done[p];
          if (!ready) break;
          done[t] = 1;
          ++next[r];
          progress = true;
        }
      }
    }
    for (int r = 0; r < m; ++r) {
      if (next[r] < routes.size(r)) {
        drop_with_dependants(problem, routes, routes.route(r)[next[r]]);
        break;
      }
    }
  }
}

}  // namespace tcf::alloc::memetic

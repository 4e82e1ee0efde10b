#include "coordinator/allocation/replan_polish.hpp"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

namespace tcf::alloc {
namespace {

using memetic::Routes;

// F of the routes with route r's usage replaced by `usage_r` (r < 0: as they are).
double objective_with(const AllocationProblem& problem, const Routes& routes, int r,
                      double usage_r) {
  Evaluation e;
  e.usage.resize(problem.robot_count());
  for (int i = 0; i < problem.robot_count(); ++i) e.usage[i] = i == r ? usage_r : routes.usage(i);
  total_up(problem, e);
  return e.objective;
}

std::vector<std::vector<int>> nearest_tasks(const AllocationProblem& problem, int keep) {
  const int n = problem.task_count();
  std::vector<std::vector<int>> out(n);
  std::vector<std::pair<double, int>> all;
  for (int u = 0; u < n; ++u) {
    all.clear();
    for (int v = 0; v < n; ++v) {
      if (v != u) all.push_back({problem.task_distance(u, v), v});
    }
    const int k = std::min<int>(keep, static_cast<int>(all.size()));
    std::partial_sort(all.begin(), all.begin() + k, all.end());  // ties: lower index
    for (int q = 0; q < k; ++q) out[u].push_back(all[q].second);
  }
  return out;
}

struct Move {
  double makespan_s;
  double objective;
  int task = -1;
  int robot = -1;
  int position = -1;
};

}  // namespace

int polish_makespan(const AllocationProblem& problem, Routes& routes, const PolishLimits& limits) {
  if (problem.task_count() == 0 || limits.moves <= 0) return 0;
  const double f_limit = objective_with(problem, routes, -1, 0.0) * (1.0 + limits.f_tolerance);
  const std::vector<std::vector<int>> near = nearest_tasks(problem, limits.neighbours);
  long evaluations = 1;
  std::optional<Timeline> timeline = compute_timeline(problem, routes.solution());
  if (!timeline) return 0;  // not reached: the routes are admissible
  int applied = 0;
  std::vector<int> movable;
  std::vector<std::pair<int, int>> places;
  struct End {
    double distance;
    int robot;
    int position;
    bool operator<(const End& o) const {
      return distance != o.distance ? distance < o.distance
                                    : (robot != o.robot ? robot < o.robot : position < o.position);
    }
  };
  std::vector<End> ends;
  while (applied < limits.moves && evaluations < limits.evaluations) {
    const auto& finish = timeline->robot_finish_s;
    const int critical =
        static_cast<int>(std::max_element(finish.begin(), finish.end()) - finish.begin());
    movable = routes.route(critical);  // its tasks, and what they wait for elsewhere
    for (int t : routes.route(critical)) {
      for (int p : problem.prerequisites(t)) {
        if (routes.route_of(p) >= 0 && routes.route_of(p) != critical) movable.push_back(p);
      }
    }
    std::sort(movable.begin(), movable.end());
    movable.erase(std::unique(movable.begin(), movable.end()), movable.end());
    const double now_s = timeline->makespan_s;
    Move best{now_s * (1.0 - 1e-9), 0.0};
    for (int t : movable) {
      if (evaluations >= limits.evaluations) break;
      const int r0 = routes.route_of(t), k0 = routes.position_of(t);
      routes.remove(t);
      places.clear();  // next to its nearest tasks
      for (int v : near[t]) {
        const int rv = routes.route_of(v);
        if (rv >= 0)
          places.insert(places.end(),
                        {{rv, routes.position_of(v)}, {rv, routes.position_of(v) + 1}});
      }
      // Route fronts and ends: of the robots whose start / last task is nearest.
      ends.clear();
      for (int r : problem.allowed_robots(t)) {
        const double front = problem.start_distance(r, t);
        const int last = routes.size(r) > 0 ? routes.route(r).back() : -1;
        const double end = last < 0 ? front : problem.task_distance(r, last, t);
        ends.push_back({front, r, 0});
        ends.push_back({end, r, routes.size(r)});
      }
      const int keep = std::min<int>(2 * limits.neighbours, static_cast<int>(ends.size()));
      std::partial_sort(ends.begin(), ends.begin() + keep, ends.end());
      for (int q = 0; q < keep; ++q) places.push_back({ends[q].robot, ends[q].position});
      std::sort(places.begin(), places.end());
      places.erase(std::unique(places.begin(), places.end()), places.end());
      for (const auto& [r, k] : places) {
        if ((r == r0 && k == k0) || !problem.allowed(r, t)) continue;  // eq. 3.15
        int lo = 0, hi = routes.size(r);  // eq. 3.25: after prerequisites, before dependants
        for (int p : problem.prerequisites(t)) {
          if (routes.route_of(p) == r) lo = std::max(lo, routes.position_of(p) + 1);
        }
        for (int d : problem.dependants(t)) {
          if (routes.route_of(d) == r) hi = std::min(hi, routes.position_of(d));
        }
        if (k < lo || k > hi) continue;
        const int before = routes.node(r, k - 1), after = routes.node(r, k);
        const double usage = routes.usage(r) + routes.leg(r, before, t) + problem.task_cost(t) +
                             routes.leg(r, t, after) - routes.leg(r, before, after);
        if (usage > problem.capacity(r)) continue;  // eq. 3.14
        // Robot r alone needs ready + u / V_max (waits only add): no shorter than the best?
        if (problem.ready_s(r) + usage / problem.max_speed_mps(r) >= best.makespan_s) continue;
        const double f = objective_with(problem, routes, r, usage);
        if (f > f_limit) continue;
        routes.insert(t, r, k);
        ++evaluations;
        const std::optional<Timeline> trial = compute_timeline(problem, routes.solution());
        routes.remove(t);
        if (!trial) continue;  // the wait-for graph would have a cycle
        if (trial->makespan_s < best.makespan_s ||
            (trial->makespan_s == best.makespan_s && best.task >= 0 && f < best.objective)) {
          best = {trial->makespan_s, f, t, r, k};
        }
        if (evaluations >= limits.evaluations) break;
      }
      routes.insert(t, r0, k0);
    }
    if (best.task < 0) break;
    routes.remove(best.task);
    routes.insert(best.task, best.robot, best.position);
    timeline = compute_timeline(problem, routes.solution());
    ++evaluations;
    ++applied;
  }
  return applied;
}

}  // namespace tcf::alloc

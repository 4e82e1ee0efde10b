#include "coordinator/allocation/memetic_local_search.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <numeric>

namespace tcf::alloc::memetic {
namespace {

std::vector<int> nearest(int count, int keep, const auto& distance) {
  std::vector<std::pair<double, int>> all(count);
  for (int k = 0; k < count; ++k) all[k] = {distance(k), k};
  keep = std::min(keep, count);
  std::partial_sort(all.begin(), all.begin() + keep, all.end());  // ties: lower index
  std::vector<int> out(keep);
  for (int k = 0; k < keep; ++k) out[k] = all[k].second;
  return out;
}

}  // namespace

LocalSearch::LocalSearch(const AllocationProblem& problem, const MemeticParams& params)
    : problem_(problem),
      params_(params),
      inserter_(problem),
      uses_max_(problem.objective() == Objective::kMinMax ||
                problem.objective() == Objective::kMakespan),
      uses_sum_(problem.objective() != Objective::kMakespan) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  neighbours_.resize(n);
  start_neighbours_.resize(n);
  for (int u = 0; u < n; ++u) {
    std::vector<int> others = nearest(n, params.neighbours + 1, [&](int v) {
      return v == u ? -1.0 : problem.task_distance(u, v);
    });
    others.erase(std::remove(others.begin(), others.end(), u), others.end());
    neighbours_[u] = std::move(others);
    const auto robots = problem.allowed_robots(u);
    std::vector<int> starts = nearest(static_cast<int>(robots.size()), params.start_neighbours,
                                      [&](int k) { return problem.start_distance(robots[k], u); });
    for (int& k : starts) k = robots[k];
    start_neighbours_[u] = std::move(starts);
    all_allowed_ = all_allowed_ && static_cast<int>(robots.size()) == m;
  }
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  insertion_order_ = topological_order(problem, all);
  route_changed_.assign(m, 0);
  task_tested_.assign(n, -1);
}

void LocalSearch::refresh_top() {
  const Routes& routes = *routes_;
  for (Top& t : top_) t = {-1, -1.0};
  total_ = 0.0;
  for (int r = 0; r < routes.route_count(); ++r) {
    Top entry{r, routes.usage(r) + problem_.committed_usage(r)};  // 0 unless re-planning
    total_ += entry.usage;
    for (Top& t : top_) {  // insertion into the sorted three
      if (entry.usage > t.usage) std::swap(entry, t);
    }
  }
  for (Top& t : top_) t.usage = std::max(t.usage, 0.0);
  before_ = objective_of(problem_.objective(), total_, top_[0].usage);
  eps_ = 1e-10 * std::max(1.0, std::abs(before_));
}

bool LocalSearch::accepts(int r1, double c1, int r2, double c2) const {
  const Routes& routes = *routes_;
  const double sum_change =
      (c1 + (r2 >= 0 ? c2 : 0.0)) - (routes.usage(r1) + (r2 >= 0 ? routes.usage(r2) : 0.0));
  // u_i with committed usage (0 unless re-planning); c1, c2 are the routes' own parts.
  const double k1 = problem_.committed_usage(r1);
  const double k2 = r2 >= 0 ? problem_.committed_usage(r2) : 0.0;
  const double o1 = routes.usage(r1) + k1;
  const double o2 = r2 >= 0 ? routes.usage(r2) + k2 : 0.0;
  const double n1 = c1 + k1;
  const double n2 = r2 >= 0 ? c2 + k2 : 0.0;
  const double eps = eps_;
  if (!uses_max_) return sum_change < -eps;  // F = C: MinCost, Sum
  double other = 0.0;                        // largest usage outside the two routes
  for (const Top& t : top_) {
    if (t.route >= 0 && t.route != r1 && t.route != r2) {
      other = t.usage;
      break;
    }
  }
  const double top = std::max({other, n1, n2});
  const double after = uses_sum_ ? total_ + sum_change + top : top;
  if (after < before_ - eps) return true;
  if (after > before_ + eps) return false;
  const double pair_before = std::max(o1, o2), pair_after = std::max(n1, n2);
  if (pair_after < pair_before - eps) return true;
  if (pair_after > pair_before + eps) return false;
  return sum_change < -eps;
}

bool LocalSearch::commit(int r1, double c1, std::span<const Piece> p1, int r2, double c2,
                         std::span<const Piece> p2) {
  Routes& routes = *routes_;
  assert(std::abs(c1 - routes.assemble_cost(r1, p1)) < 1e-7 * (1.0 + c1));
  assert(r2 < 0 || std::abs(c2 - routes.assemble_cost(r2, p2)) < 1e-7 * (1.0 + c2));
  if (c1 > problem_.capacity(r1) || (r2 >= 0 && c2 > problem_.capacity(r2))) return false;
  if (!all_allowed_ && (!routes.allowed(r1, p1) || (r2 >= 0 && !routes.allowed(r2, p2)))) {
    return false;
  }
  routes.assemble(p1, buffer1_);
  if (r2 >= 0) routes.assemble(p2, buffer2_);
  const bool check =
      problem_.has_prerequisites() && !(routes.keeps_constrained_order(r1, p1) &&
                                        (r2 < 0 || routes.keeps_constrained_order(r2, p2)));
  if (check) {
    saved1_ = routes.route(r1);
    if (r2 >= 0) saved2_ = routes.route(r2);
  }
  routes.set_route(r1, buffer1_);
  if (r2 >= 0) routes.set_route(r2, buffer2_);
  if (check && !deadlock_free(problem_, routes.solution())) {
    routes.set_route(r1, saved1_);
    if (r2 >= 0) routes.set_route(r2, saved2_);
    return false;
  }
  route_changed_[r1] = ++stamp_;
  if (r2 >= 0) route_changed_[r2] = stamp_;
  ++moves_applied_;
  ++moves_this_run_;
  refresh_top();
  return true;
}

// Each move first computes the new usages with O(1) leg arithmetic (legs are symmetric, so a
// reversed segment keeps its inner cost), asks accepts(), and only then builds the pieces
// for commit(), which checks capacity, suitability and prerequisites on the real sequences.

bool LocalSearch::relocate(int ru, int a, int b, int rv, int p, bool reversed) {
  const Routes& R = *routes_;
  const int xa = R.route(ru)[a], xb = R.route(ru)[b];
  const int in = reversed ? xb : xa, out = reversed ? xa : xb;
  const int before = R.node(ru, a - 1), after = R.node(ru, b + 1);
  const int y = R.node(rv, p), z = R.node(rv, p + 1);
  const double removed = R.leg(ru, before, after) - R.leg(ru, before, xa) - R.leg(ru, xb, after);
  const Piece segment{ru, a, b, reversed};
  if (ru != rv) {
    const double inner = R.inner(ru, a, b);
    const double c1 = R.usage(ru) + removed - inner;
    const double c2 = R.usage(rv) - R.leg(rv, y, z) + R.leg(rv, y, in) + R.inner_as(rv, ru, a, b) +
                      R.leg(rv, out, z);
    if (!accepts(ru, c1, rv, c2)) return false;
    const Piece from[] = {{ru, 0, a - 1}, {ru, b + 1, R.size(ru) - 1}};
    const Piece to[] = {{rv, 0, p}, segment, {rv, p + 1, R.size(rv) - 1}};
    return commit(ru, c1, from, rv, c2, to);
  }
  const double c = R.usage(ru) + removed - R.leg(ru, y, z) + R.leg(ru, y, in) + R.leg(ru, out, z);
  if (!accepts(ru, c, -1, 0.0)) return false;
  const int last = R.size(ru) - 1;
  if (p < a) {
    const Piece pieces[] = {{ru, 0, p}, segment, {ru, p + 1, a - 1}, {ru, b + 1, last}};
    return commit(ru, c, pieces, -1, 0.0, {});
  }
  const Piece pieces[] = {{ru, 0, a - 1}, {ru, b + 1, p}, segment, {ru, p + 1, last}};
  return commit(ru, c, pieces, -1, 0.0, {});
}

bool LocalSearch::exchange(int ru, int a1, int b1, int rv, int a2, int b2, bool reversed2) {
  const Routes& R = *routes_;
  const int u1 = R.route(ru)[a1], u2 = R.route(ru)[b1];
  const int v1 = R.route(rv)[a2], v2 = R.route(rv)[b2];
  const int in2 = reversed2 ? v2 : v1, out2 = reversed2 ? v1 : v2;
  const int pu = R.node(ru, a1 - 1), nu = R.node(ru, b1 + 1);
  const int pv = R.node(rv, a2 - 1), nv = R.node(rv, b2 + 1);
  const double i1 = R.inner(ru, a1, b1), i2 = R.inner(rv, a2, b2);
  const double c1 = R.usage(ru) - R.leg(ru, pu, u1) - i1 - R.leg(ru, u2, nu) + R.leg(ru, pu, in2) +
                    R.inner_as(ru, rv, a2, b2) + R.leg(ru, out2, nu);
  const double c2 = R.usage(rv) - R.leg(rv, pv, v1) - i2 - R.leg(rv, v2, nv) + R.leg(rv, pv, u1) +
                    R.inner_as(rv, ru, a1, b1) + R.leg(rv, u2, nv);
  if (!accepts(ru, c1, rv, c2)) return false;
  const Piece to_u[] = {{ru, 0, a1 - 1}, {rv, a2, b2, reversed2}, {ru, b1 + 1, R.size(ru) - 1}};
  const Piece to_v[] = {{rv, 0, a2 - 1}, {ru, a1, b1}, {rv, b2 + 1, R.size(rv) - 1}};
  return commit(ru, c1, to_u, rv, c2, to_v);
}

// Usage for `robot` of: prefix of route r up to position k, then optionally positions
// first..last of route s (reversed or not).
double LocalSearch::prefix_then(int robot, int r, int k, int s, int first, int last,
                                bool reversed) const {
  const Routes& R = *routes_;
  const double head =
      k >= 0 ? R.inner_as(robot, r, 0, k) + R.leg(robot, R.start_node(robot), R.route(r)[0]) : 0.0;
  const int from = R.node(r, k);
  if (first > last) return head + R.leg(robot, from, R.end_node(robot));
  const int in = R.route(s)[reversed ? last : first], out = R.route(s)[reversed ? first : last];
  return head + R.leg(robot, from, in) + R.inner_as(robot, s, first, last) +
         R.leg(robot, out, R.end_node(robot));
}

bool LocalSearch::two_opt_star(int ru, int iu, int rv, int iv, bool reversing) {
  const Routes& R = *routes_;
  const int lu = R.size(ru) - 1, lv = R.size(rv) - 1;
  if (!reversing) {  // new legs u -> succ(v), v -> succ(u)
    if (iu == lu && iv == lv) return false;
    const double c1 = prefix_then(ru, ru, iu, rv, iv + 1, lv, false);
    const double c2 = prefix_then(rv, rv, iv, ru, iu + 1, lu, false);
    if (!accepts(ru, c1, rv, c2)) return false;
    const Piece to_u[] = {{ru, 0, iu}, {rv, iv + 1, lv}};
    const Piece to_v[] = {{rv, 0, iv}, {ru, iu + 1, lu}};
    return commit(ru, c1, to_u, rv, c2, to_v);
  }
  // new legs u -> v, succ(u) -> succ(v): ru = ru[..iu] + rev(rv[..iv]),
  // rv = rev(ru[iu+1..]) + rv[iv+1..]
  const double c1 = prefix_then(ru, ru, iu, rv, 0, iv, true);
  double c2;
  if (iu == lu) {
    c2 = prefix_then(rv, rv, -1, rv, iv + 1, lv, false);
  } else {
    const int head_in = R.route(ru)[lu], head_out = R.route(ru)[iu + 1];
    const int next = R.node(rv, iv + 1);
    c2 =
        R.leg(rv, R.start_node(rv), head_in) + R.inner_as(rv, ru, iu + 1, lu) +
        R.leg(rv, head_out, next) +
        (iv + 1 <= lv ? R.inner(rv, iv + 1, lv) + R.leg(rv, R.route(rv)[lv], R.end_node(rv)) : 0.0);
  }
  if (!accepts(ru, c1, rv, c2)) return false;
  const Piece to_u[] = {{ru, 0, iu}, {rv, 0, iv, true}};
  const Piece to_v[] = {{ru, iu + 1, lu, true}, {rv, iv + 1, lv}};
  return commit(ru, c1, to_u, rv, c2, to_v);
}

bool LocalSearch::two_opt(int r, int i, int j) {
  const Routes& R = *routes_;
  const int before = R.node(r, i - 1), after = R.node(r, j + 1);
  const int xi = R.route(r)[i], xj = R.route(r)[j];
  const double c = R.usage(r) - R.leg(r, before, xi) - R.leg(r, xj, after) + R.leg(r, before, xj) +
                   R.leg(r, xi, after);
  if (!accepts(r, c, -1, 0.0)) return false;
  const Piece pieces[] = {{r, 0, i - 1}, {r, i, j, true}, {r, j + 1, R.size(r) - 1}};
  return commit(r, c, pieces, -1, 0.0, {});
}

// Moves that bring u next to v (v = the task at position iv of route rv, or rv's start when
// iv = -1). Returns true after applying the first accepted one.
bool LocalSearch::improve_pair(int u, int rv, int iv) {
  const Routes& routes = *routes_;
  const int ru = routes.route_of(u), iu = routes.position_of(u);
  const int nu = routes.size(ru), nv = routes.size(rv);
  // Relocate the segment starting at u to just after v.
  const int longest = params_.max_relocate_segment;
  for (int length = 1; length <= longest && iu + length - 1 < nu; ++length) {
    const int b = iu + length - 1;
    if (ru == rv && iv >= iu - 1 && iv <= b) continue;
    if (relocate(ru, iu, b, rv, iv, false)) return true;
    if (length > 1 && relocate(ru, iu, b, rv, iv, true)) return true;
  }
  // Relocate the segment ending at u to just before v.
  if (iv >= 0) {
    for (int length = 1; length <= longest && iu - length + 1 >= 0; ++length) {
      const int a = iu - length + 1;
      if (ru == rv && iv - 1 >= a - 1 && iv - 1 <= iu) continue;
      if (relocate(ru, a, iu, rv, iv - 1, false)) return true;
    }
  }
  if (ru != rv) {
    // Exchange the segment starting at u with the one starting after v (u lands after v).
    const int longest_swap = params_.max_exchange_segment;
    for (int l1 = 1; l1 <= longest_swap && iu + l1 - 1 < nu; ++l1) {
      for (int l2 = 1; l2 <= longest_swap && iv + l2 < nv; ++l2) {
        if (exchange(ru, iu, iu + l1 - 1, rv, iv + 1, iv + l2, false)) return true;
        if (l2 > 1 && exchange(ru, iu, iu + l1 - 1, rv, iv + 1, iv + l2, true)) return true;
      }
    }
    if (two_opt_star(ru, iu, rv, iv, false)) return true;
    return two_opt_star(ru, iu, rv, iv, true);
  }
  if (iv < 0) {  // u and its own route's start: reverse the prefix up to u, or the suffix
    if (iu >= 1 && two_opt(ru, 0, iu)) return true;
    return iu < nu - 1 && two_opt(ru, iu, nu - 1);
  }
  const int i = std::min(iu, iv), j = std::max(iu, iv);
  if (j - i < 2) return false;
  if (two_opt(ru, i + 1, j)) return true;  // legs (t_i, t_j), (t_i+1, t_j+1)
  return two_opt(ru, i, j - 1);            // legs (t_i-1, t_j-1), (t_i, t_j)
}

bool LocalSearch::insert_unallocated() {
  if (routes_->allocated() == problem_.task_count()) return false;
  const bool placed = inserter_.insert_all(*routes_, insertion_order_) > 0;
  if (placed) {
    for (long& stamp : route_changed_) stamp = ++stamp_;
    refresh_top();
  }
  return placed;
}

void LocalSearch::run(Routes& routes, Rng& rng, const Hooks& hooks) {
  routes_ = &routes;
  moves_this_run_ = 0;
  refresh_top();
  insert_unallocated();
  const int n = problem_.task_count();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto interval = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(hooks.checkpoint_s));
  Clock::time_point reported_at = Clock::now();
  bool improved = true, timed_out = false;
  for (int loop = 0; improved && !timed_out && moves_this_run_ < params_.max_moves_per_search;
       ++loop) {
    improved = false;
    for (int k = n - 1; k > 0; --k) std::swap(order[k], order[uniform_int(rng, 0, k)]);
    for (int step = 0; step < n; ++step) {
      const int u = order[step];
      if ((step & 31) == 0) {
        const Clock::time_point now = Clock::now();
        if (now > hooks.deadline) {
          timed_out = true;  // the routes are admissible as they stand
          break;
        }
        if (hooks.checkpoint && now - reported_at >= interval) {
          reported_at = now;
          hooks.checkpoint(routes);
        }
      }
      if (routes.route_of(u) < 0) continue;
      const long tested = task_tested_[u];
      task_tested_[u] = stamp_;
      for (int v : neighbours_[u]) {
        const int rv = routes.route_of(v);
        if (rv < 0) continue;
        if (loop > 0 &&
            std::max(route_changed_[routes.route_of(u)], route_changed_[rv]) <= tested) {
          continue;
        }
        if (improve_pair(u, rv, routes.position_of(v))) improved = true;
      }
      for (int r : start_neighbours_[u]) {
        if (loop > 0 && std::max(route_changed_[routes.route_of(u)], route_changed_[r]) <= tested) {
          continue;
        }
        if (improve_pair(u, r, -1)) improved = true;
      }
    }
    if (!timed_out && insert_unallocated()) improved = true;
  }
  routes_ = nullptr;
}

}  // namespace tcf::alloc::memetic

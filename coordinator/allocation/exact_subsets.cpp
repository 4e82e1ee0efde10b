// Exact allocation without prerequisites (see exact.hpp): Held-Karp per robot, then a branch
// and bound over which subset each robot takes, bounded by exact subset DPs.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "coordinator/allocation/exact.hpp"

namespace tcf::alloc::detail {
namespace {

constexpr double kInfCost = std::numeric_limits<double>::infinity();
using Mask = std::uint32_t;

// Leg back to the start after `task` when routes return to start (part of u_i, eq. 3.10).
double home_leg(const AllocationProblem& p, int robot, int task) {
  return p.return_to_start() ? p.start_distance(robot, task) : 0.0;
}

// Held-Karp over the subsets of `tasks` for one robot: dp[s * k + a] is the least usage
// (eq. 3.10, without the leg home) of a route from the robot's start through exactly the
// tasks of s, ending at tasks[a]. Routes whose closed usage exceeds the capacity (eq. 3.14)
// are dropped: by the triangle inequality extending a route never lowers its closed usage.
// With `parent` the predecessor of each state is kept for reconstruction.
void held_karp(const AllocationProblem& p, int robot, const std::vector<int>& tasks,
               std::vector<double>& dp, std::vector<std::int8_t>* parent) {
  const int k = static_cast<int>(tasks.size());
  const std::size_t states = std::size_t{1} << k;
  const double cap = p.capacity(robot);
  dp.assign(states * k, kInfCost);
  if (parent) parent->assign(states * k, -1);
  for (int a = 0; a < k; ++a) {
    const double v = p.start_distance(robot, tasks[a]) + p.task_cost(tasks[a]);  // eq. 3.8
    if (v + home_leg(p, robot, tasks[a]) <= cap) dp[(std::size_t{1} << a) * k + a] = v;
  }
  for (std::size_t s = 1; s < states; ++s) {
    for (int a = 0; a < k; ++a) {
      const double v = dp[s * k + a];
      if (v == kInfCost) continue;
      for (int b = 0; b < k; ++b) {
        if (s >> b & 1) continue;
        const double w = v + p.task_distance(robot, tasks[a], tasks[b]) + p.task_cost(tasks[b]);
        if (w + home_leg(p, robot, tasks[b]) > cap) continue;
        const std::size_t slot = (s | std::size_t{1} << b) * k + b;
        if (w < dp[slot]) {
          dp[slot] = w;
          if (parent) (*parent)[slot] = static_cast<std::int8_t>(a);
        }
      }
    }
  }
}

// g[S] = u_i of robot i's best route through exactly the task set S (global mask), or
// infinity if S holds a task it may not take or no route fits its capacity. g[0] = 0.
std::vector<double> best_usage_per_subset(const AllocationProblem& p, int robot) {
  const int n = p.task_count();
  std::vector<int> tasks;
  for (int j = 0; j < n; ++j) {
    if (p.allowed(robot, j)) tasks.push_back(j);
  }
  std::vector<double> g(std::size_t{1} << n, kInfCost);
  g[0] = 0.0;
  const int k = static_cast<int>(tasks.size());
  if (k == 0) return g;
  std::vector<double> dp;
  held_karp(p, robot, tasks, dp, nullptr);
  const std::size_t states = std::size_t{1} << k;
  std::vector<Mask> global(states, 0);
  for (std::size_t s = 1; s < states; ++s) {
    global[s] = global[s & (s - 1)] | (Mask{1} << tasks[std::countr_zero(s)]);
    double best = kInfCost;
    for (int a = 0; a < k; ++a) {
      if (s >> a & 1) best = std::min(best, dp[s * k + a] + home_leg(p, robot, tasks[a]));
    }
    if (best <= p.capacity(robot)) g[global[s]] = best;
  }
  return g;
}

// The route of least usage through exactly `subset` for `robot` (same DP, with parents).
std::vector<int> best_route(const AllocationProblem& p, int robot, Mask subset) {
  std::vector<int> tasks;
  for (int j = 0; j < p.task_count(); ++j) {
    if (subset >> j & 1) tasks.push_back(j);
  }
  const int k = static_cast<int>(tasks.size());
  if (k == 0) return {};
  std::vector<double> dp;
  std::vector<std::int8_t> parent;
  held_karp(p, robot, tasks, dp, &parent);
  const std::size_t full = (std::size_t{1} << k) - 1;
  int end = -1;
  double best = kInfCost;
  for (int a = 0; a < k; ++a) {
    const double v = dp[full * k + a] + home_leg(p, robot, tasks[a]);
    if (v < best) {
      best = v;
      end = a;
    }
  }
  if (end < 0) throw std::logic_error("exact: chosen subset has no feasible route");
  std::vector<int> route;
  std::size_t s = full;
  for (int a = end; a >= 0;) {
    route.push_back(tasks[a]);
    const int previous = parent[s * k + a];
    s &= ~(std::size_t{1} << a);
    a = previous;
  }
  std::reverse(route.begin(), route.end());
  return route;
}

class SubsetSearch {
 public:
  explicit SubsetSearch(const AllocationProblem& p)
      : p_(p), n_(p.task_count()), m_(p.robot_count()), objective_(p.objective()) {
    for (int i = 0; i < m_; ++i) {
      g_.push_back(best_usage_per_subset(p, i));
      Mask allowed = 0;
      for (int j = 0; j < n_; ++j) allowed |= p.allowed(i, j) ? Mask{1} << j : 0;
      allowed_.push_back(allowed);
    }
    // sum_[k][U], max_[k][U]: least sum and least max of usages when robots k..M-1 take
    // exactly U (k >= 1); exact lower bounds for the branch and bound below.
    sum_.resize(m_);
    max_.resize(m_);
    if (m_ >= 2) {
      sum_[m_ - 1] = g_[m_ - 1];
      max_[m_ - 1] = g_[m_ - 1];
    }
    const std::size_t size = std::size_t{1} << n_;
    for (int k = m_ - 2; k >= 1; --k) {
      sum_[k].assign(size, kInfCost);
      max_[k].assign(size, kInfCost);
      for (std::size_t u = 0; u < size; ++u) {
        const Mask a = static_cast<Mask>(u) & allowed_[k];
        double s = kInfCost, x = kInfCost;
        for (Mask t = a;; t = (t - 1) & a) {
          const double gt = g_[k][t];
          if (gt < kInfCost) {
            const Mask rest = static_cast<Mask>(u) ^ t;
            s = std::min(s, gt + sum_[k + 1][rest]);
            x = std::min(x, std::max(gt, max_[k + 1][rest]));
          }
          if (t == 0) break;
        }
        sum_[k][u] = s;
        max_[k][u] = x;
      }
    }
  }

  Solution run() {
    Mask possible = 0;  // tasks some robot can do alone
    for (int j = 0; j < n_; ++j) {
      for (int i = 0; i < m_; ++i) {
        if (g_[i][Mask{1} << j] < kInfCost) possible |= Mask{1} << j;
      }
    }
    for (Mask target : targets(possible)) search(0, target, 0.0, 0.0);
    Solution solution;
    solution.sequences.assign(m_, {});
    for (int i = 0; i < m_; ++i) solution.sequences[i] = best_route(p_, i, best_choice_[i]);
    evaluate(p_, solution);
    return solution;
  }

 private:
  // The task sets to allocate: `possible` if robots can share it out, else every feasible
  // set of the largest size (thesis order: more allocated tasks first).
  std::vector<Mask> targets(Mask possible) const {
    if (feasible_at_root(possible)) return {possible};
    std::vector<char> feasible(std::size_t{1} << n_, 0);  // robots 0..M-1 can take U
    for (std::size_t u = 0; u < feasible.size(); ++u) feasible[u] = feasible_at_root(u);
    int best = -1;
    std::vector<Mask> out;
    for (std::size_t u = 0; u < feasible.size(); ++u) {
      if (!feasible[u] || (u & ~static_cast<std::size_t>(possible))) continue;
      const int count = std::popcount(u);
      if (count > best) out.clear(), best = count;
      if (count == best) out.push_back(static_cast<Mask>(u));
    }
    return out;
  }

  bool feasible_at_root(std::size_t u) const {
    if (m_ == 1) return g_[0][u] < kInfCost;
    const Mask a = static_cast<Mask>(u) & allowed_[0];
    for (Mask t = a;; t = (t - 1) & a) {
      if (g_[0][t] < kInfCost && max_[1][static_cast<Mask>(u) ^ t] < kInfCost) return true;
      if (t == 0) break;
    }
    return false;
  }

  bool beats_best(double bound) const {
    return best_ == kInfCost || bound < best_ - 1e-9 * std::max(1.0, std::abs(best_));
  }

  // Robots k.. take exactly `u`; robots before took usages summing to `sum`, max `mx`.
  void search(int k, Mask u, double sum, double mx) {
    if (k == m_ - 1) {
      const double v = g_[k][u];
      if (v == kInfCost) return;
      const double f = objective_of(objective_, sum + v, std::max(mx, v));
      if (beats_best(f)) {
        best_ = f;
        choice_[k] = u;
        best_choice_ = choice_;
      }
      return;
    }
    if (k == m_ - 2) {  // the last robot takes the rest: every split is evaluated exactly
      const Mask a = u & allowed_[k];
      for (Mask t = a;; t = (t - 1) & a) {
        const double gt = g_[k][t], last = g_[k + 1][u ^ t];
        if (gt < kInfCost && last < kInfCost) {
          const double f = objective_of(objective_, sum + gt + last, std::max({mx, gt, last}));
          if (beats_best(f)) {
            best_ = f;
            choice_[k] = t;
            choice_[k + 1] = u ^ t;
            best_choice_ = choice_;
          }
        }
        if (t == 0) break;
      }
      return;
    }
    struct Candidate {
      double bound;
      Mask subset;
    };
    std::vector<Candidate> candidates;
    const Mask a = u & allowed_[k];
    for (Mask t = a;; t = (t - 1) & a) {
      const double gt = g_[k][t];
      const Mask rest = u ^ t;
      if (gt < kInfCost && sum_[k + 1][rest] < kInfCost) {
        const double bound = objective_of(objective_, sum + gt + sum_[k + 1][rest],
                                          std::max({mx, gt, max_[k + 1][rest]}));
        if (beats_best(bound)) candidates.push_back({bound, t});
      }
      if (t == 0) break;
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& x, const Candidate& y) { return x.bound < y.bound; });
    for (const Candidate& c : candidates) {
      if (!beats_best(c.bound)) break;
      choice_[k] = c.subset;
      const double gt = g_[k][c.subset];
      search(k + 1, u ^ c.subset, sum + gt, std::max(mx, gt));
    }
  }

  const AllocationProblem& p_;
  int n_;
  int m_;
  Objective objective_;
  std::vector<std::vector<double>> g_;
  std::vector<Mask> allowed_;
  std::vector<std::vector<double>> sum_;
  std::vector<std::vector<double>> max_;
  double best_ = kInfCost;
  std::vector<Mask> choice_ = std::vector<Mask>(m_, 0);
  std::vector<Mask> best_choice_ = std::vector<Mask>(m_, 0);
};

}  // namespace

Solution exact_by_subsets(const AllocationProblem& problem) {
  if (problem.has_prerequisites()) {
    throw std::logic_error("exact_by_subsets: the problem has prerequisites");
  }
  if (problem.task_count() > 30) throw std::logic_error("exact_by_subsets: too many tasks");
  return SubsetSearch(problem).run();
}

}  // namespace tcf::alloc::detail

// Exact allocation with prerequisites (see exact.hpp). An allocation is deadlock-free exactly
// when its tasks can be listed so that every task comes after its sequence predecessor and
// its prerequisites (a topological order of the wait-for graph). So the search builds all
// routes at once, appending to some robot a task whose prerequisites are all done; that
// enumerates exactly the admissible, deadlock-free allocations. Two appends to different
// robots that do not depend on each other commute, so after appending to robot k the next
// append may go to a lower robot only if it needs the task just appended (a canonical order).
// States (done set, last task per robot, last robot) reached with usages no better than a
// stored visit are pruned (dominance), and a lower bound on the remaining cost prunes the rest.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/core/error.hpp"
#include "coordinator/allocation/exact.hpp"
#include "coordinator/allocation/greedy.hpp"

namespace tcf::alloc::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Mask = std::uint32_t;

class ConstructionSearch {
 public:
  ConstructionSearch(const AllocationProblem& p, long max_states)
      : p_(p),
        n_(p.task_count()),
        m_(p.robot_count()),
        max_states_(max_states),
        prerequisites_(n_, 0),
        min_add_(n_, kInf),
        last_(m_, -1),
        open_(m_, 0.0),
        routes_(m_) {
    for (int j = 0; j < n_; ++j) {
      for (int q : p.prerequisites(j)) prerequisites_[j] |= Mask{1} << q;
      // Least cost any append of j can add: cheapest way in plus its task cost (eq. 3.8).
      double in = kInf;
      for (int i : p.allowed_robots(j)) in = std::min(in, p.start_distance(i, j));
      for (int q = 0; q < n_; ++q) {
        if (q != j) in = std::min(in, p.task_distance(q, j));
      }
      if (!p.allowed_robots(j).empty()) {
        min_add_[j] = in + p.task_cost(j);
        // Some robot can do j alone, with its prerequisites' chain left aside: an upper
        // bound on what can ever be allocated.
        allocatable_ |= Mask{1} << j;
      }
    }
    // The greedy allocation is admissible and deadlock-free: the first incumbent.
    best_ = greedy_allocate(p);
    best_count_ = best_.eval.allocated;
    best_value_ = best_.eval.objective;
  }

  Solution run() {
    descend(0, -1);
    evaluate(p_, best_);
    return best_;
  }

 private:
  double closed_usage(int i) const {
    return open_[i] +
           (p_.return_to_start() && last_[i] >= 0 ? p_.start_distance(i, last_[i]) : 0.0);
  }

  bool improves(int count, double value) const {
    if (count != best_count_) return count > best_count_;
    return value < best_value_ - 1e-9 * std::max(1.0, std::abs(best_value_));
  }

  // The current partial allocation, as a candidate answer (unfinished tasks unallocated).
  void consider(int count) {
    double sum = 0.0, mx = 0.0;
    for (int i = 0; i < m_; ++i) {
      const double u = closed_usage(i);
      sum += u;
      mx = std::max(mx, u);
    }
    const double value = objective_of(p_.objective(), sum, mx);
    if (!improves(count, value)) return;
    best_count_ = count;
    best_value_ = value;
    best_.sequences = routes_;
  }

  // Lower bound on F over completions that allocate every allocatable task left.
  double lower_bound() const {
    double open_sum = 0.0, closed_sum = 0.0, mx = 0.0;
    for (int i = 0; i < m_; ++i) {
      open_sum += open_[i];
      closed_sum += closed_usage(i);
      mx = std::max(mx, closed_usage(i));  // a closed usage never drops as a route grows
    }
    for (Mask rest = allocatable_ & ~done_; rest; rest &= rest - 1) {
      open_sum += min_add_[std::countr_zero(rest)];
    }
    const double sum = std::max(open_sum, closed_sum);
    return objective_of(p_.objective(), sum, std::max(mx, sum / m_));
  }

  // True if a stored visit of this state had usages no greater than now (dominance).
  bool dominated(int last_robot) {
    std::string key(sizeof(Mask) + m_ + 1, '\0');
    for (int b = 0; b < 4; ++b) key[b] = static_cast<char>(done_ >> (8 * b) & 0xff);
    for (int i = 0; i < m_; ++i) key[4 + i] = static_cast<char>(last_[i] + 1);
    key[4 + m_] = static_cast<char>(last_robot + 1);
    auto& seen = memo_[key];
    for (const auto& usage : seen) {
      bool all_le = true;
      for (int i = 0; i < m_ && all_le; ++i) all_le = usage[i] <= open_[i] + 1e-12;
      if (all_le) return true;
    }
    seen.push_back(open_);
    if (++stored_ > max_states_) {
      throw InputError("exact: the prerequisite search stored more than " +
                       std::to_string(max_states_) + " states (" + std::to_string(n_) + " tasks, " +
                       std::to_string(m_) +
                       " robots); the instance is too large, use --algorithm memetic");
    }
    return false;
  }

  void descend(int count, int last_robot) {
    consider(count);
    const int reachable = count + std::popcount(allocatable_ & ~done_);
    if (reachable < best_count_) return;
    if (reachable == best_count_ && !improves(reachable, lower_bound())) return;
    if (dominated(last_robot)) return;
    struct Step {
      double added;
      int robot;
      int task;
    };
    std::vector<Step> steps;
    const int previous_task = last_robot >= 0 ? last_[last_robot] : -1;
    for (int t = 0; t < n_; ++t) {
      if ((done_ >> t & 1) || (prerequisites_[t] & ~done_)) continue;  // eq. 3.16
      for (int i : p_.allowed_robots(t)) {                             // eq. 3.15
        // Canonical order: a lower robot only for a task that needs the previous append.
        if (i < last_robot && !(prerequisites_[t] >> previous_task & 1)) continue;
        const double added = p_.leg_distance(i, last_[i], t) + p_.task_cost(t);
        const double home = p_.return_to_start() ? p_.start_distance(i, t) : 0.0;
        if (open_[i] + added + home > p_.capacity(i)) continue;  // eq. 3.14
        steps.push_back({added, i, t});
      }
    }
    std::stable_sort(steps.begin(), steps.end(),
                     [](const Step& a, const Step& b) { return a.added < b.added; });
    for (const Step& s : steps) {
      const int saved_last = last_[s.robot];
      const double saved_open = open_[s.robot];
      last_[s.robot] = s.task;
      open_[s.robot] += s.added;
      routes_[s.robot].push_back(s.task);
      done_ |= Mask{1} << s.task;
      descend(count + 1, s.robot);
      done_ &= ~(Mask{1} << s.task);
      routes_[s.robot].pop_back();
      open_[s.robot] = saved_open;
      last_[s.robot] = saved_last;
    }
  }

  const AllocationProblem& p_;
  int n_;
  int m_;
  long max_states_;
  std::vector<Mask> prerequisites_;
  std::vector<double> min_add_;
  Mask allocatable_ = 0;
  // Current partial allocation.
  Mask done_ = 0;
  std::vector<int> last_;
  std::vector<double> open_;  // usage so far, without the leg home
  std::vector<std::vector<int>> routes_;
  // Incumbent.
  Solution best_;
  int best_count_ = 0;
  double best_value_ = kInf;
  std::unordered_map<std::string, std::vector<std::vector<double>>> memo_;
  long stored_ = 0;
};

}  // namespace

Solution exact_by_construction(const AllocationProblem& problem, long max_states) {
  if (problem.task_count() > 30) throw std::logic_error("exact_by_construction: too many tasks");
  return ConstructionSearch(problem, max_states).run();
}

}  // namespace tcf::alloc::detail

#pragma once
// Working form of an allocation for the memetic search: the task sequences (kept as a
// Solution, so the foundation's checks such as deadlock_free() apply to it directly), each
// task's route and position, and per-route prefix costs, so that the usage u_i (eq. 3.10) of
// any route assembled from pieces of the current routes costs O(pieces) to compute.
#include <span>
#include <vector>

#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc::memetic {

/// Positions first..last of a route, in order or reversed; empty when first > last.
struct Piece {
  int route = 0;
  int first = 0;
  int last = -1;
  bool reversed = false;
};

class Routes {
 public:
  explicit Routes(const AllocationProblem& problem);

  /// Replaces every sequence and recomputes all caches.
  void assign(const std::vector<std::vector<int>>& sequences);

  const AllocationProblem& problem() const { return problem_; }
  int route_count() const { return static_cast<int>(solution_.sequences.size()); }
  const std::vector<int>& route(int r) const { return solution_.sequences[r]; }
  int size(int r) const { return static_cast<int>(solution_.sequences[r].size()); }
  /// Route (= robot index) holding `task`, or -1 if it is unallocated.
  int route_of(int task) const { return route_of_[task]; }
  int position_of(int task) const { return position_of_[task]; }
  /// u_i of route r (eq. 3.10).
  double usage(int r) const { return usage_[r]; }
  /// Node ids: tasks 0..N-1; N + r is robot r's start; a route ends at its start when
  /// routes return to start, else at N + M, a node at distance 0 from everything.
  int start_node(int r) const { return task_count_ + r; }
  int end_node(int r) const { return return_ ? task_count_ + r : task_count_ + route_count(); }
  /// The node at position k of route r: its start for k < 0, its end for k >= size.
  int node(int r, int k) const {
    return k < 0 ? start_node(r) : (k >= size(r) ? end_node(r) : solution_.sequences[r][k]);
  }
  /// Leg length between two nodes (eq. 3.9) as robot `robot` travels it (its distance
  /// class: with obstacles an aerial and a ground robot have different legs), one lookup.
  double leg(int robot, int from, int to) const {
    return legs_[problem_.robot_class(robot)][from * width_ + to];
  }
  /// Legs and task costs inside positions a..b of route r (0 when a > b).
  double inner(int r, int a, int b) const {
    if (a > b) return 0.0;
    return prefix_[r][b] - prefix_[r][a] + problem_.task_cost(solution_.sequences[r][a]);
  }
  /// inner(r, a, b) as robot `robot` would travel it (a segment moving to another route).
  double inner_as(int robot, int r, int a, int b) const {
    const int cls = problem_.robot_class(robot);
    if (cls == problem_.robot_class(r)) return inner(r, a, b);
    if (a > b) return 0.0;
    const std::vector<double>& prefix = class_prefix_[cls][r];
    return prefix[b] - prefix[a] + problem_.task_cost(solution_.sequences[r][a]);
  }
  /// u_i of a route for `robot` made of `pieces` of the current routes, in order.
  double assemble_cost(int robot, std::span<const Piece> pieces) const;
  /// Writes the task sequence made of `pieces` into `out`.
  void assemble(std::span<const Piece> pieces, std::vector<int>& out) const;
  /// True if every task in the pieces may be done by `robot` (eq. 3.15, only_robots).
  bool allowed(int robot, std::span<const Piece> pieces) const;

  /// True if the task has prerequisites or dependants (eq. 3.16), i.e. takes part in the
  /// wait-for graph beyond its own route's order.
  /// Constrained tasks among positions a..b of route r (0 when a > b).
  int constrained_count(int r, int a, int b) const {
    return a > b ? 0 : constrained_before_[r][b + 1] - constrained_before_[r][a];
  }
  /// True if giving `robot` the route made of `pieces` cannot create a wait-for cycle: the
  /// pieces bring no constrained task from another route and keep the order of this route's
  /// constrained tasks. (Wait-for reachability between constrained tasks is then unchanged,
  /// and a cycle needs a prerequisite edge, hence constrained tasks.)
  bool keeps_constrained_order(int robot, std::span<const Piece> pieces) const;

  /// Sets route r's sequence and refreshes its caches.
  void set_route(int r, const std::vector<int>& sequence);
  /// Drops `task` from its route (no-op if unallocated).
  void remove(int task);
  /// Inserts `task` into route r before position k (k = size(r) appends).
  void insert(int task, int r, int k);

  /// The sequences (eval not maintained; use evaluated()).
  const Solution& solution() const { return solution_; }
  /// The sequences, evaluated.
  Solution evaluated() const;
  /// Number of allocated tasks.
  int allocated() const { return allocated_; }

 private:
  void refresh(int r);

  const AllocationProblem& problem_;
  bool return_;
  int task_count_;
  int width_;  // N + M + 1
  // Per distance class: width_ x width_ leg lengths between nodes (a robot's start node only
  // in its own class's table).
  std::vector<std::vector<double>> legs_;
  Solution solution_;
  std::vector<int> route_of_;
  std::vector<int> position_of_;
  std::vector<std::vector<double>> prefix_;  // prefix_[r][k]: start through position k
  // With several classes: [class][r][k], legs and costs of positions 0..k in that class
  // (no start leg); empty with one class.
  std::vector<std::vector<std::vector<double>>> class_prefix_;
  std::vector<char> constrained_;                     // per task
  std::vector<std::vector<int>> constrained_before_;  // [r][k]: constrained in 0..k-1
  std::vector<double> usage_;
  int allocated_ = 0;
};

}  // namespace tcf::alloc::memetic

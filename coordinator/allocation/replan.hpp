#pragma once
// Re-allocation of a running mission after robots are lost (beyond the thesis).
// The remainder is every task neither done, cancelled (excluded) nor frozen on a live robot;
// it becomes an AllocationProblem whose robots are the live ones, each starting where its
// frozen task ends (or where it is), with the capacity it has left and its usage so far
// counted in the objective (CommittedWork). Two constructions: (a) warm start, the surviving
// tails of the current plan with the orphaned tasks added by cheapest feasible insertion;
// (b) GrdTA (Algorithm 1) from scratch. Each is improved by the memetic local search (capped
// at improve_iterations applied moves) and the better one kept (thesis order: more tasks, then
// lower F; ties keep the warm start). Both are improved because the better start does not
// always end better. Last, a bounded makespan polish trades at most makespan_f_tolerance of F
// for a shorter timeline (plans of nearly equal F can differ much in makespan).
// No clock enters a decision: same request and seed, same result.
//
// return_to_start: each live robot's way home is counted back to its remainder start (its
// frozen task's location, or its position), not to its scenario start; the usage and
// capacity of the last leg are therefore approximate (off by at most the distance between
// those two points) on such scenarios.
#include <Eigen/Core>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/core/rng.hpp"
#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/problem.hpp"

namespace tcf::alloc {

/// A robot that is alive at the moment of the re-plan.
struct LiveRobot {
  int robot_id = 0;                                      ///< scenario id
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< where it is now
  double usage_m = 0.0;  ///< u_i so far, m: counts toward its capacity (eq. 3.14) and its
                         ///< usage in the objective
  int frozen_task = -1;  ///< task id it is in the middle of (travelling to it with every
                         ///< prerequisite done, or performing it): stays first in its
                         ///< sequence; -1: none
};

struct ReplanRequest {
  const Scenario* scenario = nullptr;  ///< the mission's current task set and every robot
                                       ///< (lost ones too)
  std::vector<LiveRobot> live;         ///< robots that may take tasks; lost robots are absent
  std::set<int> done;      ///< task ids done: satisfy prerequisites, never planned again
  std::set<int> excluded;  ///< task ids not to plan (cancelled); a task needing one is
                           ///< unallocatable
  /// The plan being executed: robot id -> its not-done task ids in order (lost robots
  /// included). Warm start. Done, excluded and frozen ids in it are skipped.
  std::map<int, std::vector<int>> current;
  ProblemOptions problem;  ///< objective, constraint switches, s_min (its `committed` is
                           ///< replaced by the live robots' work)
  /// Cap on the local-search moves applied to each construction (checked after each sweep
  /// over the tasks; deterministic given the Rng). 0: no local search.
  int improve_iterations = 300;
  /// After the F search, a makespan polish (replan_polish.hpp) relocates tasks to shorten the
  /// timeline while F stays within (1 + this) of its value, at most improve_iterations moves;
  /// < 0: no polish. F counts metres, not seconds or waits: plans 1 % apart in F can be 50 %
  /// apart in makespan (docs/benchmarks/replan.md).
  double makespan_f_tolerance = 0.1;
};

/// A task no live robot can take in this plan, and why.
struct Unallocatable {
  int task_id = 0;
  std::string reason;  ///< "no live robot is suitable (s_ij < s_min)", "exceeds every live
                       ///< robot's remaining capacity", "prerequisite 7 is unallocatable",
                       ///< "prerequisite 7 was cancelled", ...
};

struct ReplanResult {
  /// Every live robot id -> task ids in order, its frozen task first.
  std::map<int, std::vector<int>> sequences;
  std::vector<Unallocatable> unallocatable;  ///< ascending task id
  /// Open task ids (neither done, excluded nor frozen) whose robot differs from `current`
  /// (the lost robots' tasks included; a task now unallocatable counts if it had a robot,
  /// a task absent from `current` if it now has one), ascending.
  std::vector<int> moved;
  double objective = 0.0;  ///< F of the new plan including usage so far (eq. 3.12 / 3.26)
  /// Planned u_i of every live robot id: its usage so far, its frozen task and the rest of
  /// its new sequence (eq. 3.10), m.
  std::map<int, double> usage_m;
  double makespan_s = 0.0;  ///< timeline makespan of the remainder from now (frozen tasks
                            ///< included), s
  std::string method;       ///< which construction won: "warm-start" or "greedy"
  int improve_moves = 0;    ///< local-search moves applied to the winning construction
  int polish_moves = 0;     ///< makespan polish moves applied
  double runtime_s = 0.0;   ///< wall-clock time of replan()
};

/// Re-allocates every task that is neither done, excluded, nor frozen on a live robot.
/// Throws tcf::InputError naming the field for an inconsistent request (unknown robot or task
/// id, a live robot listed twice, a frozen task that is done, excluded or frozen twice,
/// non-finite position or usage).
ReplanResult replan(const ReplanRequest& request, Rng& rng);

}  // namespace tcf::alloc

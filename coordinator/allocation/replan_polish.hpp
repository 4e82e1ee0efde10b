#pragma once
// Makespan polish of a re-plan (replan.hpp). F (eq. 3.12 / 3.26) counts metres, not
// seconds: it sees neither robot speeds nor waits for prerequisites, and plans within 1 % of
// each other in F can differ by half in timeline makespan. A running mission is judged by when
// it ends, so after the F search this moves single tasks (relocate) to shorten the timeline
// makespan while F stays within a tolerance of where it started. Every move keeps the plan
// admissible (suitability, capacity, prerequisite order, deadlock-free). Deterministic.
#include "coordinator/allocation/memetic_routes.hpp"

namespace tcf::alloc {

struct PolishLimits {
  int moves = 300;           ///< applied moves at most
  long evaluations = 40000;  ///< timeline evaluations at most (bounds the time on big plans)
  double f_tolerance = 0.1;  ///< F may grow to (1 + f_tolerance) times its starting value
  /// Candidate places per task: next to this many nearest tasks, and twice as many route
  /// fronts / ends nearest to it.
  int neighbours = 12;
};

/// Relocates tasks of the robot that finishes last (and their prerequisites) to the place that
/// shortens the makespan most, until no move does or a limit is hit. Returns moves applied.
int polish_makespan(const AllocationProblem& problem, memetic::Routes& routes,
                    const PolishLimits& limits);

}  // namespace tcf::alloc

#pragma once
// The remainder of a running mission as an AllocationProblem (replan.hpp): the request is
// checked, every task classified (done, excluded, frozen on a live robot, open), the open
// tasks no live robot could ever take are set aside with their reason, and the rest become a
// scenario of the live robots at their remainder starts with the capacity they have left,
// their committed usage and ready times passed as CommittedWork.
#include <memory>
#include <vector>

#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/replan.hpp"

namespace tcf::alloc {

struct Remainder {
  /// Live robots in scenario order (start: remainder start, capacity: what is left) and the
  /// allocatable open tasks in scenario order, prerequisites limited to those tasks.
  Scenario scenario;
  /// The problem over `scenario`; null when no robot is live.
  std::unique_ptr<AllocationProblem> problem;
  std::vector<int> frozen;                   ///< per problem robot: its frozen task id, or -1
  std::vector<int> open;                     ///< every open task id, ascending
  std::vector<Unallocatable> unallocatable;  ///< open tasks set aside, by topological order
};

/// Checks the request (throws tcf::InputError naming the field) and builds the remainder.
Remainder build_remainder(const ReplanRequest& request);

}  // namespace tcf::alloc

#pragma once
// A mission interrupted for the re-plan benchmark: planned as the coordinator plans it, each
// robot a given share of the way through its sequence (trimmed so that every done task's
// prerequisites are done), the next task of each live robot frozen when its prerequisites are
// done, some robots lost.
#include <map>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/replan.hpp"

namespace tcf::bench {

/// Robot id -> task ids in order.
using Plan = std::map<int, std::vector<int>>;

/// GrdGenTA with the coordinator's defaults (MinMax, 1000 iterations, seed 1).
Plan coordinator_plan(const Scenario& scenario);

/// The request after `share` of every robot's sequence is done and `lost` are gone; the
/// request points at `scenario`.
alloc::ReplanRequest interrupt(const Scenario& scenario, const Plan& plan, double share,
                               const std::vector<int>& lost);

}  // namespace tcf::bench

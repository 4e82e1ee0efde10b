#pragma once
// The usage a sequence will have when executed along the motion library's task paths
// (Section 4.2), as the agent measures it (robot_agent/agent/robot_usage.hpp): planar legs
// from where the previous path ended to the next path's first goal pose, each path's planar
// length, and the non-motion part of each c_j. The allocation's eq. 3.10 instead measures
// legs between task locations (x_j, y_j); the two differ where a task's first goal pose is
// not its location (observation pose eq. 4.29, raster corner eq. 4.32), the discrepancy the
// thesis reports between Tables 6.2 and 6.3.
#include <vector>

#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/problem.hpp"

namespace tcf::mission {

/// Path-based usage of `task_ids` for robot `robot_id`, m (0 for an empty sequence).
/// Throws InputError when a task lacks the geometry its path needs. With `legs` (a world
/// with obstacles) the legs between task paths are the planned paths the agent follows, and
/// the raster and patrol paths go around the obstacles (legs->task_planner).
double path_usage(const Scenario& scenario, int robot_id, const std::vector<int>& task_ids,
                  const alloc::LegModel* legs = nullptr);

}  // namespace tcf::mission

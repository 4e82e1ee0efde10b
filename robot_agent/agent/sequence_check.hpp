#pragma once
// Validation of one r<i>/task_sequence sample, pure (no DDS call) so that libFuzzer drives
// it: addressed to this robot, plan id > 0, known task types, unique task ids, finite
// numbers.
#include <set>
#include <vector>

#include "common/core/checked.hpp"
#include "common/scenario/scenario.hpp"
#include "idl/mission.h"

namespace tcf::agent {

/// A received, validated sequence.
struct TaskSequence {
  int plan_id = 0;                   ///< > 0
  double planned_usage_m = 0.0;      ///< u_i predicted by the allocation
  bool return_to_start = false;      ///< drive back to the start after the last task
  std::vector<Task> tasks;           ///< in execution order
  std::set<int> wait_before_travel;  ///< tasks to wait for where the robot is, not at them
};

/// The sequence converted, or why it is rejected (robot `robot_id` reads it).
Checked<TaskSequence> check_sequence(const tcf_msg_TaskSequence& msg, int robot_id);

}  // namespace tcf::agent

#pragma once
// Validation of one sim/control sample, pure (no DDS call) so that libFuzzer drives it:
// a plan id > 0, a release step >= -1, no negative robot or task id, a released hold
// request count in [0, hold_request].
#include <vector>

#include "common/core/checked.hpp"
#include "idl/sim.h"

namespace tcf::sim {

/// A valid sim/control sample, converted.
struct ControlState {
  int plan_id = 0;
  long long release_step = -1;
  long hold_request = 0;
  long released_hold_request = 0;  ///< hold_request count answered by the release
  std::vector<int> lost_robots;
  std::vector<int> added_tasks;
};

/// The sample converted, or why it is rejected.
Checked<ControlState> check_control(const tcf_msg_SimControl& msg);

}  // namespace tcf::sim

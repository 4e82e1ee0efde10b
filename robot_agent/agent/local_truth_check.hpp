#pragma once
// Validation of an r<i>/truth sample before the agent uses it: a pure function, so the
// libFuzzer target tests/fuzz/fuzz_local_truth.cpp can drive it with any bytes.
#include <optional>
#include <string>

#include "idl/sim.h"

namespace tcf::agent {

/// Why `msg` cannot be the truth of robot `robot_id` (bad step, time or dt, another robot's,
/// a non-finite pose or velocity, a non-positive radius, neighbour ids not ascending or
/// the robot itself, a negative plan id); nullopt when it is valid.
std::optional<std::string> check_local_truth(const tcf_msg_LocalTruth& msg, int robot_id);

}  // namespace tcf::agent

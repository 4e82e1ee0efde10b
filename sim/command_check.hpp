#pragma once
// Validation of one <robot>/cmd_vel sample, pure (no DDS call) so that libFuzzer drives it:
// the command of the robot the reader belongs to, answering step `step` of plan `plan_id`,
// with finite numbers, a known phase and known task ids.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/core/checked.hpp"
#include "common/motion/kinematics.hpp"
#include "idl/sim.h"

namespace tcf::sim {

/// A validated command, converted from the message.
struct Command {
  motion::ControlInput input;
  int task_id = -1;
  tcf_msg_AgentPhase phase = tcf_msg_PHASE_IDLE;
  double usage_m = 0.0;
  std::vector<int> done_tasks;    ///< the robot's completed tasks so far
  std::vector<int> failed_tasks;  ///< the robot's tasks of this plan that failed so far
  bool sequence_complete = false;
  int poi_revision = 0;  ///< PoiEstimate samples the agent has written so far
};

/// What the sim expects of the commands it reads for one robot at one step.
struct CommandExpectation {
  int robot_id = 0;
  long long step = 0;
  int plan_id = 0;
  const std::set<int>* task_ids = nullptr;  ///< the mission's task ids (never null)
};

/// True for a finite command of the right robot stamped before `step`: an answer to an
/// earlier step, dropped quietly (a non-finite one is reported whatever its step).
bool is_stale(const tcf_msg_VelocityCommand& msg, const CommandExpectation& expected);

/// The command converted, or why it is rejected.
Checked<Command> check_command(const tcf_msg_VelocityCommand& msg,
                               const CommandExpectation& expected);

/// The same into `out`, reusing its lists' storage (the sim's per-step path allocates
/// nothing once warmed up); on rejection returns why, and `out` is unspecified.
std::optional<std::string> check_command_into(const tcf_msg_VelocityCommand& msg,
                                              const CommandExpectation& expected, Command* out);

}  // namespace tcf::sim

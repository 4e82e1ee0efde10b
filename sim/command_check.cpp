#include "sim/command_check.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/dds/sequence.hpp"

namespace tcf::sim {
namespace {
bool finite(const tcf_msg_VelocityCommand& msg) {
  for (const double v :
       {msg.v_forward_mps, msg.v_left_mps, msg.v_up_mps, msg.yaw_rate_radps, msg.usage_m}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}
}  // namespace

bool is_stale(const tcf_msg_VelocityCommand& msg, const CommandExpectation& expected) {
  return msg.step < expected.step && msg.robot_id == expected.robot_id && finite(msg);
}

std::optional<std::string> check_command_into(const tcf_msg_VelocityCommand& msg,
                                              const CommandExpectation& expected, Command* out) {
  const std::set<int>& task_ids = *expected.task_ids;
  if (msg.robot_id != expected.robot_id) return fmt::format("claims robot {}", msg.robot_id);
  if (msg.step > expected.step) {
    return fmt::format("stamped step {} while the sim is at {}", msg.step, expected.step);
  }
  if (msg.plan_id != expected.plan_id) {
    return fmt::format("plan {} instead of {}", msg.plan_id, expected.plan_id);
  }
  if (!finite(msg)) return std::string("non-finite control input or usage");
  if (msg.poi_revision < 0) return std::string("negative POI revision");
  if (msg.phase < tcf_msg_PHASE_IDLE || msg.phase > tcf_msg_PHASE_ACTIVE) {
    return std::string("unknown phase");
  }
  if (msg.task_id != -1 && !task_ids.contains(msg.task_id)) {
    return fmt::format("unknown task id {}", msg.task_id);
  }
  Command& cmd = *out;
  cmd.done_tasks.clear();
  for (const int32_t id : dds::view(msg.done_tasks)) {
    if (!task_ids.contains(id)) return fmt::format("unknown done task id {}", id);
    cmd.done_tasks.push_back(id);
  }
  cmd.failed_tasks.clear();
  for (const int32_t id : dds::view(msg.failed_tasks)) {
    if (!task_ids.contains(id)) return fmt::format("unknown failed task id {}", id);
    cmd.failed_tasks.push_back(id);
  }
  cmd.input.forward_mps = msg.v_forward_mps;
  cmd.input.lateral_mps = msg.v_left_mps;
  cmd.input.vertical_mps = msg.v_up_mps;
  cmd.input.yaw_rate_radps = msg.yaw_rate_radps;
  cmd.task_id = msg.task_id;
  cmd.phase = msg.phase;
  cmd.usage_m = msg.usage_m;
  cmd.sequence_complete = msg.sequence_complete;
  cmd.poi_revision = msg.poi_revision;
  return std::nullopt;
}

Checked<Command> check_command(const tcf_msg_VelocityCommand& msg,
                               const CommandExpectation& expected) {
  Command cmd;
  if (auto reason = check_command_into(msg, expected, &cmd)) return std::move(*reason);
  return cmd;
}

}  // namespace tcf::sim

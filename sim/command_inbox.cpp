#include "sim/command_inbox.hpp"

#include <cmath>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::sim {

CommandInbox::CommandInbox(const dds::Participant& participant, const Scenario& scenario) {
  for (const Task& task : scenario.tasks) task_ids_.insert(task.id);
  topics_.reserve(scenario.robots.size());
  readers_.reserve(scenario.robots.size());
  for (const Robot& robot : scenario.robots) {
    robot_ids_.push_back(robot.id);
    topics_.emplace_back(participant, topics::cmd_vel(robot.id));
    readers_.emplace_back(participant, topics_.back(), dds::qos::lockstep());
  }
  answers_.resize(scenario.robots.size());
}

std::vector<dds_entity_t> CommandInbox::conditions() const {
  std::vector<dds_entity_t> out;
  for (const auto& reader : readers_) out.push_back(reader.data_available());
  return out;
}

void CommandInbox::add_task_ids(const std::vector<int>& ids) {
  task_ids_.insert(ids.begin(), ids.end());
}

void CommandInbox::clear() {
  for (auto& answer : answers_) answer.reset();
}

std::optional<std::string> CommandInbox::validate(int index, const tcf_msg_VelocityCommand& msg,
                                                  long long step, int plan_id) const {
  if (msg.robot_id != robot_ids_[index]) {
    return fmt::format("claims robot {}", msg.robot_id);
  }
  if (msg.step > step) return fmt::format("stamped step {} while the sim is at {}", msg.step, step);
  if (msg.plan_id != plan_id) return fmt::format("plan {} instead of {}", msg.plan_id, plan_id);
  if (!finite(msg)) return "non-finite control input or usage";
  if (msg.poi_revision < 0) return "negative POI revision";
  if (msg.phase < tcf_msg_PHASE_IDLE || msg.phase > tcf_msg_PHASE_ACTIVE) return "unknown phase";
  if (msg.task_id != -1 && !task_ids_.contains(msg.task_id)) {
    return fmt::format("unknown task id {}", msg.task_id);
  }
  for (const int32_t id : dds::view(msg.done_tasks)) {
    if (!task_ids_.contains(id)) return fmt::format("unknown done task id {}", id);
  }
  for (const int32_t id : dds::view(msg.failed_tasks)) {
    if (!task_ids_.contains(id)) return fmt::format("unknown failed task id {}", id);
  }
  return std::nullopt;
}

bool CommandInbox::finite(const tcf_msg_VelocityCommand& msg) {
  for (const double v :
       {msg.v_forward_mps, msg.v_left_mps, msg.v_up_mps, msg.yaw_rate_radps, msg.usage_m}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

void CommandInbox::collect(long long step, int plan_id) {
  for (std::size_t i = 0; i < readers_.size(); ++i) collect_one(i, step, plan_id);
}

void CommandInbox::collect_one(std::size_t i, long long step, int plan_id) {
  {
    readers_[i].take_each([&](const tcf_msg_VelocityCommand& msg) {
      // A non-finite command is reported whatever its step (a stale one is dropped quietly).
      if (msg.step < step && msg.robot_id == robot_ids_[i] && finite(msg)) return;
      if (auto reason = validate(static_cast<int>(i), msg, step, plan_id)) {
        log::error("rejected command on {}: {}", readers_[i].topic_name(), *reason);
        return;
      }
      Command cmd;
      cmd.input.forward_mps = msg.v_forward_mps;
      cmd.input.lateral_mps = msg.v_left_mps;
      cmd.input.vertical_mps = msg.v_up_mps;
      cmd.input.yaw_rate_radps = msg.yaw_rate_radps;
      cmd.task_id = msg.task_id;
      cmd.phase = msg.phase;
      cmd.usage_m = msg.usage_m;
      for (const int32_t id : dds::view(msg.done_tasks)) cmd.done_tasks.push_back(id);
      for (const int32_t id : dds::view(msg.failed_tasks)) cmd.failed_tasks.push_back(id);
      cmd.sequence_complete = msg.sequence_complete;
      cmd.poi_revision = msg.poi_revision;
      answers_[i] = std::move(cmd);
    });
  }
}

}  // namespace tcf::sim

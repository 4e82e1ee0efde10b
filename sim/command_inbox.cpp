#include "sim/command_inbox.hpp"

#include <algorithm>

#include "common/dds/host_check.hpp"
#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::sim {

CommandInbox::CommandInbox(const dds::Participant& participant, const Scenario& scenario)
    : host_topic_(participant, topics::kHostCmdVel),
      host_reader_(participant, host_topic_, dds::qos::lockstep()) {
  for (const Task& task : scenario.tasks) task_ids_.insert(task.id);
  topics_.reserve(scenario.robots.size());
  readers_.reserve(scenario.robots.size());
  for (const Robot& robot : scenario.robots) {
    robot_ids_.push_back(robot.id);
    topics_.emplace_back(participant, topics::cmd_vel(robot.id));
    readers_.emplace_back(participant, topics_.back(), dds::qos::lockstep());
  }
  answers_.resize(scenario.robots.size());
  answered_.assign(scenario.robots.size(), 0);
}

std::vector<dds_entity_t> CommandInbox::readers() const {
  std::vector<dds_entity_t> out;
  for (const auto& reader : readers_) out.push_back(reader.get());
  return out;
}

void CommandInbox::add_task_ids(const std::vector<int>& ids) {
  task_ids_.insert(ids.begin(), ids.end());
}

void CommandInbox::clear() { std::fill(answered_.begin(), answered_.end(), 0); }

void CommandInbox::collect_one(std::size_t i, long long step, int plan_id) {
  readers_[i].take_each([&](const tcf_msg_VelocityCommand& msg) {
    accept(i, msg, step, plan_id, readers_[i].topic_name());
  });
}

void CommandInbox::accept(std::size_t i, const tcf_msg_VelocityCommand& msg, long long step,
                          int plan_id, const std::string& topic, int host_id) {
  const CommandExpectation expected{robot_ids_[i], step, plan_id, &task_ids_};
  if (is_stale(msg, expected)) return;
  // Checked into scratch_, so that a rejected command leaves an accepted one intact.
  if (auto reason = check_command_into(msg, expected, &scratch_)) {
    if (host_id < 0) {
      log::error("rejected command on {}: {}", topic, *reason);
    } else {
      log::error("rejected command on {} of host {}: {}", topic, host_id, *reason);
    }
    return;
  }
  std::swap(answers_[i], scratch_);
  answered_[i] = 1;
}

void CommandInbox::collect_hosts(long long step, int plan_id, const HostClaims& hosts) {
  host_reader_.take_each([&](const tcf_msg_HostCommands& msg) {
    const AgentHost* at = hosts.find(msg.host_id);
    if (at == nullptr) {
      log::error("rejected {}: no agent host {} said hello", host_reader_.topic_name(),
                 msg.host_id);
      return;
    }
    if (auto reason = dds::check_host_commands(msg, at->robot_ids)) {
      log::error("rejected {} of host {}: {}", host_reader_.topic_name(), msg.host_id, *reason);
      return;
    }
    std::size_t k = 0;
    for (const tcf_msg_VelocityCommand& command : dds::view(msg.commands)) {
      k = dds::position_from(at->robot_ids, k, command.robot_id);
      if (k == at->robot_ids.size()) break;  // cannot happen after the check
      accept(static_cast<std::size_t>(at->indices[k]), command, step, plan_id,
             host_reader_.topic_name(), msg.host_id);
    }
  });
}

}  // namespace tcf::sim

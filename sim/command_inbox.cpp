#include "sim/command_inbox.hpp"

#include <algorithm>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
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

void CommandInbox::collect(long long step, int plan_id) {
  for (std::size_t i = 0; i < readers_.size(); ++i) collect_one(i, step, plan_id);
}

void CommandInbox::collect_one(std::size_t i, long long step, int plan_id) {
  {
    readers_[i].take_each([&](const tcf_msg_VelocityCommand& msg) {
      const CommandExpectation expected{robot_ids_[i], step, plan_id, &task_ids_};
      if (is_stale(msg, expected)) return;
      // Checked into scratch_, so that a rejected command leaves an accepted one intact.
      if (auto reason = check_command_into(msg, expected, &scratch_)) {
        log::error("rejected command on {}: {}", readers_[i].topic_name(), *reason);
        return;
      }
      std::swap(answers_[i], scratch_);
      answered_[i] = 1;
    });
  }
}

}  // namespace tcf::sim

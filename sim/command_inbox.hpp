#pragma once
// The sim's side of <robot>/cmd_vel: one reader per robot, validation of every command,
// and collection of the commands that answer step k. A malformed command (wrong robot,
// step from the future, non-finite number, unknown task id, other plan) is rejected with
// a logged error and does not count as an answer.
#include <optional>
#include <set>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/scenario/scenario.hpp"
#include "sim/command_check.hpp"
#include "sim/host_claims.hpp"

namespace tcf::sim {

class CommandInbox {
 public:
  /// Readers for every robot of the scenario, in scenario order.
  CommandInbox(const dds::Participant& participant, const Scenario& scenario);

  /// The readers, one per robot in scenario order (for an ArrivalGate).
  std::vector<dds_entity_t> readers() const;

  /// Takes what robot `i`'s reader received; keeps a command stamped `step` of plan
  /// `plan_id` in the robot's slot (index in scenario order); drops stale ones; rejects the
  /// rest.
  void collect_one(std::size_t i, long long step, int plan_id);

  /// The command robot `index` sent for the step last collected; nullptr when none.
  const Command* answer(int index) const {
    return answered_[static_cast<std::size_t>(index)] ? &answers_[static_cast<std::size_t>(index)]
                                                      : nullptr;
  }
  /// The reader of sim/host_cmd_vel, where agent hosts answer for all their robots.
  dds_entity_t host_reader() const { return host_reader_.get(); }
  /// Takes every HostCommands received; of the hosts in `hosts`, keeps the commands of step
  /// `step` and plan `plan_id` in their robots' slots, as collect_one does for a robot's
  /// own reader.
  void collect_hosts(long long step, int plan_id, const HostClaims& hosts);

  /// Forgets all answers (call before waiting for the next step).
  void clear();
  /// Task ids added to the mission at run time (requests, POIs) become valid in commands.
  void add_task_ids(const std::vector<int>& ids);

 private:
  std::vector<int> robot_ids_;
  std::set<int> task_ids_;
  std::vector<dds::Topic<tcf_msg_VelocityCommand>> topics_;
  std::vector<dds::Reader<tcf_msg_VelocityCommand>> readers_;
  std::vector<Command> answers_;  // per robot; storage reused from step to step
  std::vector<char> answered_;    // per robot: answers_ holds this step's command
  Command scratch_;               // a command being checked
  dds::Topic<tcf_msg_HostCommands> host_topic_;
  dds::Reader<tcf_msg_HostCommands> host_reader_;
  // Keeps the command in slot `i` when it answers `step`; logs why when it is rejected.
  void accept(std::size_t i, const tcf_msg_VelocityCommand& msg, long long step, int plan_id,
              const std::string& topic, int host_id = -1);
};

}  // namespace tcf::sim

#pragma once
// TaskListSubscriber (Table 5.2 task_list_subscriber): receives the robot's task sequence
// TS_i from the mission planner on r<i>/task_sequence and hands out its tasks in order,
// one at a time, when the robot is available (a_i = 1). A malformed sequence (other robot,
// unknown task type, non-finite number, duplicate task id) is rejected with a logged error.
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/waitset.hpp"
#include "common/scenario/scenario.hpp"
#include "robot_agent/agent/sequence_check.hpp"

namespace tcf::agent {

class TaskListSubscriber {
 public:
  TaskListSubscriber(const dds::Participant& participant, int robot_id);

  dds_entity_t data_available() const { return reader_.data_available(); }

  /// Takes what arrived (logging what it rejects) and keeps each valid sequence by plan id;
  /// none replaces the one being executed. Cheap: the agent calls it every step.
  void poll();

  /// Blocks (polling) until the sequence of `plan_id` is here, at most `timeout_s`; it then
  /// becomes the current sequence with the cursor at its start. The plan the sim's truth
  /// names is the one adopted, not whatever arrived last.
  bool wait_for_plan(int plan_id, double timeout_s);

  /// Makes `sequence` the current one with the cursor at its start, as wait_for_plan() does
  /// when it arrives (a journaled step replayed, agent_journal.hpp).
  void adopt(const TaskSequence& sequence);

  const std::optional<TaskSequence>& sequence() const { return sequence_; }

  /// The next task of the sequence, advancing the cursor; nullopt when none is left.
  std::optional<Task> next_task();
  /// Tasks not handed out yet.
  int remaining() const;

 private:
  std::optional<TaskSequence> convert(const tcf_msg_TaskSequence& msg) const;

  int robot_id_;
  dds::Topic<tcf_msg_TaskSequence> topic_;
  dds::Reader<tcf_msg_TaskSequence> reader_;
  dds::WaitSet waitset_;  // wakes wait_for_plan
  std::optional<TaskSequence> sequence_;
  std::size_t cursor_ = 0;
  std::map<int, TaskSequence> received_;  // valid sequences not adopted yet, by plan id
};

}  // namespace tcf::agent

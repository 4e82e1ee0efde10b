#pragma once
// PoseReporter (Table 5.2 pose_reporter): reads the robot's pose S_i in RF_G from the sim's
// truth snapshots and reports the robot's state on fleet/state for the system monitor.
// A malformed snapshot (non-finite pose, missing robot, duplicate id) is rejected with a
// logged error.
#include <optional>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "robot_agent/agent/observation.hpp"

namespace tcf::agent {

/// Fields of fleet/state beyond the pose.
struct StateReport {
  double usage_m = 0.0;
  bool available = true;
  int current_task = -1;
  int tasks_done = 0;
};

class PoseReporter {
 public:
  PoseReporter(const dds::Participant& participant, int robot_id);

  dds_entity_t data_available() const { return truth_reader_.data_available(); }

  /// Takes the snapshots received; returns step after_step + 1 (the sim starts at 0) or the
  /// final snapshot, when valid; logs and drops steps further ahead.
  std::optional<Observation> poll(long long after_step);

  /// Publishes fleet/state for the observation.
  void publish_state(const Observation& observation, const StateReport& report);

 private:
  std::optional<Observation> convert(const tcf_msg_TruthSnapshot& msg) const;

  int robot_id_;
  dds::Topic<tcf_msg_TruthSnapshot> truth_topic_;
  dds::Reader<tcf_msg_TruthSnapshot> truth_reader_;
  dds::Topic<tcf_msg_RobotState> state_topic_;
  dds::Writer<tcf_msg_RobotState> state_writer_;
};

}  // namespace tcf::agent

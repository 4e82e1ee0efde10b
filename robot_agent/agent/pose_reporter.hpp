#pragma once
// PoseReporter (Table 5.2 pose_reporter): reads the robot's pose S_i in RF_G and its
// neighbourhood from the sim's r<i>/truth, and reports the robot's state on fleet/state for
// the system monitor. A malformed snapshot (non-finite pose, another robot's, duplicate id)
// is rejected with a logged error (local_truth_check.hpp).
#include <string>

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
  int no_progress_events = 0;  ///< the follower's no-progress watch fired this often
};

class PoseReporter {
 public:
  PoseReporter(const dds::Participant& participant, int robot_id);

  dds_entity_t truth_reader() const { return truth_reader_.get(); }

  /// Takes the snapshots received; returns the observation of step after_step + 1 (the sim
  /// starts at 0) or of the final snapshot, when valid, else nullptr. The observation lives
  /// in the reporter: the done and failed sets add up the changes of every step taken.
  /// Steps further ahead are logged and dropped.
  const Observation* poll(long long after_step);

  /// The same for one robot's entry of a batch its agent host took (h<host>/truth), named
  /// `topic` in the log.
  const Observation* offer(const tcf_msg_LocalTruth& msg, long long after_step,
                           const std::string& topic);

  /// A journaled step (journal_record.hpp) taken as if its snapshot had come: the
  /// observation becomes it, with its newly done and failed tasks added to the sets.
  const Observation& restore(const Observation& journaled);
  /// The observation of the last step taken (or restored).
  const Observation& observation() const { return observation_; }

  /// Publishes fleet/state for the observation when the robot's plan, availability, task or
  /// count of done tasks changed (the pose and usage of a step are in sim/truth).
  void publish_state(const Observation& observation, const StateReport& report);

 private:
  // Checks `msg` and adds it to the observation; false when it is dropped or rejected.
  bool accept(const tcf_msg_LocalTruth& msg, long long after_step, const std::string& topic);

  int robot_id_;
  Observation observation_;
  dds::Topic<tcf_msg_LocalTruth> truth_topic_;
  dds::Reader<tcf_msg_LocalTruth> truth_reader_;
  dds::Topic<tcf_msg_RobotState> state_topic_;
  dds::Writer<tcf_msg_RobotState> state_writer_;
  bool state_written_ = false;
  int last_plan_id_ = 0;
  StateReport last_state_;
};

}  // namespace tcf::agent

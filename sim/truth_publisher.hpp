#pragma once
// Publishes the ground-truth snapshot of step k on sim/truth (the motion-capture feed of
// the thesis's testbed): every robot's pose and velocity, what its agent last reported,
// the fleet's done tasks and the separation so far.
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "sim/world/world.hpp"

namespace tcf::sim {

/// What the sim last heard from a robot's agent.
struct RobotReport {
  int task_id = -1;
  tcf_msg_AgentPhase phase = tcf_msg_PHASE_IDLE;
  double usage_m = 0.0;
  bool sequence_complete = false;
  int poi_revision = 0;  ///< PoiEstimate samples the agent had written
};

/// Trajectory-log name of a phase.
const char* phase_name(tcf_msg_AgentPhase phase);

class TruthPublisher {
 public:
  explicit TruthPublisher(const dds::Participant& participant);

  /// Writes the snapshot of world.step(). `done_tasks` sorted; `finished` marks the last
  /// snapshot, with `end_reason`.
  /// `camera_frames[i]`: a camera frame of this step was published for body i (may be
  /// shorter than the bodies: false). `hold`: the sim waits at this step for a re-plan
  /// (agents do not answer it).
  void publish(const World& world, int plan_id, const std::vector<RobotReport>& reports,
               const std::vector<int>& done_tasks, const std::vector<bool>& camera_frames,
               bool finished, const std::string& end_reason, bool hold = false);

  /// Blocks until every matched reader acknowledged what was written, or `timeout_s`.
  void wait_for_acks(double timeout_s) const;

 private:
  dds::Topic<tcf_msg_TruthSnapshot> topic_;
  dds::Writer<tcf_msg_TruthSnapshot> writer_;
};

}  // namespace tcf::sim

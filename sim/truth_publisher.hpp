#pragma once
// Publishes the ground-truth snapshot of step k on sim/truth (the motion-capture feed of
// the thesis's testbed): every robot's pose and velocity, what its agent last reported,
// the fleet's done tasks and the separation so far.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/motion/neighbourhood.hpp"
#include "sim/host_claims.hpp"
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

/// Which snapshot of a step is written.
enum class SnapshotKind {
  kStep,   ///< the agents answer it with their commands
  kHold,   ///< the sim waits at this step for a re-plan; the agents do not answer it
  kFinal,  ///< the last one: the mission ended, for `end_reason`
};

/// What a sim/truth snapshot carries besides the world.
struct SnapshotContent {
  SnapshotKind kind = SnapshotKind::kStep;
  int plan_id = 0;
  std::span<const RobotReport> reports;  ///< per body
  std::span<const int> done_tasks;       ///< sorted
  /// Per body: a camera frame of this step was published for it (kStep; nullptr or shorter
  /// than the bodies: none).
  const std::vector<bool>* camera_frames = nullptr;
  std::string end_reason;  ///< kFinal: why the mission ended
};

/// What the robots' own truth (r<i>/truth, h<host>/truth) carries besides the world.
struct LocalContent {
  SnapshotKind kind = SnapshotKind::kStep;  ///< kStep or kFinal (a hold has no local truth)
  std::span<const int> newly_done;          ///< sorted
  std::span<const int> newly_failed;        ///< sorted
  std::string end_reason;                   ///< kFinal: why the mission ended
};

/// Trajectory-log name of a phase.
const char* phase_name(tcf_msg_AgentPhase phase);

class TruthPublisher {
 public:
  /// sim/truth, and r<i>/truth for every robot of the world (in body order).
  TruthPublisher(const dds::Participant& participant, const World& world);

  /// Writes the snapshot of world.step() on sim/truth.
  void publish(const World& world, const SnapshotContent& content);

  /// Writes each robot's r<i>/truth of the snapshot publish() wrote last (not a hold): its
  /// entry, the robots within kNeighbourhoodRadiusM of it, and the tasks found done and
  /// failed in the commands of the step before.
  void publish_local(const World& world, const LocalContent& content);

  /// From the next publish_local on, the robots of `host` get their truth in one
  /// h<host>/truth sample instead of their own r<i>/truth.
  void add_host(const dds::Participant& participant, const AgentHost& host);

  /// Blocks until every matched reader acknowledged what was written, or `timeout_s`.
  void wait_for_acks(double timeout_s) const;

 private:
  dds::Topic<tcf_msg_TruthSnapshot> topic_;
  dds::Writer<tcf_msg_TruthSnapshot> writer_;
  std::vector<dds::Topic<tcf_msg_LocalTruth>> local_topics_;
  std::vector<dds::Writer<tcf_msg_LocalTruth>> local_writers_;
  // Per step, reused: every robot's entry, planar positions, the neighbourhood grid.
  std::vector<tcf_msg_RobotTruth> robots_;
  std::vector<Eigen::Vector2d> planar_;
  motion::NeighbourGrid grid_;
  std::vector<int> near_;
  std::vector<tcf_msg_RobotTruth> neighbours_;
  std::vector<int32_t> done_, newly_done_, newly_failed_;
  std::vector<int32_t> lost_;  // ids of lost robots, ascending (sim/truth lost_robots)
  // Agent hosts: each one's writer and its batch, whose entries are its robots' by
  // ascending id; per body where its entry goes (host -1: its own r<i>/truth).
  struct HostWriter {
    int host_id;
    dds::Topic<tcf_msg_HostTruth> topic;
    dds::Writer<tcf_msg_HostTruth> writer;
    std::vector<tcf_msg_LocalTruth> batch;  // per step, reused
  };
  struct BatchSlot {
    int host = -1;
    int entry = 0;
  };
  std::vector<std::unique_ptr<HostWriter>> hosts_;
  std::vector<BatchSlot> batch_slot_;
  // Per body, reused: the neighbours of a hosted robot stay until its host's batch is written.
  std::vector<std::vector<tcf_msg_RobotTruth>> host_neighbours_;
  int plan_id_ = 0;            // of the last publish()
  bool ids_ascending_ = true;  // the scenario lists its robots by ascending id
};

}  // namespace tcf::sim

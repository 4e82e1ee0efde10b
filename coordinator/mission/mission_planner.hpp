#pragma once
// MissionPlanner (Table 5.1 mission_planner): runs the allocation library on the scenario,
// publishes each robot's task sequence TS_i on r<i>/task_sequence (latched, so an agent
// that starts later still gets it) and the mission's status on mission/status.
#include <map>
#include <string>
#include <vector>

#include "common/core/rng.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/allocator.hpp"

namespace tcf::mission {

/// Counts for mission/status.
struct MissionProgress {
  tcf_msg_MissionState state = tcf_msg_MISSION_ALLOCATING;
  int tasks_done = 0;
  std::string reason;  ///< why the mission ended
};

class MissionPlanner {
 public:
  MissionPlanner(const dds::Participant& participant, const Scenario& scenario,
                 const alloc::AllocatorOptions& options, int plan_id);

  /// Allocates (Chapter 3); throws InputError for bad options.
  const alloc::AllocationResult& allocate(Rng& rng);

  /// Publishes every robot's sequence (empty ones too), then MISSION_RUNNING.
  void publish_sequences();

  /// Publishes mission/status.
  void publish_status(const MissionProgress& progress);

  /// Publishes TASK_FAILED for a task that can no longer be done (its robot is lost or a
  /// prerequisite failed), so that agents waiting for it move on.
  void publish_failed(int task_id, int robot_id);

  const alloc::AllocationResult& result() const { return result_; }
  /// Robot id -> task ids in order.
  std::map<int, std::vector<int>> sequences() const;
  int plan_id() const { return plan_id_; }

 private:
  const Scenario& scenario_;
  alloc::AllocatorOptions options_;
  int plan_id_;
  alloc::AllocationResult result_;
  std::vector<dds::Topic<tcf_msg_TaskSequence>> sequence_topics_;  // scenario robot order
  std::vector<dds::Writer<tcf_msg_TaskSequence>> sequence_writers_;
  dds::Topic<tcf_msg_MissionStatus> status_topic_;
  dds::Writer<tcf_msg_MissionStatus> status_writer_;
  dds::Topic<tcf_msg_TaskStatus> task_status_topic_;
  dds::Writer<tcf_msg_TaskStatus> task_status_writer_;
};

}  // namespace tcf::mission

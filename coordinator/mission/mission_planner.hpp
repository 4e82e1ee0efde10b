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
  long long step = 0;  ///< newest truth step (recordings stamp the status with it)
};

class MissionPlanner {
 public:
  MissionPlanner(const dds::Participant& participant, const Scenario& scenario,
                 const alloc::AllocatorOptions& options, int plan_id);

  /// Allocates (Chapter 3); throws InputError for bad options.
  const alloc::AllocationResult& allocate(Rng& rng);

  /// Publishes every robot's sequence of the first plan (empty ones too), then
  /// MISSION_RUNNING.
  void publish_sequences();

  /// Publishes a re-plan: `sequences` of every live robot (task ids in the scenario, which
  /// may have grown) under `plan_id`, which becomes the current plan.
  /// `step`: the step the plan takes effect at (0: the first, else the re-plan's hold).
  void publish_plan(int plan_id, const std::map<int, std::vector<int>>& sequences,
                    const std::map<int, double>& planned_usage_m, long long step);

  /// Publishes mission/status.
  void publish_status(const MissionProgress& progress);

  /// Publishes a task's state on behalf of the coordinator (a cancelled task).
  void publish_task_state(int task_id, int robot_id, tcf_msg_TaskState state, long long step);

  const alloc::AllocationResult& result() const { return result_; }
  /// The first plan's allocation, as journaled (a restarted coordinator does not allocate).
  void set_result(const alloc::AllocationResult& result) { result_ = result; }
  /// Robot id -> task ids in order.
  std::map<int, std::vector<int>> sequences() const;
  int plan_id() const { return plan_id_; }
  /// The plan id the next publish_plan() should use after a restart (resume).
  void set_plan_id(int plan_id) { plan_id_ = plan_id; }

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

#include "dashboard/dds/convert.hpp"

#include "common/dds/sequence.hpp"

namespace tcf::dash {
namespace {

Pose pose(const tcf_msg_Pose& p) { return {p.x, p.y, p.z, p.yaw}; }

std::vector<int> ints(const dds_sequence_long& seq) {
  const auto v = dds::view(seq);
  return {v.begin(), v.end()};
}

TaskState task_state(tcf_msg_TaskState s) {
  switch (s) {
    case tcf_msg_TASK_ASSIGNED:
      return TaskState::kAssigned;
    case tcf_msg_TASK_TRAVELLING:
      return TaskState::kTravelling;
    case tcf_msg_TASK_WAITING:
      return TaskState::kWaiting;
    case tcf_msg_TASK_ACTIVE:
      return TaskState::kActive;
    case tcf_msg_TASK_DONE:
      return TaskState::kDone;
    case tcf_msg_TASK_FAILED:
      return TaskState::kFailed;
    case tcf_msg_TASK_CANCELLED:
      return TaskState::kCancelled;
  }
  return TaskState::kAssigned;
}

MissionState mission_state(tcf_msg_MissionState s) {
  switch (s) {
    case tcf_msg_MISSION_ALLOCATING:
      return MissionState::kAllocating;
    case tcf_msg_MISSION_RUNNING:
      return MissionState::kRunning;
    case tcf_msg_MISSION_FINISHED:
      return MissionState::kFinished;
    case tcf_msg_MISSION_ABORTED:
      return MissionState::kAborted;
  }
  return MissionState::kAllocating;
}

AgentPhase phase(tcf_msg_AgentPhase p) {
  switch (p) {
    case tcf_msg_PHASE_IDLE:
      return AgentPhase::kIdle;
    case tcf_msg_PHASE_TRAVELLING:
      return AgentPhase::kTravelling;
    case tcf_msg_PHASE_WAITING:
      return AgentPhase::kWaiting;
    case tcf_msg_PHASE_ACTIVE:
      return AgentPhase::kActive;
  }
  return AgentPhase::kIdle;
}

TaskGeometry geometry(const tcf_msg_TaskGeometry& g) {
  TaskGeometry out;
  if (g.has_height) out.height_m = g.height_m;
  if (g.has_width) out.width_m = g.width_m;
  if (g.has_side) out.side_m = g.side_m;
  if (g.has_heading) out.heading_rad = g.heading_rad;
  if (g.has_swath) out.swath_m = g.swath_m;
  return out;
}

}  // namespace

AnnounceMsg from_dds(const tcf_msg_RobotAnnounce& m) {
  return {m.robot_id, dds::text(m.type), pose(m.start), m.capacity_m};
}

StateMsg from_dds(const tcf_msg_RobotState& m) {
  return {m.robot_id, m.plan_id,   m.step,         pose(m.pose),
          m.usage_m,  m.available, m.current_task, m.tasks_done};
}

SequenceMsg from_dds(const tcf_msg_TaskSequence& m) {
  SequenceMsg out{m.robot_id, m.plan_id, m.planned_usage_m, m.return_to_start, {}};
  for (const tcf_msg_TaskSpec& t : dds::view(m.tasks)) {
    out.tasks.push_back({t.id, dds::text(t.type), t.x, t.y, t.z, t.cost_m, ints(t.prerequisites),
                         geometry(t.geometry)});
  }
  return out;
}

TaskStatusMsg from_dds(const tcf_msg_TaskStatus& m) {
  return {m.task_id,    m.robot_id,    m.plan_id, task_state(m.state),
          m.start_step, m.finish_step, m.usage_m};
}

MissionStatusMsg from_dds(const tcf_msg_MissionStatus& m) {
  return {m.plan_id,      mission_state(m.state), dds::text(m.scenario), dds::text(m.algorithm),
          m.tasks_total,  m.tasks_assigned,       m.tasks_done,          m.planned_makespan_s,
          m.total_cost_m, dds::text(m.reason)};
}

PoiEstimateMsg from_dds(const tcf_msg_PoiEstimate& m) {
  return {m.robot_id, m.tag_id, m.x, m.y, m.z, m.observations, m.step};
}

TruthMsg from_dds(const tcf_msg_TruthSnapshot& m) {
  TruthMsg out;
  out.step = m.step;
  out.time_s = m.time_s;
  out.dt_s = m.dt_s;
  out.plan_id = m.plan_id;
  for (const tcf_msg_RobotTruth& r : dds::view(m.robots)) {
    out.robots.push_back({r.robot_id, dds::text(r.type), pose(r.pose), r.radius_m, r.body_radius_m,
                          r.lost, r.task_id, phase(r.phase), r.usage_m, r.travelled_m});
  }
  out.done_tasks = ints(m.done_tasks);
  out.min_separation_m = m.min_separation_m;
  out.min_clearance_m = m.min_clearance_m;
  out.min_obstacle_clearance_m = m.min_obstacle_clearance_m;
  out.finished = m.finished;
  out.end_reason = dds::text(m.end_reason);
  return out;
}

ReplanMsg from_dds(const tcf_msg_MissionReplan& m) {
  return {m.plan_id,
          m.step,
          dds::text(m.reason),
          ints(m.tasks_moved),
          ints(m.tasks_added),
          ints(m.tasks_cancelled),
          ints(m.unallocatable),
          m.runtime_s};
}

RequestReplyMsg from_dds(const tcf_msg_TaskRequestReply& m) {
  return {dds::text(m.request_id), m.accepted, m.task_id, m.plan_id, m.robot_id, m.step,
          dds::text(m.reason)};
}

PathMsg from_dds(const tcf_msg_RobotPath& m) {
  PathMsg out{m.robot_id, m.plan_id, m.step, m.task_id, m.revision, m.found, {}};
  for (const tcf_msg_Point2& p : dds::view(m.waypoints)) out.waypoints.push_back({p.x, p.y});
  return out;
}

}  // namespace tcf::dash

#include "dashboard/dds/message_cdr.hpp"

#include <vector>

#include "common/dds/topic_names.hpp"
#include "dashboard/dds/cdr.hpp"
#include "dashboard/dds/online_samples.hpp"

namespace tcf::dash {
namespace {

// The C structs borrow the message's strings and vectors (nothing is allocated or freed):
// they live only until the sample is serialised.
char* text(const std::string& s) { return const_cast<char*>(s.c_str()); }

dds_sequence_long ints(const std::vector<int>& v) {
  dds_sequence_long s{};
  s._maximum = s._length = static_cast<std::uint32_t>(v.size());
  s._buffer = const_cast<int*>(v.data());
  return s;
}

template <class Seq, class T>
Seq seq(std::vector<T>& v) {
  Seq s{};
  s._maximum = s._length = static_cast<std::uint32_t>(v.size());
  s._buffer = v.data();
  return s;
}

tcf_msg_Pose pose(const Pose& p) { return {p.x, p.y, p.z, 0.0, 0.0, p.yaw_rad}; }

template <class T>
RawSample sample(std::string topic, const T& s, long long step) {
  return {std::move(topic), type_name<T>(), to_cdr(s), step};
}

RawSample raw(const AnnounceMsg& m) {
  tcf_msg_RobotAnnounce s{};
  s.robot_id = m.robot_id;
  s.type = text(m.type);
  s.start = pose(m.start);
  s.capacity_m = m.capacity_m;
  return sample(topics::kAnnounce, s, 0);  // robots announce before the first step
}

RawSample raw(const StateMsg& m) {
  tcf_msg_RobotState s{};
  s.robot_id = m.robot_id;
  s.plan_id = m.plan_id;
  s.step = m.step;
  s.pose = pose(m.pose);
  s.usage_m = m.usage_m;
  s.available = m.available;
  s.current_task = m.current_task;
  s.tasks_done = m.tasks_done;
  return sample(topics::kState, s, m.step);
}

tcf_msg_TaskGeometry geometry(const TaskGeometry& g) {
  tcf_msg_TaskGeometry out{};
  out.has_height = g.height_m.has_value();
  out.height_m = g.height_m.value_or(0.0);
  out.has_width = g.width_m.has_value();
  out.width_m = g.width_m.value_or(0.0);
  out.has_side = g.side_m.has_value();
  out.side_m = g.side_m.value_or(0.0);
  out.has_heading = g.heading_rad.has_value();
  out.heading_rad = g.heading_rad.value_or(0.0);
  out.has_swath = g.swath_m.has_value();
  out.swath_m = g.swath_m.value_or(0.0);
  return out;
}

RawSample raw(const SequenceMsg& m) {
  std::vector<tcf_msg_TaskSpec> tasks;
  for (const TaskSpecMsg& t : m.tasks) {
    tcf_msg_TaskSpec spec{};
    spec.id = t.id;
    spec.type = text(t.type);
    spec.x = t.x;
    spec.y = t.y;
    spec.z = t.z;
    spec.cost_m = t.cost_m;
    spec.prerequisites = ints(t.prerequisites);
    spec.geometry = geometry(t.geometry);
    tasks.push_back(spec);
  }
  tcf_msg_TaskSequence s{};
  s.robot_id = m.robot_id;
  s.plan_id = m.plan_id;
  s.planned_usage_m = m.planned_usage_m;
  s.return_to_start = m.return_to_start;
  s.tasks = seq<dds_sequence_tcf_msg_TaskSpec>(tasks);
  return sample(topics::task_sequence(m.robot_id), s, -1);
}

RawSample raw(const TaskStatusMsg& m) {
  tcf_msg_TaskStatus s{};
  s.task_id = m.task_id;
  s.robot_id = m.robot_id;
  s.plan_id = m.plan_id;
  s.state = static_cast<tcf_msg_TaskState>(m.state);  // the same order as the IDL's
  s.start_step = m.start_step;
  s.finish_step = m.finish_step;
  s.usage_m = m.usage_m;
  return sample(topics::kTaskStatus, s, -1);
}

RawSample raw(const MissionStatusMsg& m) {
  tcf_msg_MissionStatus s{};
  s.plan_id = m.plan_id;
  s.state = static_cast<tcf_msg_MissionState>(m.state);
  s.scenario = text(m.scenario);
  s.algorithm = text(m.algorithm);
  s.tasks_total = m.tasks_total;
  s.tasks_assigned = m.tasks_assigned;
  s.tasks_done = m.tasks_done;
  s.planned_makespan_s = m.planned_makespan_s;
  s.total_cost_m = m.total_cost_m;
  s.reason = text(m.reason);
  return sample(topics::kMissionStatus, s, -1);
}

RawSample raw(const PoiEstimateMsg& m) {
  tcf_msg_PoiEstimate s{};
  s.robot_id = m.robot_id;
  s.tag_id = m.tag_id;
  s.x = m.x;
  s.y = m.y;
  s.z = m.z;
  s.observations = m.observations;
  s.step = m.step;
  s.revision = 1;
  return sample(topics::kPoiEstimates, s, m.step);
}

RawSample raw(const TruthMsg& m) {
  std::vector<tcf_msg_RobotTruth> robots;
  for (const RobotTruthMsg& r : m.robots) {
    tcf_msg_RobotTruth t{};
    t.robot_id = r.robot_id;
    t.type = text(r.type);
    t.pose = pose(r.pose);
    t.radius_m = r.radius_m;
    t.body_radius_m = r.body_radius_m;
    t.lost = r.lost;
    t.task_id = r.task_id;
    t.phase = static_cast<tcf_msg_AgentPhase>(r.phase);
    t.usage_m = r.usage_m;
    t.travelled_m = r.travelled_m;
    robots.push_back(t);
  }
  tcf_msg_TruthSnapshot s{};
  s.step = m.step;
  s.time_s = m.time_s;
  s.dt_s = m.dt_s;
  s.plan_id = m.plan_id;
  s.robots = seq<dds_sequence_tcf_msg_RobotTruth>(robots);
  s.done_tasks = ints(m.done_tasks);
  s.min_separation_m = m.min_separation_m;
  s.min_clearance_m = m.min_clearance_m;
  s.min_obstacle_clearance_m = m.min_obstacle_clearance_m;
  s.finished = m.finished;
  s.end_reason = text(m.end_reason);
  return sample(topics::kTruth, s, m.step);
}

RawSample raw(const ReplanMsg& m) {
  ReplanSample s{};
  s.plan_id = m.plan_id;
  s.step = m.step;
  s.reason = text(m.reason);
  s.tasks_moved = ints(m.tasks_moved);
  s.tasks_added = ints(m.tasks_added);
  s.tasks_cancelled = ints(m.tasks_cancelled);
  s.unallocatable = ints(m.unallocatable);
  s.runtime_s = m.runtime_s;
  return sample(topics::kReplan, s, m.step);
}

RawSample raw(const RequestReplyMsg& m) {
  RequestReplySample s{};
  s.request_id = text(m.request_id);
  s.accepted = m.accepted;
  s.task_id = m.task_id;
  s.plan_id = m.plan_id;
  s.robot_id = m.robot_id;
  s.step = m.step;
  s.reason = text(m.reason);
  return sample(topics::kTaskRequestReply, s, m.step);
}

RawSample raw(const PathMsg& m) {
  std::vector<tcf_msg_Point2> points;
  for (const auto& p : m.waypoints) points.push_back({p[0], p[1]});
  tcf_msg_RobotPath s{};
  s.robot_id = m.robot_id;
  s.plan_id = m.plan_id;
  s.step = m.step;
  s.task_id = m.task_id;
  s.revision = m.revision;
  s.found = m.found;
  s.waypoints = seq<dds_sequence_tcf_msg_Point2>(points);
  return sample(topics::kPath, s, m.step);
}

}  // namespace

RawSample raw_sample(const Message& message) {
  return std::visit([](const auto& m) { return raw(m); }, message);
}

}  // namespace tcf::dash

#include "dashboard/state/tables.hpp"

#include <algorithm>

#include "dashboard/state/task_changes.hpp"

namespace tcf::dash {
namespace {

RobotRow robot_row(const RobotEntry& r, const DashboardState& state) {
  RobotRow row;
  row.id = r.id;
  row.type = r.type;
  row.pose = r.pose;
  row.current_task = r.current_task;
  row.usage_m = r.usage_m;
  row.planned_usage_m = r.planned_usage_m;
  row.available = r.available;
  row.lost = r.lost;
  // The tasks assigned to it now (a re-plan moves tasks between robots and publishes the
  // open tails only). Done counts from task status (authoritative); the agent's own count
  // can lag a message behind.
  int done = 0;
  for (const auto& [id, t] : state.tasks()) {
    if (t.robot != r.id) continue;
    ++row.tasks_total;
    if (t.state == TaskState::kDone) ++done;
  }
  row.tasks_done = std::max(done, std::min(r.tasks_done, row.tasks_total));
  if (r.lost) {
    row.status = "lost";
  } else if (row.tasks_total > 0 && row.tasks_done == row.tasks_total) {
    row.status = "done";
  } else if (r.phase == AgentPhase::kWaiting) {
    row.status = "waiting";
  } else if (!r.available || r.phase == AgentPhase::kActive || r.phase == AgentPhase::kTravelling) {
    row.status = "busy";
  } else {
    row.status = "idle";
  }
  return row;
}

TaskRow task_row(const TaskEntry& t) {
  TaskRow row;
  row.id = t.id;
  row.type = t.type;
  row.robot = t.robot;
  row.order = t.order;
  row.start_step = t.start_step;
  row.finish_step = t.finish_step;
  if (t.state) {
    row.state = to_string(*t.state);
  } else {
    row.state = t.robot >= 0 ? "assigned" : "unassigned";
  }
  return row;
}

PoiRow poi_row(const PoiEntry& p) {
  PoiRow row;
  row.tag_id = p.tag_id;
  row.truth = p.truth;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& [robot, e] : p.by_robot) {
    const int n = std::max(1, e.observations);
    sum += n * Eigen::Vector3d(e.x, e.y, e.z);
    row.observations += n;
    ++row.robots;
  }
  if (row.observations > 0) row.estimate = sum / row.observations;
  if (row.estimate && row.truth) row.error_m = (*row.estimate - *row.truth).norm();
  return row;
}

}  // namespace

Tables make_tables(const DashboardState& state) {
  Tables tables;
  MissionRow& m = tables.mission;
  const MissionEntry& mission = state.mission();
  if (mission.status) {
    const MissionStatusMsg& s = *mission.status;
    m.plan_id = s.plan_id;
    m.state = to_string(s.state);
    m.scenario = s.scenario;
    m.algorithm = s.algorithm;
    m.tasks_assigned = s.tasks_assigned;
    m.planned_makespan_s = s.planned_makespan_s;
    m.total_cost_m = s.total_cost_m;
    m.reason = s.reason;
  } else {
    m.state = "waiting";
  }
  if (m.reason.empty()) m.reason = mission.end_reason;
  m.tasks_total = state.tasks_total();
  m.tasks_done = state.tasks_done();
  m.step = mission.step;
  m.time_s = mission.time_s;
  m.makespan_estimate_s = state.makespan_estimate_s();
  m.min_separation_m = mission.min_separation_m;
  m.finished = state.finished();
  for (const auto& [id, r] : state.robots()) tables.robots.push_back(robot_row(r, state));
  for (const auto& [id, t] : state.tasks()) tables.tasks.push_back(task_row(t));
  annotate_task_changes(state, tables.tasks);
  for (const auto& [id, p] : state.pois()) tables.pois.push_back(poi_row(p));
  for (const auto& [plan, r] : state.replans()) tables.replans.push_back(r);
  const auto& replies = state.replies();
  const std::size_t skip = replies.size() > kMaxReplyRows ? replies.size() - kMaxReplyRows : 0;
  tables.replies.assign(replies.begin() + static_cast<std::ptrdiff_t>(skip), replies.end());
  m.replans = static_cast<int>(tables.replans.size());
  // The newest plan: a re-plan may come before the mission status that names it.
  if (!tables.replans.empty()) m.plan_id = std::max(m.plan_id, tables.replans.back().plan_id);
  for (const TaskRow& t : tables.tasks) {
    m.tasks_added += t.added ? 1 : 0;
    m.tasks_reassigned += t.previous_robot >= 0 ? 1 : 0;
    m.tasks_cancelled += t.state == "cancelled" ? 1 : 0;
    m.tasks_unallocatable += t.unallocatable ? 1 : 0;
  }
  if (!mission.status) {
    for (const TaskRow& t : tables.tasks) m.tasks_assigned += t.robot >= 0 ? 1 : 0;
  }
  return tables;
}

}  // namespace tcf::dash

#include "dashboard/state/tables.hpp"

#include <algorithm>

#include "dashboard/state/task_changes.hpp"

namespace tcf::dash {

RobotRow make_robot_row(const RobotEntry& r, const RobotTaskCount& count) {
  RobotRow row;
  row.id = r.id;
  row.type = r.type;
  row.pose = r.pose;
  row.current_task = r.current_task;
  row.usage_m = r.usage_m;
  row.planned_usage_m = r.planned_usage_m;
  row.available = r.available;
  row.lost = r.lost;
  // Done counts from task status (authoritative); the agent's own count can lag a message
  // behind.
  row.tasks_total = count.total;
  row.tasks_done = std::max(count.done, std::min(r.tasks_done, row.tasks_total));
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

namespace {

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

std::map<int, RobotTaskCount> robot_task_counts(const DashboardState& state) {
  // The tasks assigned to each robot now (a re-plan moves tasks between robots and
  // publishes the open tails only): one pass over the tasks.
  std::map<int, RobotTaskCount> counts;
  for (const auto& [id, t] : state.tasks()) {
    if (t.robot < 0) continue;
    RobotTaskCount& c = counts[t.robot];
    ++c.total;
    if (t.state == TaskState::kDone) ++c.done;
  }
  return counts;
}

std::vector<Point2> robot_route(const DashboardState& state, const RobotEntry& r) {
  std::vector<Point2> route;
  if (r.start) route.push_back({r.start->x, r.start->y});
  for (const int task : r.sequence) {
    const auto it = state.tasks().find(task);
    // A newer plan of another robot may hold it (the stale sequence of a lost robot).
    if (it != state.tasks().end() && it->second.robot == r.id) {
      route.push_back({it->second.x, it->second.y});
    }
  }
  if (r.return_to_start && r.start && route.size() > 1) route.push_back({r.start->x, r.start->y});
  return route;
}

std::vector<PoiRow> make_poi_rows(const DashboardState& state) {
  std::vector<PoiRow> rows;
  for (const auto& [id, p] : state.pois()) rows.push_back(poi_row(p));
  return rows;
}

std::vector<TaskRow> make_task_rows(const DashboardState& state, const std::vector<int>& ids) {
  std::vector<TaskRow> rows;
  rows.reserve(ids.size());
  for (const int id : ids) rows.push_back(task_row(state.tasks().at(id)));
  annotate_task_changes(state, rows);
  return rows;
}

void TaskTally::add(const TaskRow& t, int sign) {
  done += sign * (t.state == "done");
  assigned += sign * (t.robot >= 0);
  added += sign * t.added;
  reassigned += sign * (t.previous_robot >= 0);
  cancelled += sign * (t.state == "cancelled");
  unallocatable += sign * t.unallocatable;
}

MissionRow make_mission_row(const DashboardState& state, const TaskTally& tally) {
  MissionRow m;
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
    m.tasks_assigned = tally.assigned;
  }
  if (m.reason.empty()) m.reason = mission.end_reason;
  m.tasks_total = state.tasks_total();
  m.tasks_done = tally.done;
  m.step = mission.step;
  m.time_s = mission.time_s;
  m.makespan_estimate_s = state.makespan_estimate_s();
  m.min_separation_m = mission.min_separation_m;
  m.finished = state.finished();
  m.replans = static_cast<int>(state.replans().size());
  // The newest plan: a re-plan may come before the mission status that names it.
  if (!state.replans().empty()) m.plan_id = std::max(m.plan_id, state.replans().rbegin()->first);
  m.tasks_added = tally.added;
  m.tasks_reassigned = tally.reassigned;
  m.tasks_cancelled = tally.cancelled;
  m.tasks_unallocatable = tally.unallocatable;
  return m;
}

Tables make_tables(const DashboardState& state) {
  Tables tables;
  std::vector<int> task_ids;
  task_ids.reserve(state.tasks().size());
  for (const auto& [id, t] : state.tasks()) task_ids.push_back(id);
  tables.tasks = make_task_rows(state, task_ids);
  TaskTally tally;
  for (const TaskRow& t : tables.tasks) tally.add(t);
  tables.mission = make_mission_row(state, tally);
  const auto counts = robot_task_counts(state);
  for (const auto& [id, r] : state.robots()) {
    const auto c = counts.find(id);
    tables.robots.push_back(make_robot_row(r, c == counts.end() ? RobotTaskCount{} : c->second));
  }
  tables.pois = make_poi_rows(state);
  for (const auto& [plan, r] : state.replans()) tables.replans.push_back(r);
  const auto& replies = state.replies();
  const std::size_t skip = replies.size() > kMaxReplyRows ? replies.size() - kMaxReplyRows : 0;
  tables.replies.assign(replies.begin() + static_cast<std::ptrdiff_t>(skip), replies.end());
  return tables;
}

}  // namespace tcf::dash

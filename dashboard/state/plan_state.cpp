// The part of the dashboard state that follows the plans: task sequences (a task goes with
// the newest sequence that holds it), the paths of the tasks a robot holds, the
// coordinator's re-plans and its replies to run-time requests.
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "common/motion/task_path.hpp"
#include "dashboard/state/dashboard_state.hpp"

namespace tcf::dash {

void DashboardState::update_task_path(TaskEntry& task, const RobotEntry& r,
                                      Eigen::Vector3d& position) {
  task.path.clear();
  const auto type = robot_type_from_string(r.type);
  const auto task_type = task_type_from_string(task.type);
  if (!type || !task_type || !robot_types_) return;
  Task t;
  t.id = task.id;
  t.type = *task_type;
  t.location = {task.x, task.y, task.z};
  t.cost = task.cost_m;
  t.geometry = task.geometry;
  try {
    const auto path =
        motion::plan_task_path(t, *type, (*robot_types_)[static_cast<int>(*type)], position);
    if (path.waypoints.size() > 1) {
      for (const auto& w : path.waypoints)
        task.path.push_back({w.position_m.x(), w.position_m.y()});
    }
    position = path.waypoints.back().position_m;
  } catch (const std::exception&) {
    // A task whose geometry cannot be planned is drawn as its location only.
    position = t.location;
  }
}

// A task follows the newest sequence that held it (sequences of one re-plan arrive one
// robot at a time, and a lost robot's stale sequence stays latched). When that robot's
// current sequence dropped it (a re-plan publishes the open tails only): the robot of its
// last status, else none.
void DashboardState::assign(TaskEntry& t) {
  t.order = 0;
  t.plan_id = 0;
  if (!t.robot_by_plan.empty()) {
    const auto [plan, robot_id] = *t.robot_by_plan.rbegin();
    const std::vector<int>& seq = robots_.at(robot_id).sequence;
    const auto at = std::find(seq.begin(), seq.end(), t.id);
    if (at != seq.end()) {
      t.robot = robot_id;
      t.plan_id = plan;
      t.order = static_cast<int>(at - seq.begin()) + 1;
      return;
    }
  }
  t.robot = t.status_robot;
}

// Paths of the tasks the robot holds, each planned from where the previous one ends.
void DashboardState::update_paths(const RobotEntry& r) {
  Eigen::Vector3d position =
      r.start ? Eigen::Vector3d(r.start->x, r.start->y, r.start->z) : Eigen::Vector3d::Zero();
  for (const int id : r.sequence) {
    TaskEntry& t = tasks_.at(id);
    if (t.robot == r.id) update_task_path(t, r, position);
  }
}

std::vector<std::string> DashboardState::on(const SequenceMsg& m) {
  RobotEntry& r = robot(m.robot_id);
  structure_version_ = version_;
  if (m.plan_id < r.plan_id) return {};  // older than the sequence it holds
  std::vector<int> touched = r.sequence;
  r.sequence.clear();
  r.plan_id = m.plan_id;
  r.planned_usage_m = m.planned_usage_m;
  r.return_to_start = m.return_to_start;
  if (first_plan_id_ == 0 || m.plan_id < first_plan_id_) first_plan_id_ = m.plan_id;
  for (const TaskSpecMsg& spec : m.tasks) {
    TaskEntry& t = tasks_[spec.id];
    t.id = spec.id;
    if (m.plan_id >= t.plan_id) {  // a newer plan may have moved it (a POI-made task)
      t.type = spec.type;
      t.x = spec.x;
      t.y = spec.y;
      t.z = spec.z;
      t.cost_m = spec.cost_m;
      t.prerequisites = spec.prerequisites;
      t.geometry = spec.geometry;
    }
    t.robot_by_plan[m.plan_id] = m.robot_id;
    r.sequence.push_back(spec.id);
    touched.push_back(spec.id);
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  std::set<int> robots_to_redraw = {m.robot_id};
  for (const int id : touched) {
    TaskEntry& t = tasks_.at(id);
    const int before = t.robot;
    assign(t);
    if (before >= 0 && before != t.robot && robots_.count(before)) robots_to_redraw.insert(before);
  }
  for (const int id : robots_to_redraw) update_paths(robots_.at(id));
  return {fmt::format("r{} received plan {}: {} tasks, planned usage {:.2f} m", m.robot_id,
                      m.plan_id, m.tasks.size(), m.planned_usage_m)};
}

std::vector<std::string> DashboardState::on(const ReplanMsg& m) {
  structure_version_ = version_;
  const auto it = replans_.find(m.plan_id);
  const bool repeated =
      it != replans_.end() && it->second.step == m.step && it->second.reason == m.reason;
  replans_[m.plan_id] = m;
  // A task the re-plan names gets a row even if no sequence holds it (unallocatable).
  for (const auto* list : {&m.tasks_moved, &m.tasks_added, &m.tasks_cancelled, &m.unallocatable}) {
    for (const int id : *list) tasks_[id].id = id;
  }
  if (repeated) return {};
  return {fmt::format(
      "plan {} at step {}: {} (moved {}, added {}, cancelled {}, unallocatable {}, {:.1f} ms)",
      m.plan_id, m.step, m.reason, m.tasks_moved.size(), m.tasks_added.size(),
      m.tasks_cancelled.size(), m.unallocatable.size(), m.runtime_s * 1e3)};
}

std::vector<std::string> DashboardState::on(const RequestReplyMsg& m) {
  structure_version_ = version_;
  const auto same = [&](const RequestReplyMsg& r) { return r.request_id == m.request_id; };
  const auto it = std::find_if(replies_.begin(), replies_.end(), same);
  if (it != replies_.end()) {
    const bool repeated = it->accepted == m.accepted && it->reason == m.reason;
    *it = m;
    if (repeated) return {};
  } else {
    replies_.push_back(m);
  }
  if (m.accepted && m.task_id >= 0) tasks_[m.task_id].id = m.task_id;
  if (!m.accepted) return {fmt::format("request {} rejected: {}", m.request_id, m.reason)};
  std::string note = fmt::format("request {} accepted: T{}", m.request_id, m.task_id);
  if (m.robot_id >= 0) note += fmt::format(" on r{}", m.robot_id);
  note += fmt::format(" (plan {}, step {})", m.plan_id, m.step);
  if (!m.reason.empty()) note += " - " + m.reason;
  return {note};
}

}  // namespace tcf::dash

#include "dashboard/state/dashboard_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tcf::dash {

DashboardState::DashboardState(const StateOptions& options) : options_(options) {
  options_.trail_spacing_m = std::max(options_.trail_spacing_m, 1e-6);
  options_.max_trail_points = std::max(options_.max_trail_points, 16);
}

void DashboardState::set_robot_types(const std::array<RobotTypeParams, kRobotTypeCount>& types) {
  robot_types_ = types;
}

void DashboardState::set_scenario(const Scenario& scenario) {
  robot_types_ = scenario.robot_types;
  environment_ = scenario.environment;
  for (const Robot& r : scenario.robots) {
    RobotEntry& entry = robot(r.id);
    entry.type = to_string(r.type);
    entry.start = Pose{r.start.x(), r.start.y(), r.start.z(), r.start_yaw_rad};
    if (!entry.pose) entry.pose = entry.start;
    entry.capacity_m = r.capacity;
    entry.return_to_start = scenario.return_to_start;
  }
  for (const Task& t : scenario.tasks) {
    TaskEntry& entry = tasks_[t.id];
    entry.id = t.id;
    entry.type = to_string(t.type);
    entry.x = t.location.x();
    entry.y = t.location.y();
    entry.z = t.location.z();
    entry.cost_m = t.cost;
    entry.prerequisites = t.prerequisites;
    entry.geometry = t.geometry;
    entry.from_scenario = true;
  }
  for (const Poi& p : scenario.pois) {
    PoiEntry& entry = pois_[p.tag_id];
    entry.tag_id = p.tag_id;
    entry.truth = p.position;
    poi_changes_.touch(p.tag_id, version_);
  }
  ++version_;
  structure_version_ = version_;
}

RobotEntry& DashboardState::robot(int id) {
  auto [it, inserted] = robots_.try_emplace(id);
  if (inserted) {
    it->second.id = id;
    trail_spacing_[id] = options_.trail_spacing_m;
    structure_version_ = version_;
  }
  robot_changes_.touch(id, version_);
  return it->second;
}

void DashboardState::add_trail_point(RobotEntry& r, const Pose& pose) {
  double& spacing = trail_spacing_[r.id];
  if (!r.trail.empty()) {
    const Point2& last = r.trail.back();
    if (std::hypot(pose.x - last[0], pose.y - last[1]) < spacing) return;
  }
  r.trail.push_back({pose.x, pose.y});
  if (static_cast<int>(r.trail.size()) > options_.max_trail_points) {
    // Keep every other point (always the first and the newest) and double the spacing.
    std::vector<Point2> kept;
    for (std::size_t i = 0; i < r.trail.size(); i += 2) kept.push_back(r.trail[i]);
    if (kept.back() != r.trail.back()) kept.push_back(r.trail.back());
    r.trail = std::move(kept);
    ++r.trail_generation;
    spacing *= 2.0;
  }
}

std::vector<std::string> DashboardState::apply(const Message& message) {
  ++version_;
  return std::visit([this](const auto& m) { return on(m); }, message);
}

std::vector<std::string> DashboardState::on(const AnnounceMsg& m) {
  RobotEntry& r = robot(m.robot_id);
  const bool first = r.type.empty() || !r.start;
  r.type = m.type;
  r.start = m.start;
  r.capacity_m = m.capacity_m;
  if (!r.pose) r.pose = m.start;
  if (!first) return {};
  return {fmt::format("r{} announced ({} at {:.2f}, {:.2f})", m.robot_id, m.type, m.start.x,
                      m.start.y)};
}

std::vector<std::string> DashboardState::on(const StateMsg& m) {
  RobotEntry& r = robot(m.robot_id);
  if (m.step >= r.pose_step) {
    r.pose = m.pose;
    r.pose_step = m.step;
    add_trail_point(r, m.pose);
  }
  if (!r.usage_from_truth) r.usage_m = m.usage_m;
  r.available = m.available;
  r.current_task = m.current_task;
  r.tasks_done = m.tasks_done;
  return {};
}

std::vector<std::string> DashboardState::on(const TaskStatusMsg& m) {
  TaskEntry& t = tasks_[m.task_id];
  t.id = m.task_id;
  task_changes_.touch(m.task_id, version_);
  // The robots' done counts and states follow the task's.
  for (const int id : {t.robot, t.status_robot, m.robot_id}) {
    if (robots_.count(id)) robot_changes_.touch(id, version_);
  }
  const bool changed = !t.state || *t.state != m.state;
  t.state = m.state;
  t.status_robot = m.robot_id;
  if (t.robot < 0) t.robot = m.robot_id;
  t.start_step = m.start_step;
  t.finish_step = m.finish_step;
  if (!changed) return {};
  return {fmt::format("T{} {} on r{} (start {}, finish {})", m.task_id, to_string(m.state),
                      m.robot_id, m.start_step, m.finish_step)};
}

std::vector<std::string> DashboardState::on(const MissionStatusMsg& m) {
  const bool changed = !mission_.status || mission_.status->state != m.state ||
                       mission_.status->plan_id != m.plan_id;
  mission_.status = m;
  if (!changed) return {};
  std::string note = fmt::format("mission {} plan {} ({} / {}): {}", m.scenario, m.plan_id,
                                 m.algorithm, m.tasks_total, to_string(m.state));
  if (!m.reason.empty()) note += " - " + m.reason;
  return {note};
}

std::vector<std::string> DashboardState::on(const PoiEstimateMsg& m) {
  PoiEntry& p = pois_[m.tag_id];
  p.tag_id = m.tag_id;
  poi_version_ = version_;
  poi_changes_.touch(m.tag_id, version_);
  const bool first = p.by_robot.empty();
  p.by_robot[m.robot_id] = m;
  if (!first) return {};
  return {fmt::format("tag {} first estimated by r{} at ({:.2f}, {:.2f})", m.tag_id, m.robot_id,
                      m.x, m.y)};
}

std::vector<std::string> DashboardState::on(const TruthMsg& m) {
  std::vector<std::string> notes;
  if (m.step < mission_.step) return notes;  // stale
  mission_.step = m.step;
  mission_.time_s = m.time_s;
  mission_.dt_s = m.dt_s;
  mission_.min_separation_m = m.min_separation_m;
  mission_.min_clearance_m = m.min_clearance_m;
  for (const RobotTruthMsg& t : m.robots) {
    RobotEntry& r = robot(t.robot_id);
    if (r.type.empty()) r.type = t.type;
    if (m.step >= r.pose_step) {
      r.pose = t.pose;
      r.pose_step = m.step;
      add_trail_point(r, t.pose);
    }
    r.radius_m = t.radius_m;
    r.body_radius_m = t.body_radius_m;
    r.phase = t.phase;
    r.current_task = t.task_id;
    r.usage_m = t.usage_m;
    r.usage_from_truth = true;
    r.travelled_m = t.travelled_m;
    if (t.lost && !r.lost) notes.push_back(fmt::format("r{} lost at step {}", t.robot_id, m.step));
    if (t.lost && !r.path.empty()) {  // its agent is gone: the latched path is no plan any more
      r.path.clear();
      ++r.path_generation;
    }
    r.lost = t.lost;
  }
  if (m.finished && !mission_.sim_finished) {
    notes.push_back(
        fmt::format("sim finished at step {} ({:.1f} s): {}", m.step, m.time_s, m.end_reason));
  }
  mission_.sim_finished = m.finished;
  mission_.end_reason = m.end_reason;
  return notes;
}

std::vector<std::string> DashboardState::on(const PathMsg& m) {
  RobotEntry& r = robot(m.robot_id);
  // An older leg's path, overtaken; or a lost robot's, latched after its agent stopped.
  if (m.step < r.path_step || r.lost) return {};
  r.path.assign(m.waypoints.begin(), m.waypoints.end());
  r.path_step = m.step;
  r.path_task = m.task_id;
  r.path_found = m.found;
  ++r.path_generation;
  if (m.found) return {};
  return {fmt::format("r{}: no global path to {} at step {} (drives straight)", m.robot_id,
                      m.task_id >= 0 ? fmt::format("T{}", m.task_id) : std::string("its start"),
                      m.step)};
}

int DashboardState::tasks_done() const {
  return static_cast<int>(std::count_if(tasks_.begin(), tasks_.end(), [](const auto& kv) {
    return kv.second.state == TaskState::kDone;
  }));
}

int DashboardState::tasks_total() const {
  // Tasks added at run time (requests, POIs) count as soon as they are known.
  const int known = static_cast<int>(tasks_.size());
  return mission_.status ? std::max(mission_.status->tasks_total, known) : known;
}

bool DashboardState::finished() const {
  if (mission_.sim_finished) return true;
  return mission_.status && (mission_.status->state == MissionState::kFinished ||
                             mission_.status->state == MissionState::kAborted);
}

std::optional<double> DashboardState::max_speed_mps(const std::string& type) const {
  const auto t = robot_type_from_string(type);
  if (!t || !robot_types_) return std::nullopt;
  return (*robot_types_)[static_cast<int>(*t)].max_speed_mps;
}

double DashboardState::makespan_estimate_s() const {
  const double planned = mission_.status ? mission_.status->planned_makespan_s : 0.0;
  if (mission_.step < 0 || mission_.dt_s <= 0.0) return planned;
  if (finished()) {
    long long last = -1;
    for (const auto& [id, t] : tasks_) {
      if (t.state == TaskState::kDone) last = std::max(last, t.finish_step);
    }
    return last >= 0 ? static_cast<double>(last) * mission_.dt_s : mission_.time_s;
  }
  double remaining_s = 0.0;
  for (const auto& [id, r] : robots_) {
    if (r.lost || !r.planned_usage_m) continue;
    const auto speed = max_speed_mps(r.type);
    if (!speed || *speed <= 0.0) continue;
    remaining_s = std::max(remaining_s, std::max(0.0, *r.planned_usage_m - r.usage_m) / *speed);
  }
  return mission_.time_s + remaining_s;
}

}  // namespace tcf::dash

#include "dashboard/state/message_json.hpp"

#include <cmath>

namespace tcf::dash {
namespace {

using nlohmann::json;

// JSON has no infinity: an unlimited capacity is written as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json pose_json(const Pose& p) { return {{"x", p.x}, {"y", p.y}, {"z", p.z}, {"yaw", p.yaw_rad}}; }

json geometry_json(const TaskGeometry& g) {
  json out = json::object();
  if (g.height_m) out["height_m"] = *g.height_m;
  if (g.width_m) out["width_m"] = *g.width_m;
  if (g.side_m) out["side_m"] = *g.side_m;
  if (g.heading_rad) out["heading_rad"] = *g.heading_rad;
  if (g.swath_m) out["swath_m"] = *g.swath_m;
  return out;
}

json body(const AnnounceMsg& m) {
  return {{"robot_id", m.robot_id},
          {"type", m.type},
          {"start", pose_json(m.start)},
          {"capacity_m", number(m.capacity_m)}};
}
json body(const StateMsg& m) {
  return {{"robot_id", m.robot_id},         {"plan_id", m.plan_id},      {"step", m.step},
          {"pose", pose_json(m.pose)},      {"usage_m", m.usage_m},      {"available", m.available},
          {"current_task", m.current_task}, {"tasks_done", m.tasks_done}};
}
json body(const SequenceMsg& m) {
  json tasks = json::array();
  for (const auto& t : m.tasks) {
    tasks.push_back({{"id", t.id},
                     {"type", t.type},
                     {"x", t.x},
                     {"y", t.y},
                     {"z", t.z},
                     {"cost_m", t.cost_m},
                     {"prerequisites", t.prerequisites},
                     {"geometry", geometry_json(t.geometry)}});
  }
  return {{"robot_id", m.robot_id},
          {"plan_id", m.plan_id},
          {"planned_usage_m", m.planned_usage_m},
          {"return_to_start", m.return_to_start},
          {"tasks", tasks}};
}
json body(const TaskStatusMsg& m) {
  return {{"task_id", m.task_id},       {"robot_id", m.robot_id},
          {"plan_id", m.plan_id},       {"state", to_string(m.state)},
          {"start_step", m.start_step}, {"finish_step", m.finish_step},
          {"usage_m", m.usage_m}};
}
json body(const MissionStatusMsg& m) {
  return {{"plan_id", m.plan_id},           {"state", to_string(m.state)},
          {"scenario", m.scenario},         {"algorithm", m.algorithm},
          {"tasks_total", m.tasks_total},   {"tasks_assigned", m.tasks_assigned},
          {"tasks_done", m.tasks_done},     {"planned_makespan_s", m.planned_makespan_s},
          {"total_cost_m", m.total_cost_m}, {"reason", m.reason}};
}
json body(const PoiEstimateMsg& m) {
  return {
      {"robot_id", m.robot_id},         {"tag_id", m.tag_id}, {"x", m.x}, {"y", m.y}, {"z", m.z},
      {"observations", m.observations}, {"step", m.step}};
}
json body(const TruthMsg& m) {
  json robots = json::array();
  for (const auto& r : m.robots) {
    robots.push_back({{"robot_id", r.robot_id},
                      {"type", r.type},
                      {"pose", pose_json(r.pose)},
                      {"radius_m", r.radius_m},
                      {"body_radius_m", r.body_radius_m},
                      {"lost", r.lost},
                      {"task_id", r.task_id},
                      {"phase", to_string(r.phase)},
                      {"usage_m", r.usage_m},
                      {"travelled_m", r.travelled_m}});
  }
  return {{"step", m.step},
          {"time_s", m.time_s},
          {"dt_s", m.dt_s},
          {"plan_id", m.plan_id},
          {"robots", robots},
          {"done_tasks", m.done_tasks},
          {"min_separation_m", number(m.min_separation_m)},
          {"min_clearance_m", number(m.min_clearance_m)},
          {"min_obstacle_clearance_m", number(m.min_obstacle_clearance_m)},
          {"finished", m.finished},
          {"end_reason", m.end_reason}};
}

json body(const ReplanMsg& m) {
  return {{"plan_id", m.plan_id},
          {"step", m.step},
          {"reason", m.reason},
          {"tasks_moved", m.tasks_moved},
          {"tasks_added", m.tasks_added},
          {"tasks_cancelled", m.tasks_cancelled},
          {"unallocatable", m.unallocatable},
          {"runtime_s", m.runtime_s}};
}
json body(const RequestReplyMsg& m) {
  return {{"request_id", m.request_id}, {"accepted", m.accepted}, {"task_id", m.task_id},
          {"plan_id", m.plan_id},       {"robot_id", m.robot_id}, {"step", m.step},
          {"reason", m.reason}};
}

json body(const PathMsg& m) {
  json points = json::array();
  for (const auto& p : m.waypoints) points.push_back(json::array({p[0], p[1]}));
  return {{"robot_id", m.robot_id}, {"plan_id", m.plan_id},   {"step", m.step},
          {"task_id", m.task_id},   {"revision", m.revision}, {"found", m.found},
          {"waypoints", points}};
}

}  // namespace

const char* kind_of(const Message& message) {
  static constexpr const char* kKinds[] = {"announce",    "state",          "sequence",
                                           "task_status", "mission_status", "poi",
                                           "truth",       "replan",         "request_reply",
                                           "path"};
  static_assert(std::size(kKinds) == std::variant_size_v<Message>);
  return kKinds[message.index()];
}

json to_json(const Message& message) {
  return {{"kind", kind_of(message)},
          {"msg", std::visit([](const auto& m) { return body(m); }, message)}};
}

}  // namespace tcf::dash

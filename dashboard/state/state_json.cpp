#include "dashboard/state/state_json.hpp"

#include <algorithm>
#include <cmath>

#include "common/plot/markers.hpp"
#include "dashboard/state/message_json.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json optional_number(const std::optional<double>& v) {
  return v ? finite_or_null(*v) : json(nullptr);
}
json point(const std::optional<Eigen::Vector3d>& p) {
  if (!p) return nullptr;
  return {{"x", p->x()}, {"y", p->y()}, {"z", p->z()}};
}
json points(const std::vector<Point2>& pts) {
  json out = json::array();
  for (const Point2& p : pts)
    out.push_back({std::round(p[0] * 1000.0) / 1000.0, std::round(p[1] * 1000.0) / 1000.0});
  return out;
}

/// Colour of each robot id: its position in id order, as the SVG plots colour robots in
/// scenario order (scenarios list robots by id).
std::map<int, std::string> robot_colours(const DashboardState& state) {
  std::map<int, std::string> colours;
  int index = 0;
  for (const auto& [id, r] : state.robots()) colours[id] = plot::robot_colour(index++);
  return colours;
}

}  // namespace

json replan_json(const ReplanMsg& r) { return to_json(Message(r))["msg"]; }

json reply_json(const RequestReplyMsg& r) {
  return {{"request_id", r.request_id}, {"accepted", r.accepted}, {"task_id", r.task_id},
          {"plan_id", r.plan_id},       {"robot", r.robot_id},    {"step", r.step},
          {"reason", r.reason}};
}

json mission_json(const MissionRow& m) {
  return {{"plan_id", m.plan_id},
          {"state", m.state},
          {"scenario", m.scenario},
          {"algorithm", m.algorithm},
          {"tasks_total", m.tasks_total},
          {"tasks_assigned", m.tasks_assigned},
          {"tasks_done", m.tasks_done},
          {"step", m.step},
          {"time_s", m.time_s},
          {"planned_makespan_s", m.planned_makespan_s},
          {"makespan_estimate_s", m.makespan_estimate_s},
          {"total_cost_m", m.total_cost_m},
          {"min_separation_m", finite_or_null(m.min_separation_m)},
          {"finished", m.finished},
          {"reason", m.reason},
          {"replans", m.replans},
          {"tasks_added", m.tasks_added},
          {"tasks_reassigned", m.tasks_reassigned},
          {"tasks_cancelled", m.tasks_cancelled},
          {"tasks_unallocatable", m.tasks_unallocatable}};
}

json tables_json(const Tables& t) {
  json out;
  out["mission"] = mission_json(t.mission);
  out["robots"] = json::array();
  for (const RobotRow& r : t.robots) {
    out["robots"].push_back({{"id", r.id},
                             {"type", r.type},
                             {"x", r.pose ? json(r.pose->x) : json(nullptr)},
                             {"y", r.pose ? json(r.pose->y) : json(nullptr)},
                             {"z", r.pose ? json(r.pose->z) : json(nullptr)},
                             {"yaw", r.pose ? json(r.pose->yaw_rad) : json(nullptr)},
                             {"current_task", r.current_task},
                             {"usage_m", r.usage_m},
                             {"planned_usage_m", optional_number(r.planned_usage_m)},
                             {"available", r.available},
                             {"lost", r.lost},
                             {"tasks_done", r.tasks_done},
                             {"tasks_total", r.tasks_total},
                             {"status", r.status}});
  }
  out["tasks"] = json::array();
  for (const TaskRow& r : t.tasks) {
    out["tasks"].push_back({{"id", r.id},
                            {"type", r.type},
                            {"robot", r.robot},
                            {"order", r.order},
                            {"state", r.state},
                            {"start_step", r.start_step},
                            {"finish_step", r.finish_step},
                            {"robots", r.robots},
                            {"previous_robot", r.previous_robot},
                            {"added", r.added},
                            {"added_step", r.added_step},
                            {"unallocatable", r.unallocatable},
                            {"change", r.change}});
  }
  out["pois"] = json::array();
  for (const PoiRow& r : t.pois) {
    out["pois"].push_back({{"tag_id", r.tag_id},
                           {"estimate", point(r.estimate)},
                           {"observations", r.observations},
                           {"robots", r.robots},
                           {"truth", point(r.truth)},
                           {"error_m", optional_number(r.error_m)}});
  }
  out["replans"] = json::array();
  for (const ReplanMsg& r : t.replans) out["replans"].push_back(replan_json(r));
  out["replies"] = json::array();
  for (const RequestReplyMsg& r : t.replies) out["replies"].push_back(reply_json(r));
  return out;
}

json map_json(const DashboardState& state) {
  const auto colours = robot_colours(state);
  const Tables tables = make_tables(state);
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto grow = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  json robots = json::array();
  for (const RobotRow& row : tables.robots) {
    const RobotEntry& r = state.robots().at(row.id);
    json j = {{"id", r.id},
              {"type", r.type},
              {"colour", colours.at(r.id)},
              {"radius_m", r.radius_m},
              {"body_radius_m", r.body_radius_m},
              {"lost", r.lost},
              {"status", row.status},
              {"current_task", r.current_task},
              {"trail", points(r.trail)},
              {"path", points(r.path)}};
    if (r.pose) {
      j["x"] = r.pose->x;
      j["y"] = r.pose->y;
      j["yaw"] = r.pose->yaw_rad;
      grow(r.pose->x, r.pose->y);
    }
    if (r.start) grow(r.start->x, r.start->y);
    for (const Point2& p : r.trail) grow(p[0], p[1]);
    for (const Point2& p : r.path) grow(p[0], p[1]);
    robots.push_back(j);
  }
  json tasks = json::array();
  for (const TaskRow& row : tables.tasks) {
    const TaskEntry& t = state.tasks().at(row.id);
    // Known by id only (a re-plan or status named it, no sequence or scenario gave its
    // spec): no location to draw.
    if (t.type.empty()) continue;
    const auto colour = colours.find(t.robot);
    tasks.push_back({{"id", t.id},
                     {"type", t.type},
                     {"x", t.x},
                     {"y", t.y},
                     {"robot", t.robot},
                     {"order", t.order},
                     {"state", row.state},
                     {"added", row.added},
                     {"previous_robot", row.previous_robot},
                     {"unallocatable", row.unallocatable},
                     {"colour", colour == colours.end() ? "#888888" : colour->second},
                     {"path", points(t.path)}});
    grow(t.x, t.y);
    for (const Point2& p : t.path) grow(p[0], p[1]);
  }
  json pois = json::array();
  for (const PoiRow& row : tables.pois) {
    json estimates = json::array();
    for (const auto& [robot, e] : state.pois().at(row.tag_id).by_robot) {
      estimates.push_back(
          {{"robot_id", robot}, {"x", e.x}, {"y", e.y}, {"observations", e.observations}});
      grow(e.x, e.y);
    }
    if (row.truth) grow(row.truth->x(), row.truth->y());
    pois.push_back({{"tag_id", row.tag_id},
                    {"estimate", point(row.estimate)},
                    {"truth", point(row.truth)},
                    {"estimates", estimates}});
  }
  // Sequence order: each robot's route through its task locations.
  json routes = json::array();
  for (const auto& [id, r] : state.robots()) {
    json route = json::array();
    for (const Point2& p : robot_route(state, r)) route.push_back({p[0], p[1]});
    routes.push_back({{"robot", id}, {"colour", colours.at(id)}, {"points", route}});
  }
  json bounds = nullptr;
  if (x0 <= x1) bounds = {{"xmin", x0}, {"xmax", x1}, {"ymin", y0}, {"ymax", y1}};
  return {
      {"robots", robots}, {"tasks", tasks}, {"pois", pois}, {"routes", routes}, {"bounds", bounds}};
}

json snapshot_json(const DashboardState& state) {
  return {{"version", state.version()},
          {"tables", tables_json(make_tables(state))},
          {"map", map_json(state)}};
}

json final_state_json(const DashboardState& state) {
  const Tables tables = make_tables(state);
  const MissionRow& m = tables.mission;
  json out;
  out["scenario"] = m.scenario;
  out["algorithm"] = m.algorithm;
  out["plan_id"] = m.plan_id;
  // As the report: every task done but those cancelled or left unallocatable.
  out["completed"] = m.tasks_total > 0 && m.tasks_done > 0 &&
                     m.tasks_done + m.tasks_cancelled + m.tasks_unallocatable == m.tasks_total;
  out["steps"] = std::max<long long>(0, m.step);
  out["dt_s"] = state.mission().dt_s;
  long long last_finish = -1;
  for (const TaskRow& t : tables.tasks) {
    if (t.state == "done") last_finish = std::max(last_finish, t.finish_step);
  }
  out["makespan_s"] = last_finish >= 0 ? last_finish * state.mission().dt_s : 0.0;
  out["min_separation_m"] = finite_or_null(m.min_separation_m);
  out["tasks_total"] = m.tasks_total;
  out["tasks_done"] = m.tasks_done;
  json lost = json::array();
  json robots = json::array();
  for (const RobotRow& r : tables.robots) {
    const RobotEntry& e = state.robots().at(r.id);
    if (r.lost) lost.push_back(r.id);
    robots.push_back({{"id", r.id},
                      {"type", r.type},
                      {"sequence", e.sequence},
                      {"planned_usage", optional_number(r.planned_usage_m)},
                      {"actual_usage", r.usage_m},
                      {"travelled_m", e.travelled_m},
                      {"tasks_done", r.tasks_done},
                      {"lost", r.lost}});
  }
  out["lost_robots"] = lost;
  out["robots"] = robots;
  json tasks = json::array();
  for (const TaskRow& t : tables.tasks) {
    tasks.push_back({{"id", t.id},
                     {"robot", t.robot},
                     {"state", t.state},
                     {"start_step", t.start_step},
                     {"finish_step", t.finish_step},
                     {"assigned_to", t.robots}});
  }
  out["tasks"] = tasks;
  // The report's replans keys, and the request replies seen (the report's "requests").
  json replans = json::array();
  for (const ReplanMsg& r : tables.replans) replans.push_back(replan_json(r));
  out["replans"] = replans;
  json requests = json::array();
  for (const RequestReplyMsg& r : state.replies()) requests.push_back(reply_json(r));
  out["requests"] = requests;
  json pois = json::array();
  for (const PoiRow& p : tables.pois) {
    if (!p.estimate) continue;
    pois.push_back({{"tag_id", p.tag_id},
                    {"x", p.estimate->x()},
                    {"y", p.estimate->y()},
                    {"z", p.estimate->z()},
                    {"observations", p.observations}});
  }
  out["pois"] = pois;
  return out;
}

}  // namespace tcf::dash

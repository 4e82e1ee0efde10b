#include "dashboard/state/web_frames.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/plot/markers.hpp"
#include "dashboard/state/state_json.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

// Centimetres: the map draws at most a few pixels per centimetre.
double cm(double v) { return std::round(v * 100.0) / 100.0; }
json cm_or_null(double v) { return std::isfinite(v) ? json(cm(v)) : json(nullptr); }

const json kRobotFields = {
    "id",         "x",          "y", "yaw", "status", "current_task", "usage_m", "planned_usage_m",
    "tasks_done", "tasks_total"};
const json kRobotInfoFields = {"id", "type", "colour", "radius_m", "body_radius_m"};
const json kTaskFields = {"id",
                          "type",
                          "x",
                          "y",
                          "robot",
                          "order",
                          "state",
                          "start_step",
                          "finish_step",
                          "previous_robot",
                          "added",
                          "added_step",
                          "unallocatable",
                          "change",
                          "robots"};

json robot_row_json(const RobotRow& r) {
  const bool known = r.pose.has_value();
  return json::array({r.id, known ? json(cm(r.pose->x)) : json(nullptr),
                      known ? json(cm(r.pose->y)) : json(nullptr),
                      known ? json(cm(r.pose->yaw_rad)) : json(nullptr), r.status, r.current_task,
                      cm(r.usage_m),
                      r.planned_usage_m ? cm_or_null(*r.planned_usage_m) : json(nullptr),
                      r.tasks_done, r.tasks_total});
}

json robot_info_json(const RobotEntry& r, const std::string& colour) {
  return json::array({r.id, r.type, colour, cm(r.radius_m), cm(r.body_radius_m)});
}

json task_row_json(const TaskRow& row, const TaskEntry& t) {
  return json::array({row.id, row.type, cm(t.x), cm(t.y), row.robot, row.order, row.state,
                      row.start_step, row.finish_step, row.previous_robot, row.added,
                      row.added_step, row.unallocatable, row.change, row.robots});
}

/// [id, x0, y0, x1, y1, ...] of points[from..] taking every `stride`-th (and the last).
json flat_points(int id, const std::vector<Point2>& points, std::size_t from = 0,
                 std::size_t stride = 1) {
  json out = json::array({id});
  for (std::size_t i = from; i < points.size(); i += stride) {
    if (i + stride >= points.size()) i = points.size() - 1;  // always the newest point
    out.push_back(cm(points[i][0]));
    out.push_back(cm(points[i][1]));
  }
  return out;
}

json pois_json(const DashboardState& state, const std::vector<PoiRow>& rows) {
  json pois = json::array();
  for (const PoiRow& row : rows) {
    json estimates = json::array();
    for (const auto& [robot, e] : state.pois().at(row.tag_id).by_robot) {
      estimates.push_back(json::array({robot, cm(e.x), cm(e.y), e.observations}));
    }
    const auto xy = [](const std::optional<Eigen::Vector3d>& p) {
      return p ? json::array({cm(p->x()), cm(p->y())}) : json(nullptr);
    };
    pois.push_back({{"tag_id", row.tag_id},
                    {"estimate", xy(row.estimate)},
                    {"truth", xy(row.truth)},
                    {"observations", row.observations},
                    {"robots", row.robots},
                    {"error_m", row.error_m ? json(*row.error_m) : json(nullptr)},
                    {"estimates", estimates}});
  }
  return pois;
}

}  // namespace

WebFrames::WebFrames(const WebFrameOptions& options) : options_(options) {}

void WebFrames::count_task(const TaskRow& row, int sign) {
  tally_.add(row, sign);
  if (row.robot < 0) return;
  RobotTaskCount& c = counts_[row.robot];
  c.total += sign;
  c.done += sign * (row.state == "done");
}

WebFrame WebFrames::full(const DashboardState& state) {
  const Tables tables = make_tables(state);
  tally_ = {};
  counts_.clear();
  task_rows_.clear();
  robot_sent_.clear();
  info_sent_.clear();
  task_sent_.clear();
  trail_sent_.clear();
  trail_generation_.clear();
  path_sent_.clear();
  colour_.clear();
  for (const TaskRow& row : tables.tasks) {
    count_task(row, 1);
    task_rows_[row.id] = row;
  }
  json out = {{"version", state.version()}, {"full", true}};
  out["mission"] = mission_json(tables.mission);
  out["robot_fields"] = kRobotFields;
  out["robot_info_fields"] = kRobotInfoFields;
  out["task_fields"] = kTaskFields;
  out["max_trail_points"] = state.options().max_trail_points;
  json robots = json::array(), info = json::array(), trails = json::array(), paths = json::array();
  const std::size_t n = std::max<std::size_t>(1, tables.robots.size());
  const std::size_t per_robot =
      std::max<std::size_t>(16, static_cast<std::size_t>(options_.max_trail_points_total) / n);
  int index = 0;
  for (const RobotRow& row : tables.robots) {
    const RobotEntry& r = state.robots().at(row.id);
    robots.push_back(robot_row_json(row));
    robot_sent_[r.id] = robots.back().dump();
    colour_[r.id] = plot::robot_colour(index++);
    info.push_back(robot_info_json(r, colour_[r.id]));
    info_sent_[r.id] = {r.type, cm(r.radius_m), cm(r.body_radius_m)};
    const std::size_t stride = (r.trail.size() + per_robot - 1) / per_robot;
    if (!r.trail.empty())
      trails.push_back(flat_points(r.id, r.trail, 0, std::max<std::size_t>(1, stride)));
    trail_sent_[r.id] = r.trail.size();
    trail_generation_[r.id] = r.trail_generation;
    if (!r.path.empty()) paths.push_back(flat_points(r.id, r.path));
    path_sent_[r.id] = r.path_generation;
  }
  out["robots"] = std::move(robots);
  out["robot_info"] = std::move(info);
  out["trails"] = std::move(trails);
  out["paths"] = std::move(paths);
  json tasks = json::array(), task_paths = json::array();
  for (const TaskRow& row : tables.tasks) {
    const TaskEntry& t = state.tasks().at(row.id);
    tasks.push_back(task_row_json(row, t));
    task_sent_[row.id] = tasks.back().dump();
    if (t.path.size() > 1) task_paths.push_back(flat_points(t.id, t.path));
  }
  out["tasks"] = std::move(tasks);
  out["task_paths"] = std::move(task_paths);
  // Sequence order: each robot's route through the task locations it still holds.
  json routes = json::array();
  for (const auto& [id, r] : state.robots()) {
    const std::vector<Point2> route = robot_route(state, r);
    if (route.size() > 1) routes.push_back(flat_points(id, route));
  }
  out["routes"] = std::move(routes);
  out["pois"] = pois_json(state, tables.pois);
  json replans = json::array(), replies = json::array();
  for (const ReplanMsg& r : tables.replans) replans.push_back(replan_json(r));
  for (const RequestReplyMsg& r : tables.replies) replies.push_back(reply_json(r));
  out["replans"] = std::move(replans);
  out["replies"] = std::move(replies);
  version_ = state.version();
  poi_version_ = state.poi_version();
  WebFrame frame{out.dump(), true, version_};
  full_bytes_ = frame.json.size();
  delta_bytes_ = 0;
  return frame;
}

WebFrame WebFrames::next(const DashboardState& state) {
  if (version_ < 0 || state.structure_version() > version_ || delta_bytes_ >= full_bytes_) {
    return full(state);
  }
  json out = {{"version", state.version()}, {"full", false}, {"base", version_}};
  std::set<int> robot_ids;
  for (const int id : state.robots_changed_since(version_)) robot_ids.insert(id);
  std::vector<int> task_ids = state.tasks_changed_since(version_);
  std::sort(task_ids.begin(), task_ids.end());
  json tasks = json::array();
  for (const TaskRow& row : make_task_rows(state, task_ids)) {
    const auto old = task_rows_.find(row.id);
    if (old != task_rows_.end()) {
      count_task(old->second, -1);
      if (old->second.robot >= 0) robot_ids.insert(old->second.robot);
    }
    count_task(row, 1);
    if (row.robot >= 0) robot_ids.insert(row.robot);
    task_rows_[row.id] = row;
    json j = task_row_json(row, state.tasks().at(row.id));
    std::string text = j.dump();
    if (text != task_sent_[row.id]) {
      task_sent_[row.id] = std::move(text);
      tasks.push_back(std::move(j));
    }
  }
  out["mission"] = mission_json(make_mission_row(state, tally_));
  json robots = json::array(), info = json::array(), trails = json::array(), paths = json::array();
  for (const int id : robot_ids) {
    const auto it = state.robots().find(id);
    if (it == state.robots().end()) continue;
    const RobotEntry& r = it->second;
    const auto c = counts_.find(id);
    json row = robot_row_json(make_robot_row(r, c == counts_.end() ? RobotTaskCount{} : c->second));
    std::string text = row.dump();
    if (text != robot_sent_[id]) {
      robot_sent_[id] = std::move(text);
      robots.push_back(std::move(row));
    }
    // The colour stays (a new robot is a structure change); the type comes with an
    // announce, the radii with the first truth: compared as values, not as text, since
    // they rarely change.
    InfoSent& was = info_sent_[id];
    if (was.type != r.type || was.radius_m != cm(r.radius_m) ||
        was.body_radius_m != cm(r.body_radius_m)) {
      was = {r.type, cm(r.radius_m), cm(r.body_radius_m)};
      info.push_back(robot_info_json(r, colour_[id]));
    }
    // New trail points. A thinned trail (new generation) is not sent again: the page thins
    // its own copy and gets the newest point.
    std::size_t& sent = trail_sent_[id];
    int& generation = trail_generation_[id];
    std::size_t from = sent;
    if (generation != r.trail_generation) from = r.trail.empty() ? 0 : r.trail.size() - 1;
    if (from < r.trail.size()) trails.push_back(flat_points(id, r.trail, from));
    sent = r.trail.size();
    generation = r.trail_generation;
    // A new global path replaces the robot's whole path (a few corners).
    int& path_generation = path_sent_[id];
    if (path_generation != r.path_generation) paths.push_back(flat_points(id, r.path));
    path_generation = r.path_generation;
  }
  if (!robots.empty()) out["robots"] = std::move(robots);
  if (!info.empty()) out["robot_info"] = std::move(info);
  if (!trails.empty()) out["trails"] = std::move(trails);
  if (!paths.empty()) out["paths"] = std::move(paths);
  if (!tasks.empty()) out["tasks"] = std::move(tasks);
  if (state.poi_version() > poi_version_) {
    out["pois"] = pois_json(state, make_poi_rows(state));
    poi_version_ = state.poi_version();
  }
  version_ = state.version();
  WebFrame frame{out.dump(), false, version_};
  delta_bytes_ += frame.json.size();
  return frame;
}

}  // namespace tcf::dash

#include "dashboard/state/message_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "common/core/error.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

// JSON has no infinity: an unlimited capacity is written as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

const json& field(const json& j, const char* key) {
  if (!j.is_object()) throw InputError(fmt::format("{}: expected an object", key));
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(fmt::format("{}: missing", key));
  return *it;
}

// json's get<int>() of 1e300 is an out-of-range cast (undefined behaviour), of 2^40 a wrap.
template <class T>
void check_int(const json& v, const char* key) {
  constexpr auto lo = std::numeric_limits<T>::min();
  constexpr auto hi = std::numeric_limits<T>::max();
  const double bound = std::ldexp(1.0, std::numeric_limits<T>::digits);  // hi + 1, exact
  bool fits = false;
  if (v.is_number_unsigned()) {
    fits = v.get<std::uint64_t>() <= std::uint64_t(hi);
  } else if (v.is_number_integer()) {
    fits = v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi;
  } else if (v.is_number_float()) {
    const double d = v.get<double>();
    fits = d == std::floor(d) && d >= -bound && d < bound;
  }
  if (!fits) throw InputError(fmt::format("{}: expected an integer, got {}", key, v.dump()));
}

template <class T>
T get(const json& j, const char* key) {
  const json& v = field(j, key);
  try {
    if constexpr (std::is_same_v<T, double>) {
      if (v.is_null()) return std::numeric_limits<double>::infinity();
    }
    if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) throw InputError(fmt::format("{}: expected true or false", key));
    } else if constexpr (std::is_arithmetic_v<T>) {
      if (!v.is_number()) throw InputError(fmt::format("{}: expected a number", key));
    } else if constexpr (std::is_same_v<T, std::vector<int>>) {
      if (!v.is_array()) throw InputError(fmt::format("{}: expected a list", key));
      for (const json& e : v) check_int<int>(e, key);
    }
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) check_int<T>(v, key);
    return v.get<T>();
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: {}", key, e.what()));
  }
}

json pose_json(const Pose& p) { return {{"x", p.x}, {"y", p.y}, {"z", p.z}, {"yaw", p.yaw_rad}}; }
Pose pose_from(const json& j, const char* key) {
  const json& p = field(j, key);
  return {get<double>(p, "x"), get<double>(p, "y"), get<double>(p, "z"), get<double>(p, "yaw")};
}

json geometry_json(const TaskGeometry& g) {
  json out = json::object();
  if (g.height_m) out["height_m"] = *g.height_m;
  if (g.width_m) out["width_m"] = *g.width_m;
  if (g.side_m) out["side_m"] = *g.side_m;
  if (g.heading_rad) out["heading_rad"] = *g.heading_rad;
  if (g.swath_m) out["swath_m"] = *g.swath_m;
  return out;
}
TaskGeometry geometry_from(const json& j) {
  TaskGeometry g;
  const json& o = field(j, "geometry");
  if (o.contains("height_m")) g.height_m = get<double>(o, "height_m");
  if (o.contains("width_m")) g.width_m = get<double>(o, "width_m");
  if (o.contains("side_m")) g.side_m = get<double>(o, "side_m");
  if (o.contains("heading_rad")) g.heading_rad = get<double>(o, "heading_rad");
  if (o.contains("swath_m")) g.swath_m = get<double>(o, "swath_m");
  return g;
}

template <class E>
E enum_from(const json& j, const char* key, bool (*parse)(const std::string&, E&)) {
  const auto name = get<std::string>(j, key);
  E value{};
  if (!parse(name, value)) throw InputError(fmt::format("{}: unknown value '{}'", key, name));
  return value;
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

PathMsg path_from(const json& j) {
  PathMsg m{get<int>(j, "robot_id"),
            get<int>(j, "plan_id"),
            get<long long>(j, "step"),
            get<int>(j, "task_id"),
            get<int>(j, "revision"),
            get<bool>(j, "found"),
            {}};
  const json& points = field(j, "waypoints");
  if (!points.is_array()) throw InputError("waypoints: expected an array");
  for (const json& p : points) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      throw InputError(fmt::format("waypoints: expected [x, y], got {}", p.dump()));
    }
    m.waypoints.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return m;
}

Message parse(const std::string& kind, const json& j) {
  if (kind == "announce") {
    return AnnounceMsg{get<int>(j, "robot_id"), get<std::string>(j, "type"), pose_from(j, "start"),
                       get<double>(j, "capacity_m")};
  }
  if (kind == "state") {
    return StateMsg{get<int>(j, "robot_id"),     get<int>(j, "plan_id"),
                    get<long long>(j, "step"),   pose_from(j, "pose"),
                    get<double>(j, "usage_m"),   get<bool>(j, "available"),
                    get<int>(j, "current_task"), get<int>(j, "tasks_done")};
  }
  if (kind == "sequence") {
    SequenceMsg m{get<int>(j, "robot_id"),
                  get<int>(j, "plan_id"),
                  get<double>(j, "planned_usage_m"),
                  get<bool>(j, "return_to_start"),
                  {}};
    const json& tasks = field(j, "tasks");
    if (!tasks.is_array()) throw InputError("tasks: expected an array");
    for (const json& t : tasks) {
      m.tasks.push_back({get<int>(t, "id"), get<std::string>(t, "type"), get<double>(t, "x"),
                         get<double>(t, "y"), get<double>(t, "z"), get<double>(t, "cost_m"),
                         get<std::vector<int>>(t, "prerequisites"), geometry_from(t)});
    }
    return m;
  }
  if (kind == "task_status") {
    return TaskStatusMsg{
        get<int>(j, "task_id"),          get<int>(j, "robot_id"),
        get<int>(j, "plan_id"),          enum_from<TaskState>(j, "state", task_state_from_string),
        get<long long>(j, "start_step"), get<long long>(j, "finish_step"),
        get<double>(j, "usage_m")};
  }
  if (kind == "mission_status") {
    return MissionStatusMsg{get<int>(j, "plan_id"),
                            enum_from<MissionState>(j, "state", mission_state_from_string),
                            get<std::string>(j, "scenario"),
                            get<std::string>(j, "algorithm"),
                            get<int>(j, "tasks_total"),
                            get<int>(j, "tasks_assigned"),
                            get<int>(j, "tasks_done"),
                            get<double>(j, "planned_makespan_s"),
                            get<double>(j, "total_cost_m"),
                            get<std::string>(j, "reason")};
  }
  if (kind == "poi") {
    return PoiEstimateMsg{get<int>(j, "robot_id"),  get<int>(j, "tag_id"),
                          get<double>(j, "x"),      get<double>(j, "y"),
                          get<double>(j, "z"),      get<int>(j, "observations"),
                          get<long long>(j, "step")};
  }
  if (kind == "truth") {
    TruthMsg m;
    m.step = get<long long>(j, "step");
    m.time_s = get<double>(j, "time_s");
    m.dt_s = get<double>(j, "dt_s");
    m.plan_id = get<int>(j, "plan_id");
    const json& robots = field(j, "robots");
    if (!robots.is_array()) throw InputError("robots: expected an array");
    for (const json& r : robots) {
      m.robots.push_back(
          {get<int>(r, "robot_id"), get<std::string>(r, "type"), pose_from(r, "pose"),
           get<double>(r, "radius_m"), get<double>(r, "body_radius_m"), get<bool>(r, "lost"),
           get<int>(r, "task_id"), enum_from<AgentPhase>(r, "phase", agent_phase_from_string),
           get<double>(r, "usage_m"), get<double>(r, "travelled_m")});
    }
    m.done_tasks = get<std::vector<int>>(j, "done_tasks");
    m.min_separation_m = get<double>(j, "min_separation_m");
    m.min_clearance_m = get<double>(j, "min_clearance_m");
    m.min_obstacle_clearance_m = get<double>(j, "min_obstacle_clearance_m");
    m.finished = get<bool>(j, "finished");
    m.end_reason = get<std::string>(j, "end_reason");
    return m;
  }
  if (kind == "replan") {
    return ReplanMsg{get<int>(j, "plan_id"),
                     get<long long>(j, "step"),
                     get<std::string>(j, "reason"),
                     get<std::vector<int>>(j, "tasks_moved"),
                     get<std::vector<int>>(j, "tasks_added"),
                     get<std::vector<int>>(j, "tasks_cancelled"),
                     get<std::vector<int>>(j, "unallocatable"),
                     get<double>(j, "runtime_s")};
  }
  if (kind == "request_reply") {
    return RequestReplyMsg{get<std::string>(j, "request_id"),
                           get<bool>(j, "accepted"),
                           get<int>(j, "task_id"),
                           get<int>(j, "plan_id"),
                           get<int>(j, "robot_id"),
                           get<long long>(j, "step"),
                           get<std::string>(j, "reason")};
  }
  if (kind == "path") return path_from(j);
  throw InputError(fmt::format("kind: unknown message kind '{}'", kind));
}

}  // namespace

const char* kind_of(const Message& message) {
  static constexpr const char* kKinds[] = {"announce",       "state", "sequence", "task_status",
                                           "mission_status", "poi",   "truth",    "replan",
                                           "request_reply",  "path"};
  static_assert(std::size(kKinds) == std::variant_size_v<Message>);
  return kKinds[message.index()];
}

json to_json(const Message& message) {
  return {{"kind", kind_of(message)},
          {"msg", std::visit([](const auto& m) { return body(m); }, message)}};
}

Message message_from_json(const json& line) {
  const auto kind = get<std::string>(line, "kind");
  return parse(kind, field(line, "msg"));
}

}  // namespace tcf::dash

#include "dashboard/record/scene_view.hpp"

#include <fmt/format.h>

#include <array>

#include "dashboard/record/foxglove_json.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

/// One colour per robot type, in RobotType order (alpha, delta, rho, beta, epsilon, tau).
constexpr std::array<std::array<double, 3>, 6> kTypeColours{{{0.12, 0.47, 0.71},
                                                             {1.00, 0.50, 0.05},
                                                             {0.17, 0.63, 0.17},
                                                             {0.84, 0.15, 0.16},
                                                             {0.58, 0.40, 0.74},
                                                             {0.55, 0.34, 0.29}}};

json entity(std::uint64_t ns, const std::string& frame, const std::string& id, bool locked) {
  return {{"timestamp", fox::time(ns)}, {"frame_id", frame},      {"id", id},
          {"lifetime", fox::time(0)},   {"frame_locked", locked}, {"metadata", json::array()},
          {"arrows", json::array()},    {"cubes", json::array()}, {"spheres", json::array()},
          {"cylinders", json::array()}, {"lines", json::array()}, {"triangles", json::array()},
          {"texts", json::array()},     {"models", json::array()}};
}

json box(const json& pose, double sx, double sy, double sz, const json& colour) {
  return {{"pose", pose}, {"size", fox::vector3(sx, sy, sz)}, {"color", colour}};
}

json text(const json& pose, const std::string& s) {
  return {{"pose", pose},
          {"billboard", true},
          {"font_size", 14.0},
          {"scale_invariant", true},
          {"color", fox::color(1, 1, 1)},
          {"text", s}};
}

json line(const std::vector<std::array<double, 3>>& points, double thickness, const json& colour) {
  json pts = json::array();
  for (const auto& p : points) pts.push_back(fox::vector3(p[0], p[1], p[2]));
  return {{"type", static_cast<int>(fox::LineType::kStrip)},
          {"pose", fox::pose(0, 0, 0)},
          {"thickness", thickness},
          {"scale_invariant", false},
          {"points", pts},
          {"color", colour},
          {"colors", json::array()},
          {"indices", json::array()}};
}

json type_colour(const std::string& type, double alpha = 1.0) {
  const auto t = robot_type_from_string(type);
  if (!t) return fox::color(0.8, 0.8, 0.8, alpha);
  const auto& c = kTypeColours[static_cast<std::size_t>(*t)];
  return fox::color(c[0], c[1], c[2], alpha);
}

json task_colour(const TaskEntry& task) {
  if (!task.state) return fox::color(0.6, 0.6, 0.6);
  switch (*task.state) {
    case TaskState::kDone:
      return fox::color(0.2, 0.8, 0.2);
    case TaskState::kActive:
      return fox::color(1.0, 0.85, 0.1);
    case TaskState::kFailed:
    case TaskState::kCancelled:
      return fox::color(0.9, 0.1, 0.1);
    default:
      return fox::color(0.3, 0.6, 1.0);
  }
}

json robot_entity(const RobotEntry& r, std::uint64_t ns) {
  json e = entity(ns, "r" + std::to_string(r.id), "robot/" + std::to_string(r.id), true);
  const auto type = robot_type_from_string(r.type);
  const bool aerial = type && is_aerial(*type);
  const double side_m = r.body_radius_m > 0.0 ? 2.0 * r.body_radius_m : 0.6;
  const json colour = r.lost ? fox::color(0.4, 0.4, 0.4) : type_colour(r.type);
  e["cubes"].push_back(box(fox::pose(0, 0, 0), side_m, side_m, aerial ? 0.15 : 0.5, colour));
  e["texts"].push_back(
      text(fox::pose(0, 0, 0.8), fmt::format("r{} {}{}", r.id, r.type, r.lost ? " (lost)" : "")));
  return e;
}

json route_entity(const DashboardState& state, const RobotEntry& r, std::uint64_t ns) {
  json e = entity(ns, "world", "route/" + std::to_string(r.id), false);
  std::vector<std::array<double, 3>> points;
  if (r.start) points.push_back({r.start->x, r.start->y, r.start->z});
  for (const int id : r.sequence) {
    const auto t = state.tasks().find(id);
    if (t != state.tasks().end()) points.push_back({t->second.x, t->second.y, t->second.z});
  }
  if (r.return_to_start && r.start) points.push_back({r.start->x, r.start->y, r.start->z});
  if (points.size() >= 2) e["lines"].push_back(line(points, 0.05, type_colour(r.type, 0.6)));
  return e;
}

json task_entity(const TaskEntry& t, std::uint64_t ns) {
  json e = entity(ns, "world", "task/" + std::to_string(t.id), false);
  e["cubes"].push_back(box(fox::pose(t.x, t.y, t.z), 0.3, 0.3, 0.3, task_colour(t)));
  e["texts"].push_back(
      text(fox::pose(t.x, t.y, t.z + 0.5),
           fmt::format("T{} {} {}", t.id, t.type, t.state ? to_string(*t.state) : "unassigned")));
  if (t.path.size() >= 2) {
    std::vector<std::array<double, 3>> points;
    for (const auto& p : t.path) points.push_back({p[0], p[1], t.z});
    e["lines"].push_back(line(points, 0.03, task_colour(t)));
  }
  return e;
}

json poi_entity(const PoiEntry& p, std::uint64_t ns) {
  json e = entity(ns, "world", "poi/" + std::to_string(p.tag_id), false);
  if (p.truth) {
    const json at = fox::pose(p.truth->x(), p.truth->y(), p.truth->z());
    e["spheres"].push_back(box(at, 0.25, 0.25, 0.25, fox::color(0.1, 0.9, 0.1, 0.8)));
    e["texts"].push_back(text(fox::pose(p.truth->x(), p.truth->y(), p.truth->z() + 0.4),
                              fmt::format("tag {}", p.tag_id)));
  }
  for (const auto& [robot, est] : p.by_robot) {
    const json at = fox::pose(est.x, est.y, est.z);
    e["spheres"].push_back(box(at, 0.2, 0.2, 0.2, fox::color(1.0, 0.55, 0.0, 0.9)));
    e["texts"].push_back(
        text(fox::pose(est.x, est.y, est.z - 0.4),
             fmt::format("tag {} r{} ({} obs)", p.tag_id, robot, est.observations)));
  }
  return e;
}

}  // namespace

json scene_update(const DashboardState& state, std::uint64_t ns) {
  json entities = json::array();
  for (const auto& [id, r] : state.robots()) {
    entities.push_back(robot_entity(r, ns));
    entities.push_back(route_entity(state, r, ns));
  }
  for (const auto& [id, t] : state.tasks()) entities.push_back(task_entity(t, ns));
  for (const auto& [tag, p] : state.pois()) entities.push_back(poi_entity(p, ns));
  return {{"deletions", json::array()}, {"entities", entities}};
}

}  // namespace tcf::dash

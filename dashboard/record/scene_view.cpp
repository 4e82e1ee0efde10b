#include "dashboard/record/scene_view.hpp"

#include <fmt/format.h>

#include <array>
#include <vector>

#include "dashboard/record/foxglove_json.hpp"
#include "dashboard/state/environment_json.hpp"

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

json line(const std::vector<std::array<double, 3>>& points, double thickness, const json& colour,
          fox::LineType type = fox::LineType::kStrip) {
  json pts = json::array();
  for (const auto& p : points) pts.push_back(fox::vector3(p[0], p[1], p[2]));
  return {{"type", static_cast<int>(type)},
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

// The robot's global path (fleet/path) at its flying or driving height: a thicker line than
// the route, in the robot's colour; an empty entity once the leg ended (Foxglove keeps the
// entity, so the old path must be overwritten, not left out).
json path_entity(const RobotEntry& r, std::uint64_t ns) {
  json e = entity(ns, "world", "path/" + std::to_string(r.id), false);
  const double z = r.pose ? r.pose->z : 0.0;
  std::vector<std::array<double, 3>> points;
  for (const auto& p : r.path) points.push_back({p[0], p[1], z});
  if (points.size() >= 2) e["lines"].push_back(line(points, 0.08, type_colour(r.type, 0.9)));
  return e;
}

/// Drawn height of an obstacle without height_m (unbounded): tall enough to read as a wall.
constexpr double kUnboundedDrawnHeightM = 5.0;

json obstacle_colour(Blocks blocks, double alpha) {
  switch (blocks) {  // as tcf plot: no-fly zones red, ground-only green, walls grey
    case Blocks::kAerial:
      return fox::color(0.83, 0.18, 0.18, alpha);
    case Blocks::kGround:
      return fox::color(0.18, 0.49, 0.20, alpha);
    case Blocks::kAll:
      break;
  }
  return fox::color(0.38, 0.38, 0.38, alpha);
}

// An obstacle as its outline at the ground and at its top joined by its vertical edges, and a
// label "obstacle 3: all, 12 m" (a no-fly zone starts at the ground too: it forbids the
// column of air).
json obstacle_entity(const Obstacle& o, int index, std::uint64_t ns) {
  json e = entity(ns, "world", "obstacle/" + std::to_string(index), false);
  const double top = o.height_m ? *o.height_m : kUnboundedDrawnHeightM;
  std::vector<std::array<double, 3>> bottom, roof;
  double cx = 0.0, cy = 0.0;
  for (const auto& v : o.vertices) {
    bottom.push_back({v.x(), v.y(), 0.0});
    roof.push_back({v.x(), v.y(), top});
    e["lines"].push_back(
        line({{v.x(), v.y(), 0.0}, {v.x(), v.y(), top}}, 0.04, obstacle_colour(o.blocks, 0.9)));
    cx += v.x() / static_cast<double>(o.vertices.size());
    cy += v.y() / static_cast<double>(o.vertices.size());
  }
  e["lines"].push_back(line(bottom, 0.06, obstacle_colour(o.blocks, 1.0), fox::LineType::kLoop));
  e["lines"].push_back(line(roof, 0.06, obstacle_colour(o.blocks, 1.0), fox::LineType::kLoop));
  const std::string height = o.height_m ? fmt::format("{:g} m", *o.height_m) : "unbounded";
  e["texts"].push_back(
      text(fox::pose(cx, cy, top + 0.3),
           fmt::format("obstacle {}: {}, {}", index, to_string(o.blocks), height)));
  return e;
}

/// Drawn height of the occupied map cells (a map has no heights; shelves read as boxes).
constexpr double kMapCellDrawnHeightM = 0.5;

// The occupied map cells as one entity of boxes, one per merged rectangle.
json map_entity(const std::vector<CellBox>& cells, std::uint64_t ns) {
  json e = entity(ns, "world", "map", false);
  for (const auto& c : cells) {
    const json at = fox::pose((c[0] + c[2]) / 2.0, (c[1] + c[3]) / 2.0, kMapCellDrawnHeightM / 2.0);
    e["cubes"].push_back(
        box(at, c[2] - c[0], c[3] - c[1], kMapCellDrawnHeightM, fox::color(0.26, 0.26, 0.26, 0.9)));
  }
  return e;
}

/// An entity's JSON text without its closing timestamp and triangles: "{...,"texts":[...]".
/// Keys are sorted, and "timestamp" and "triangles" (always empty) are the last two.
std::string entity_head(json entity) {
  entity.erase("timestamp");
  entity.erase("triangles");
  std::string text = entity.dump();
  text.pop_back();  // the closing brace
  return text;
}

/// The rest of an entity's text after its head, at time `ns` (as the json dump writes it).
void append_entity_tail(std::string& out, std::uint64_t ns) {
  out += ",\"timestamp\":{\"nsec\":";
  out += std::to_string(ns % 1000000000u);
  out += ",\"sec\":";
  out += std::to_string(ns / 1000000000u);
  out += "},\"triangles\":[]}";
}

}  // namespace

void SceneTracker::consider(const std::string& id, const json& entity) {
  std::string head = entity_head(entity);
  auto& shown = shown_[id];
  if (shown != head) {
    shown = std::move(head);
    changed_[id] = &shown;
  }
}

std::optional<std::string> SceneTracker::update(const DashboardState& state, long long step,
                                                std::uint64_t ns) {
  changed_.clear();
  if (!environment_shown_) {
    // The static world, once: it stays in shown_, so every full scene repeats it.
    environment_shown_ = true;
    const Environment& env = state.environment();
    for (std::size_t i = 0; i < env.obstacles.size(); ++i) {
      consider("obstacle/" + std::to_string(i),
               obstacle_entity(env.obstacles[i], static_cast<int>(i), 0));
    }
    if (env.map) consider("map", map_entity(map_cell_boxes(*env.map), 0));
  }
  const bool structure = state.structure_version() != structure_;
  // Only the POIs estimated since the last call (every estimate of 16T-3R's 2300 rebuilt all
  // 30 entities before); all of them the first time (the scenario's ground truth).
  std::vector<int> pois;
  if (state.poi_version() != pois_) {
    if (pois_ < 0) {
      for (const auto& [tag, p] : state.pois()) pois.push_back(tag);
    } else {
      pois = state.pois_changed_since(version_);
    }
  }
  std::vector<int> robots = structure ? std::vector<int>{} : state.robots_changed_since(version_);
  std::vector<int> tasks = structure ? std::vector<int>{} : state.tasks_changed_since(version_);
  if (structure) {
    for (const auto& [id, r] : state.robots()) robots.push_back(id);
    for (const auto& [id, t] : state.tasks()) tasks.push_back(id);
  }
  structure_ = state.structure_version();
  pois_ = state.poi_version();
  version_ = state.version();
  for (const int id : robots) {
    const auto r = state.robots().find(id);
    if (r == state.robots().end()) continue;
    RobotLook look{r->second.type, r->second.lost, r->second.body_radius_m};
    auto& known = robot_looks_[id];
    if (known != look) {
      known = std::move(look);
      consider("robot/" + std::to_string(id), robot_entity(r->second, 0));
    }
    if (structure) consider("route/" + std::to_string(id), route_entity(state, r->second, 0));
    auto& path_shown = path_generations_[id];
    if (path_shown != r->second.path_generation) {
      path_shown = r->second.path_generation;
      consider("path/" + std::to_string(id), path_entity(r->second, 0));
    }
  }
  for (const int id : tasks) {
    const auto t = state.tasks().find(id);
    if (t != state.tasks().end()) consider("task/" + std::to_string(id), task_entity(t->second, 0));
  }
  for (const int tag : pois) {
    const auto p = state.pois().find(tag);
    if (p != state.pois().end()) consider("poi/" + std::to_string(tag), poi_entity(p->second, 0));
  }
  if (changed_.empty()) return std::nullopt;
  const bool full = last_full_step_ < 0 || step - last_full_step_ >= full_every_;
  if (full) last_full_step_ = step;
  // What json{{"deletions", []}, {"entities", [...]}}.dump() writes, each entity stamped ns.
  std::string out = "{\"deletions\":[],\"entities\":[";
  bool first = true;
  auto append = [&](const std::string& head) {
    if (!first) out += ',';
    first = false;
    out += head;
    append_entity_tail(out, ns);
  };
  if (full) {
    for (const auto& [id, head] : shown_) append(head);
  } else {
    for (const auto& [id, head] : changed_) append(*head);
  }
  out += "]}";
  return out;
}

}  // namespace tcf::dash

#include "common/scenario/task_yaml.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/core/error.hpp"
#include "common/scenario/scenario_validate.hpp"
#include "common/scenario/task_cost.hpp"

namespace tcf {
namespace {

std::optional<double> optional_non_negative(const YamlField& field, const char* key) {
  if (!field.has(key)) return std::nullopt;
  return field.child(key).as_non_negative();
}

}  // namespace

TaskGeometry read_task_geometry(const YamlField& field) {
  TaskGeometry geometry;
  geometry.height_m = optional_non_negative(field, "height_m");
  geometry.width_m = optional_non_negative(field, "width_m");
  geometry.side_m = optional_non_negative(field, "side_m");
  geometry.swath_m = optional_non_negative(field, "swath_m");
  if (geometry.swath_m && *geometry.swath_m <= 0.0) field.child("swath_m").fail("must be > 0");
  if (field.has("heading_rad")) geometry.heading_rad = field.child("heading_rad").as_number();
  return geometry;
}

double read_task_cost(const YamlField& field, TaskType type, const TaskGeometry& geometry) {
  if (field.has("cost")) {
    const double cost = field.child("cost").as_non_negative();
    // Where the geometry fixes the cost (C, D), the two must agree: plan and path are one.
    const auto from_geometry = actuation_cost(type, geometry);
    const bool geometric = type == TaskType::kC || type == TaskType::kD;
    if (geometric && from_geometry && std::fabs(*from_geometry - cost) > 1e-6) {
      field.child("cost").fail(
          fmt::format("{} disagrees with the geometry, which gives {}", cost, *from_geometry));
    }
    return cost;
  }
  std::string missing;
  const auto cost = actuation_cost(type, geometry, &missing);
  if (!cost) field.fail(fmt::format("no 'cost' and no '{}' to compute it from", missing));
  if (!std::isfinite(*cost)) field.fail("the geometry gives an infinite cost");
  return *cost;
}

TaskType read_task_type(const YamlField& field) {
  const auto parsed = task_type_from_string(field.as_string());
  if (!parsed) field.fail(fmt::format("unknown task type '{}'", field.as_string()));
  return *parsed;
}

Task read_task(const YamlField& field) {
  field.expect_map({"id", "type", "location"},
                   {"cost", "prerequisites", "only_robots", TCF_TASK_GEOMETRY_KEYS});
  Task task;
  task.id = field.child("id").as_int();
  task.type = read_task_type(field.child("type"));
  task.location = field.child("location").as_point();
  if (field.has("prerequisites")) task.prerequisites = field.child("prerequisites").as_int_list();
  if (field.has("only_robots")) task.only_robots = field.child("only_robots").as_int_list();
  task.geometry = read_task_geometry(field);
  task.cost = read_task_cost(field, task.type, task.geometry);
  return task;
}

Task parse_task_text(const std::string& yaml_text, const Scenario& scenario) {
  const std::string key = "task";
  YAML::Node node;
  try {
    node = parse_yaml_text(yaml_text, "");
  } catch (const InputError& e) {
    throw InputError(input_error_text("", 0, key, e.what()));
  }
  const YamlField field{node, "", key};
  const Task task = read_task(field);
  // The checks a tasks: entry gets that need no other task (ids are the caller's business).
  const auto problem = task_reference_problem(task, scenario, [](int) { return true; });
  if (problem) field.child(problem->key).fail(problem->reason);
  return task;
}

std::string point_to_yaml(const Eigen::Vector3d& p) {
  if (p.z() == 0.0) return fmt::format("[{}, {}]", p.x(), p.y());
  return fmt::format("[{}, {}, {}]", p.x(), p.y(), p.z());
}

std::string geometry_to_yaml(const TaskGeometry& g) {
  std::string out;
  if (g.height_m) out += fmt::format(", height_m: {}", *g.height_m);
  if (g.width_m) out += fmt::format(", width_m: {}", *g.width_m);
  if (g.side_m) out += fmt::format(", side_m: {}", *g.side_m);
  if (g.swath_m) out += fmt::format(", swath_m: {}", *g.swath_m);
  if (g.heading_rad) out += fmt::format(", heading_rad: {}", *g.heading_rad);
  return out;
}

std::string task_to_yaml(const Task& t) {
  std::string out = fmt::format("{{id: {}, type: {}, location: {}, cost: {}", t.id,
                                to_string(t.type), point_to_yaml(t.location), t.cost);
  if (!t.prerequisites.empty()) {
    out += fmt::format(", prerequisites: [{}]", fmt::join(t.prerequisites, ", "));
  }
  if (!t.only_robots.empty()) {
    out += fmt::format(", only_robots: [{}]", fmt::join(t.only_robots, ", "));
  }
  return out + geometry_to_yaml(t.geometry) + "}";
}

}  // namespace tcf

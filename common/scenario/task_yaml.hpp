#pragma once
// The one reader and writer of a task's fields, shared by tasks: entries, events: adds,
// poi_tasks:, parse_task_text and the scenario writer, so a task means the same wherever
// it is written.
#include <string>

#include "common/scenario/scenario.hpp"
#include "common/scenario/yaml_reader.hpp"

namespace tcf {

/// Keys of a task entry besides id, type and location.
#define TCF_TASK_GEOMETRY_KEYS "height_m", "width_m", "side_m", "heading_rad", "swath_m"

/// The geometry keys present in `field` (Table 4.1), each checked.
TaskGeometry read_task_geometry(const YamlField& field);

/// c_j: `cost:` if given (for C, D it must agree with the geometry), else computed from the
/// geometry (eq. 4.35); fails naming the missing key.
double read_task_cost(const YamlField& field, TaskType type, const TaskGeometry& geometry);

/// `type:` as a task type, failing with "unknown task type 'Q'".
TaskType read_task_type(const YamlField& field);

/// A tasks: entry (also an events: add).
Task read_task(const YamlField& field);

/// "[x, y]" (z = 0) or "[x, y, z]", shortest round-trip numbers.
std::string point_to_yaml(const Eigen::Vector3d& p);

/// ", height_m: h, ..." for each geometry key that is set (empty if none).
std::string geometry_to_yaml(const TaskGeometry& geometry);

}  // namespace tcf

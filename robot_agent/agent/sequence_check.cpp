#include "robot_agent/agent/sequence_check.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/dds/sequence.hpp"

namespace tcf::agent {
namespace {
std::optional<double> flagged(bool has, double value) {
  return has ? std::optional<double>(value) : std::nullopt;
}
}  // namespace

Checked<TaskSequence> check_sequence(const tcf_msg_TaskSequence& msg, int robot_id) {
  if (msg.robot_id != robot_id) return fmt::format("addressed to robot {}", msg.robot_id);
  if (msg.plan_id <= 0) return std::string("plan id must be > 0");
  if (!std::isfinite(msg.planned_usage_m)) return std::string("non-finite planned usage");
  TaskSequence sequence;
  sequence.plan_id = msg.plan_id;
  sequence.planned_usage_m = msg.planned_usage_m;
  sequence.return_to_start = msg.return_to_start;
  std::set<int> ids;
  for (const tcf_msg_TaskSpec& spec : dds::view(msg.tasks)) {
    const auto type = task_type_from_string(dds::text(spec.type));
    if (!type) return fmt::format("task {}: unknown type '{}'", spec.id, dds::text(spec.type));
    if (!ids.insert(spec.id).second) return fmt::format("task {} appears twice", spec.id);
    const tcf_msg_TaskGeometry& g = spec.geometry;
    for (const double v : {spec.x, spec.y, spec.z, spec.cost_m, g.height_m, g.width_m, g.side_m,
                           g.heading_rad, g.swath_m}) {
      if (!std::isfinite(v)) return fmt::format("task {}: non-finite number", spec.id);
    }
    Task task;
    task.id = spec.id;
    task.type = *type;
    task.location = Eigen::Vector3d(spec.x, spec.y, spec.z);
    task.cost = spec.cost_m;
    for (const int32_t p : dds::view(spec.prerequisites)) task.prerequisites.push_back(p);
    task.geometry.height_m = flagged(g.has_height, g.height_m);
    task.geometry.width_m = flagged(g.has_width, g.width_m);
    task.geometry.side_m = flagged(g.has_side, g.side_m);
    task.geometry.heading_rad = flagged(g.has_heading, g.heading_rad);
    task.geometry.swath_m = flagged(g.has_swath, g.swath_m);
    if (spec.wait_before_travel) sequence.wait_before_travel.insert(task.id);
    sequence.tasks.push_back(std::move(task));
  }
  return sequence;
}

}  // namespace tcf::agent

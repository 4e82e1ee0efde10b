#include "coordinator/mission/mission_planner.hpp"

#include <algorithm>
#include <cmath>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::mission {
namespace {
// Two of the largest robot radius of the fleet.
double area_margin_m(const Scenario& scenario) {
  double margin = 0.0;
  for (const Robot& robot : scenario.robots) {
    margin = std::max(margin, 2.0 * scenario.params(robot.type).radius_m);
  }
  return margin;
}

// Does `task` lie in the working area of one of its prerequisites: the L x L square of a
// raster (C) or patrol (D) task, grown by `margin` (area_margin_m)?
bool in_prerequisite_area(const Scenario& scenario, const Task& task, double margin) {
  for (const int id : task.prerequisites) {
    const int index = scenario.task_index(id);
    if (index < 0) continue;
    const Task& p = scenario.tasks[static_cast<std::size_t>(index)];
    if ((p.type != TaskType::kC && p.type != TaskType::kD) || !p.geometry.side_m) continue;
    const double half = *p.geometry.side_m / 2.0 + margin;
    if (std::abs(task.location.x() - p.location.x()) <= half &&
        std::abs(task.location.y() - p.location.y()) <= half) {
      return true;
    }
  }
  return false;
}

// The task's parameters as the agent needs them; strings point into the scenario.
tcf_msg_TaskSpec to_spec(const Scenario& scenario, const Task& task, double margin,
                         std::vector<int32_t>& prerequisites) {
  tcf_msg_TaskSpec spec{};
  spec.id = task.id;
  spec.type = const_cast<char*>(to_string(task.type));  // static string, only read
  spec.x = task.location.x();
  spec.y = task.location.y();
  spec.z = task.location.z();
  spec.cost_m = task.cost;
  prerequisites.assign(task.prerequisites.begin(), task.prerequisites.end());
  dds::borrow(spec.prerequisites, prerequisites);
  spec.wait_before_travel = in_prerequisite_area(scenario, task, margin);
  const TaskGeometry& g = task.geometry;
  spec.geometry.has_height = g.height_m.has_value();
  spec.geometry.height_m = g.height_m.value_or(0.0);
  spec.geometry.has_width = g.width_m.has_value();
  spec.geometry.width_m = g.width_m.value_or(0.0);
  spec.geometry.has_side = g.side_m.has_value();
  spec.geometry.side_m = g.side_m.value_or(0.0);
  spec.geometry.has_heading = g.heading_rad.has_value();
  spec.geometry.heading_rad = g.heading_rad.value_or(0.0);
  spec.geometry.has_swath = g.swath_m.has_value();
  spec.geometry.swath_m = g.swath_m.value_or(0.0);
  return spec;
}
}  // namespace

MissionPlanner::MissionPlanner(const dds::Participant& participant, const Scenario& scenario,
                               const alloc::AllocatorOptions& options, int plan_id)
    : scenario_(scenario),
      options_(options),
      plan_id_(plan_id),
      status_topic_(participant, topics::kMissionStatus),
      status_writer_(participant, status_topic_, dds::qos::latched()),
      task_status_topic_(participant, topics::kTaskStatus),
      // Every cancel kept for a late reader (a recording), as the agents' statuses.
      task_status_writer_(participant, task_status_topic_, dds::qos::task_status()) {
  sequence_topics_.reserve(scenario.robots.size());
  sequence_writers_.reserve(scenario.robots.size());
  for (const Robot& robot : scenario.robots) {
    sequence_topics_.emplace_back(participant, topics::task_sequence(robot.id));
    sequence_writers_.emplace_back(participant, sequence_topics_.back(), dds::qos::latched());
  }
}

const alloc::AllocationResult& MissionPlanner::allocate(Rng& rng) {
  result_ = alloc::allocate(scenario_, options_, rng);
  return result_;
}

std::map<int, std::vector<int>> MissionPlanner::sequences() const {
  std::map<int, std::vector<int>> out;
  for (const alloc::RobotPlan& plan : result_.robots) out[plan.robot_id] = plan.task_ids;
  return out;
}

void MissionPlanner::publish_sequences() {
  std::map<int, double> usage;
  for (const alloc::RobotPlan& p : result_.robots) usage[p.robot_id] = p.usage;
  publish_plan(plan_id_, sequences(), usage, 0);
  publish_status({tcf_msg_MISSION_RUNNING, 0, "", 0});
}

void MissionPlanner::publish_plan(int plan_id, const std::map<int, std::vector<int>>& sequences,
                                  const std::map<int, double>& planned_usage_m, long long step) {
  plan_id_ = plan_id;
  const double margin = area_margin_m(scenario_);  // once a plan: O(T + R), not O(T R)
  for (std::size_t r = 0; r < scenario_.robots.size(); ++r) {
    const int robot_id = scenario_.robots[r].id;
    const auto it = sequences.find(robot_id);
    if (it == sequences.end()) continue;  // lost: its agent is gone
    std::vector<tcf_msg_TaskSpec> specs;
    std::vector<std::vector<int32_t>> prerequisites(it->second.size());
    for (std::size_t i = 0; i < it->second.size(); ++i) {
      const Task& task =
          scenario_.tasks[static_cast<std::size_t>(scenario_.task_index(it->second[i]))];
      specs.push_back(to_spec(scenario_, task, margin, prerequisites[i]));
    }
    tcf_msg_TaskSequence msg{};
    msg.robot_id = robot_id;
    msg.plan_id = plan_id_;
    const auto usage = planned_usage_m.find(robot_id);
    msg.planned_usage_m = usage != planned_usage_m.end() ? usage->second : 0.0;
    msg.return_to_start = scenario_.return_to_start;
    dds::borrow(msg.tasks, specs);
    msg.step = step;
    sequence_writers_[r].write(msg);
  }
}

void MissionPlanner::publish_status(const MissionProgress& progress) {
  const std::string algorithm = alloc::to_string(options_.algorithm);
  tcf_msg_MissionStatus msg{};
  msg.plan_id = plan_id_;
  msg.state = progress.state;
  msg.scenario = dds::borrow(scenario_.name);
  msg.algorithm = dds::borrow(algorithm);
  msg.tasks_total = static_cast<int32_t>(scenario_.tasks.size());
  msg.tasks_assigned = result_.allocated_tasks;
  msg.tasks_done = progress.tasks_done;
  msg.planned_makespan_s = result_.makespan_s;
  msg.total_cost_m = result_.total_cost;
  msg.reason = dds::borrow(progress.reason);
  msg.step = progress.step;
  status_writer_.write(msg);
}

}  // namespace tcf::mission

namespace tcf::mission {

void MissionPlanner::publish_task_state(int task_id, int robot_id, tcf_msg_TaskState state,
                                        long long step) {
  tcf_msg_TaskStatus msg{};
  msg.task_id = task_id;
  msg.robot_id = robot_id;
  msg.plan_id = plan_id_;
  msg.state = state;
  msg.start_step = -1;
  msg.finish_step = -1;
  msg.step = step;
  task_status_writer_.write(msg);
}

}  // namespace tcf::mission

#include "coordinator/mission/fleet_sample_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "common/dds/finite.hpp"
#include "common/dds/sample_check.hpp"
#include "common/dds/sequence.hpp"

namespace tcf::mission {
namespace {
std::optional<TaskPhase> phase_of(tcf_msg_TaskState state) {
  switch (state) {
    case tcf_msg_TASK_ASSIGNED:
      return TaskPhase::kAssigned;
    case tcf_msg_TASK_TRAVELLING:
      return TaskPhase::kTravelling;
    case tcf_msg_TASK_WAITING:
      return TaskPhase::kWaiting;
    case tcf_msg_TASK_ACTIVE:
      return TaskPhase::kActive;
    case tcf_msg_TASK_DONE:
      return TaskPhase::kDone;
    case tcf_msg_TASK_FAILED:
      return TaskPhase::kFailed;
    case tcf_msg_TASK_CANCELLED:
      return TaskPhase::kCancelled;
  }
  return std::nullopt;
}

// One robot of a snapshot; `seen` marks scenario robots already listed (ids unique).
std::optional<std::string> check_robot(const tcf_msg_RobotTruth& r, const Scenario& scenario,
                                       std::vector<bool>& seen) {
  if (!dds::finite(r.pose) || !std::isfinite(r.usage_m) || !std::isfinite(r.travelled_m)) {
    return fmt::format("robot {} has a non-finite pose", r.robot_id);
  }
  const int index = scenario.robot_index(r.robot_id);
  if (index < 0) return fmt::format("unknown robot id {}", r.robot_id);
  if (seen[static_cast<std::size_t>(index)]) {
    return fmt::format("robots: robot {} listed twice", r.robot_id);
  }
  seen[static_cast<std::size_t>(index)] = true;
  if (!dds::finite(r.velocity) || !std::isfinite(r.radius_m) || !(r.radius_m > 0.0) ||
      !std::isfinite(r.body_radius_m) || !(r.body_radius_m >= 0.0)) {
    return fmt::format("robot {}: non-finite velocity or bad radius_m/body_radius_m", r.robot_id);
  }
  if (!dds::known(r.phase)) {
    return fmt::format("robot {}: unknown phase {}", r.robot_id, static_cast<int>(r.phase));
  }
  if (r.task_id < -1) return fmt::format("robot {}: task_id {} < -1", r.robot_id, r.task_id);
  if (r.poi_revision < 0) {
    return fmt::format("robot {}: negative poi_revision {}", r.robot_id, r.poi_revision);
  }
  return std::nullopt;
}
// Whether each of `ids` (ascending) is a task of the mission. A lookup per id would scan the
// tasks for each (Scenario::task_index finds id j at index j only): one sorted copy of the
// task ids keeps a 4000-task snapshot at O(T log T) per step instead of O(T^2).
std::optional<std::string> check_known_tasks(const std::vector<int>& ids,
                                             const Scenario& scenario) {
  if (ids.empty()) return std::nullopt;
  std::vector<int> known;
  known.reserve(scenario.tasks.size());
  for (const Task& t : scenario.tasks) known.push_back(t.id);
  std::sort(known.begin(), known.end());
  auto from = known.begin();
  for (const int id : ids) {
    from = std::lower_bound(from, known.end(), id);
    if (from == known.end() || *from != id)
      return fmt::format("done_tasks: unknown task id {}", id);
  }
  return std::nullopt;
}
}  // namespace

std::optional<std::string> check_announce(const tcf_msg_RobotAnnounce& msg,
                                          const Scenario& scenario) {
  const int index = scenario.robot_index(msg.robot_id);
  if (index < 0) return fmt::format("unknown robot id {}", msg.robot_id);
  const Robot& robot = scenario.robots[static_cast<std::size_t>(index)];
  if (dds::text(msg.type) != to_string(robot.type)) {
    return fmt::format("robot {}: type '{}' but the scenario says '{}'", msg.robot_id,
                       dds::text(msg.type), to_string(robot.type));
  }
  // capacity_m is +inf when unlimited (eq. 3.14), never NaN or negative.
  if (!dds::finite(msg.start) || !(msg.capacity_m >= 0.0)) {
    return fmt::format("robot {}: non-finite start pose or capacity_m {}", msg.robot_id,
                       msg.capacity_m);
  }
  return std::nullopt;
}

std::optional<std::string> check_state(const tcf_msg_RobotState& msg, const Scenario& scenario) {
  if (scenario.robot_index(msg.robot_id) < 0) return std::string("robot_id not in the scenario");
  if (!dds::finite(msg.pose) || !std::isfinite(msg.usage_m) || !dds::finite(msg.velocity)) {
    return std::string("non-finite pose, velocity or usage_m");
  }
  if (msg.step < 0 || msg.plan_id < 0 || msg.tasks_done < 0 || msg.no_progress_events < 0) {
    return fmt::format("negative step {}, plan_id {}, tasks_done {} or no_progress_events {}",
                       msg.step, msg.plan_id, msg.tasks_done, msg.no_progress_events);
  }
  if (msg.current_task < -1) return fmt::format("current_task {} < -1", msg.current_task);
  return std::nullopt;
}

Checked<TaskPhase> check_status(const tcf_msg_TaskStatus& msg, const Scenario& scenario) {
  if (scenario.task_index(msg.task_id) < 0) return fmt::format("unknown task id {}", msg.task_id);
  if (scenario.robot_index(msg.robot_id) < 0) {
    return fmt::format("task {}: unknown robot id {}", msg.task_id, msg.robot_id);
  }
  const auto phase = phase_of(msg.state);
  if (!phase) {
    return fmt::format("task {}: unknown state {}", msg.task_id, static_cast<int>(msg.state));
  }
  if (msg.start_step < -1 || msg.finish_step < -1 || msg.plan_id < 0) {
    return fmt::format("task {}: start_step {}, finish_step {} below -1 or negative plan_id {}",
                       msg.task_id, msg.start_step, msg.finish_step, msg.plan_id);
  }
  if (!std::isfinite(msg.usage_m)) return fmt::format("task {}: non-finite usage_m", msg.task_id);
  return *phase;
}

std::optional<std::string> check_truth(const tcf_msg_TruthSnapshot& msg, const Scenario& scenario,
                                       TruthParts parts) {
  if (auto reason = dds::check_truth_header(msg)) return reason;
  long long previous = -1;  // ids >= 0 and strictly ascending: unique without a set
  for (const int32_t id : dds::view(msg.lost_robots)) {
    if (id <= previous) {
      return fmt::format("lost_robots: {} after {} (not strictly ascending)", id, previous);
    }
    if (scenario.robot_index(id) < 0) return fmt::format("unknown lost robot id {}", id);
    previous = id;
  }
  if (msg.end_reason != nullptr &&
      strnlen(msg.end_reason, kMaxEndReasonChars + 1) > kMaxEndReasonChars) {
    return fmt::format("end_reason longer than {} characters", kMaxEndReasonChars);
  }
  // The sim lists every robot of the mission: a list of another length is read whole even
  // between holds (O(1) to notice), and refused.
  const std::size_t fleet = scenario.robots.size();
  if (parts.robots || msg.robots._length != fleet) {
    std::vector<bool> seen(fleet, false);
    for (const tcf_msg_RobotTruth& r : dds::view(msg.robots)) {
      if (auto reason = check_robot(r, scenario, seen)) return reason;
    }
    if (msg.robots._length != fleet) {
      return fmt::format("robots: {} listed, the mission has {}", msg.robots._length, fleet);
    }
  }
  if (!parts.done_tasks) return std::nullopt;
  previous = -1;
  std::vector<int> elsewhere;  // ids not at their own index in the mission's tasks
  for (const int32_t id : dds::view(msg.done_tasks)) {
    if (id <= previous) {
      return fmt::format("done_tasks: {} after {} (not strictly ascending)", id, previous);
    }
    previous = id;
    if (static_cast<std::size_t>(id) >= scenario.tasks.size() ||
        scenario.tasks[static_cast<std::size_t>(id)].id != id) {
      elsewhere.push_back(id);
    }
  }
  return check_known_tasks(elsewhere, scenario);
}

}  // namespace tcf::mission

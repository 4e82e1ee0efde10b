#include "common/dds/sample_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <utility>
#include <vector>

#include "common/dds/finite.hpp"
#include "common/dds/sequence.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::dds {
namespace {
using dds::known;  // the exported overload (AgentPhase), beside the ones below
using Reason = std::optional<std::string>;

std::size_t length(const char* text, std::size_t limit) {
  return text == nullptr ? 0 : strnlen(text, limit + 1);
}

Reason check_text(const char* text, const char* field) {
  if (length(text, kMaxSampleTextChars) <= kMaxSampleTextChars) return std::nullopt;
  return fmt::format("{}: longer than {} characters", field, kMaxSampleTextChars);
}

// Ids of a list: at most kMaxSampleItems, each >= 0.
Reason check_ids(const dds_sequence_long& seq, const char* field) {
  if (seq._length > kMaxSampleItems) {
    return fmt::format("{}: {} entries (> {})", field, seq._length, kMaxSampleItems);
  }
  for (const int32_t id : dds::view(seq)) {
    if (id < 0) return fmt::format("{}: negative id {}", field, id);
  }
  return std::nullopt;
}

// Compared as integers: a received enum may hold any 32-bit value.
bool known(tcf_msg_TaskState s) {
  return static_cast<int>(s) >= tcf_msg_TASK_ASSIGNED &&
         static_cast<int>(s) <= tcf_msg_TASK_CANCELLED;
}
bool known(tcf_msg_MissionState s) {
  return static_cast<int>(s) >= tcf_msg_MISSION_ALLOCATING &&
         static_cast<int>(s) <= tcf_msg_MISSION_ABORTED;
}

Reason check_task(const tcf_msg_TaskSpec& t) {
  if (t.id < 0) return fmt::format("tasks: negative task id {}", t.id);
  if (!task_type_from_string(dds::text(t.type))) {
    return fmt::format("tasks: task {} has unknown type '{}'", t.id,
                       dds::text(t.type).substr(0, 20));
  }
  const tcf_msg_TaskGeometry& g = t.geometry;
  bool finite =
      std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z) && std::isfinite(t.cost_m);
  using Flagged = std::pair<bool, double>;
  for (const auto& [has, value] :
       {Flagged{g.has_height, g.height_m}, Flagged{g.has_width, g.width_m},
        Flagged{g.has_side, g.side_m}, Flagged{g.has_heading, g.heading_rad},
        Flagged{g.has_swath, g.swath_m}}) {
    finite = finite && (!has || std::isfinite(value));
  }
  if (!finite)
    return fmt::format("tasks: task {} has a non-finite location, cost or geometry", t.id);
  return check_ids(t.prerequisites, "tasks.prerequisites");
}

Reason check_robot(const tcf_msg_RobotTruth& r) {
  if (r.robot_id < 0) return fmt::format("robots: negative robot id {}", r.robot_id);
  if (!robot_type_from_string(dds::text(r.type))) {
    return fmt::format("robots: robot {} has unknown type '{}'", r.robot_id,
                       dds::text(r.type).substr(0, 20));
  }
  if (!dds::finite(r.pose) || !dds::finite(r.velocity) || !std::isfinite(r.usage_m) ||
      !std::isfinite(r.travelled_m)) {
    return fmt::format("robots: robot {} has a non-finite pose, velocity, usage or distance",
                       r.robot_id);
  }
  if (!std::isfinite(r.radius_m) || !(r.radius_m > 0.0) || !std::isfinite(r.body_radius_m) ||
      !(r.body_radius_m >= 0.0)) {
    return fmt::format("robots: robot {} has a bad radius_m or body_radius_m", r.robot_id);
  }
  if (!known(r.phase)) {
    return fmt::format("robots: robot {} has unknown phase {}", r.robot_id,
                       static_cast<int>(r.phase));
  }
  if (r.task_id < -1) return fmt::format("robots: robot {} has task_id {}", r.robot_id, r.task_id);
  return std::nullopt;
}
// A list of at most kMaxSampleItems, each element valid (`check`), each id (`id_of`) once.
template <class Seq, class Check, class IdOf>
Reason check_listed(const Seq& seq, const char* field, const char* noun, Check check, IdOf id_of) {
  if (seq._length > kMaxSampleItems) {
    return fmt::format("{}: {} entries (> {})", field, seq._length, kMaxSampleItems);
  }
  std::vector<int> ids;
  ids.reserve(seq._length);
  for (const auto& element : dds::view(seq)) {
    if (Reason reason = check(element)) return reason;
    ids.push_back(id_of(element));
  }
  std::sort(ids.begin(), ids.end());
  if (const auto twice = std::adjacent_find(ids.begin(), ids.end()); twice != ids.end()) {
    return fmt::format("{}: {} {} listed twice", field, noun, *twice);
  }
  return std::nullopt;
}
}  // namespace

std::optional<std::string> check_sample(const tcf_msg_RobotAnnounce& m) {
  if (m.robot_id < 0) return fmt::format("robot_id: negative ({})", m.robot_id);
  if (!robot_type_from_string(dds::text(m.type))) {
    return fmt::format("type: unknown robot type '{}'", dds::text(m.type).substr(0, 20));
  }
  if (!dds::finite(m.start)) return std::string("start: non-finite pose");
  // +inf is an unlimited capacity (eq. 3.14); NaN and negative values are not capacities.
  if (!(m.capacity_m >= 0.0)) return fmt::format("capacity_m: {} is not >= 0", m.capacity_m);
  return std::nullopt;
}

std::optional<std::string> check_sample(const tcf_msg_RobotState& m) {
  if (m.robot_id < 0) return fmt::format("robot_id: negative ({})", m.robot_id);
  if (m.plan_id < 0 || m.step < 0 || m.tasks_done < 0 || m.no_progress_events < 0) {
    return fmt::format("plan_id {}, step {}, tasks_done {} or no_progress_events {} negative",
                       m.plan_id, m.step, m.tasks_done, m.no_progress_events);
  }
  if (!dds::finite(m.pose) || !dds::finite(m.velocity)) {
    return std::string("pose: non-finite pose or velocity");
  }
  if (!std::isfinite(m.usage_m)) return std::string("usage_m: not finite");
  if (m.current_task < -1) return fmt::format("current_task: {} < -1", m.current_task);
  return std::nullopt;
}

std::optional<std::string> check_sample(const tcf_msg_RobotPath& m) {
  if (m.robot_id < 0) return fmt::format("robot_id: negative ({})", m.robot_id);
  if (m.plan_id < 0 || m.step < 0 || m.revision < 0) {
    return fmt::format("plan_id {}, step {} or revision {} negative", m.plan_id, m.step,
                       m.revision);
  }
  if (m.task_id < -1) return fmt::format("task_id: {} < -1", m.task_id);
  if (m.waypoints._length > kMaxSampleItems) {
    return fmt::format("waypoints: {} entries (> {})", m.waypoints._length, kMaxSampleItems);
  }
  if (m.waypoints._length == 1) return std::string("waypoints: a path of one point");
  for (const tcf_msg_Point2& p : dds::view(m.waypoints)) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::string("waypoints: not finite");
  }
  return std::nullopt;
}

std::optional<std::string> check_sample(const tcf_msg_TaskSequence& m) {
  if (m.robot_id < 0) return fmt::format("robot_id: negative ({})", m.robot_id);
  if (m.plan_id <= 0) return fmt::format("plan_id: {} is not > 0", m.plan_id);
  if (!std::isfinite(m.planned_usage_m)) return std::string("planned_usage_m: not finite");
  return check_listed(m.tasks, "tasks", "task", check_task, [](const auto& t) { return t.id; });
}

std::optional<std::string> check_sample(const tcf_msg_TaskStatus& m) {
  if (m.task_id < 0 || m.robot_id < 0 || m.plan_id < 0) {
    return fmt::format("task_id {}, robot_id {} or plan_id {} negative", m.task_id, m.robot_id,
                       m.plan_id);
  }
  if (!known(m.state)) return fmt::format("state: unknown value {}", static_cast<int>(m.state));
  if (m.start_step < -1 || m.finish_step < -1) {
    return fmt::format("start_step {} or finish_step {} < -1", m.start_step, m.finish_step);
  }
  if (!std::isfinite(m.usage_m)) return std::string("usage_m: not finite");
  return std::nullopt;
}

std::optional<std::string> check_sample(const tcf_msg_MissionStatus& m) {
  if (m.plan_id < 0) return fmt::format("plan_id: negative ({})", m.plan_id);
  if (!known(m.state)) return fmt::format("state: unknown value {}", static_cast<int>(m.state));
  using Text = std::pair<const char*, const char*>;
  for (const auto& [text, field] :
       {Text{m.scenario, "scenario"}, Text{m.algorithm, "algorithm"}, Text{m.reason, "reason"}}) {
    if (Reason reason = check_text(text, field)) return reason;
  }
  if (m.tasks_total < 0 || m.tasks_assigned < 0 || m.tasks_done < 0) {
    return fmt::format("tasks_total {}, tasks_assigned {} or tasks_done {} negative", m.tasks_total,
                       m.tasks_assigned, m.tasks_done);
  }
  // +inf is allowed (a plan that covers no task has no finite makespan), NaN is not.
  if (!(m.planned_makespan_s >= 0.0) || !(m.total_cost_m >= 0.0)) {
    return fmt::format("planned_makespan_s {} or total_cost_m {} is not >= 0", m.planned_makespan_s,
                       m.total_cost_m);
  }
  return std::nullopt;
}

std::optional<std::string> check_sample(const tcf_msg_PoiEstimate& m) {
  if (m.robot_id < 0) return fmt::format("robot_id: negative ({})", m.robot_id);
  if (m.tag_id < -1 || m.tag_id > kMaxPoiTagId) {
    return fmt::format("tag_id: {} not in tag36h11 (0..{}) or -1", m.tag_id, kMaxPoiTagId);
  }
  bool finite = std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.z);
  for (const double c : m.covariance_m2) finite = finite && std::isfinite(c);
  if (!finite) return std::string("x, y, z or covariance_m2: not finite");
  if (m.observations < 1) return fmt::format("observations: {} is not >= 1", m.observations);
  if (m.step < 0) return fmt::format("step: negative ({})", m.step);
  return std::nullopt;
}

bool known(tcf_msg_AgentPhase p) {
  return static_cast<int>(p) >= tcf_msg_PHASE_IDLE && static_cast<int>(p) <= tcf_msg_PHASE_ACTIVE;
}

std::optional<std::string> check_truth_header(const tcf_msg_TruthSnapshot& m) {
  if (m.step < 0 || m.plan_id < 0) {
    return fmt::format("step {} or plan_id {} negative", m.step, m.plan_id);
  }
  if (!std::isfinite(m.time_s) || m.time_s < 0.0 || !std::isfinite(m.dt_s) || !(m.dt_s > 0.0)) {
    return fmt::format("time_s {} must be finite and >= 0, dt_s {} finite and > 0", m.time_s,
                       m.dt_s);
  }
  // The sim writes 1e9 rather than infinity when no pair exists (a single robot).
  if (!std::isfinite(m.min_separation_m) || m.min_separation_m < 0.0 ||
      !std::isfinite(m.min_clearance_m)) {
    return fmt::format("min_separation_m {} or min_clearance_m {} not finite (or negative)",
                       m.min_separation_m, m.min_clearance_m);
  }
  // Negative when a body overlapped an obstacle (reported, not rejected), 1e9 without one.
  if (!std::isfinite(m.min_obstacle_clearance_m)) {
    return fmt::format("min_obstacle_clearance_m {} not finite", m.min_obstacle_clearance_m);
  }
  return std::nullopt;
}

std::optional<std::string> check_sample(const tcf_msg_TruthSnapshot& m) {
  if (Reason reason = check_truth_header(m)) return reason;
  if (Reason reason = check_listed(m.robots, "robots", "robot", check_robot,
                                   [](const auto& r) { return r.robot_id; })) {
    return reason;
  }
  if (Reason reason = check_ids(m.lost_robots, "lost_robots")) return reason;
  if (Reason reason = check_ids(m.done_tasks, "done_tasks")) return reason;
  const auto done = dds::view(m.done_tasks);
  if (const auto back = std::adjacent_find(done.begin(), done.end(), std::greater_equal<>());
      back != done.end()) {
    return fmt::format("done_tasks: {} after {} (not strictly ascending)", *(back + 1), *back);
  }
  return check_text(m.end_reason, "end_reason");
}

std::optional<std::string> check_sample(const tcf_msg_MissionReplan& m) {
  if (m.plan_id < 0 || m.step < 0) {
    return fmt::format("plan_id {} or step {} negative", m.plan_id, m.step);
  }
  if (!(m.runtime_s >= 0.0) || !std::isfinite(m.runtime_s)) {
    return fmt::format("runtime_s: {} is not finite and >= 0", m.runtime_s);
  }
  using List = std::pair<const dds_sequence_long*, const char*>;
  for (const auto& [seq, field] :
       {List{&m.tasks_moved, "tasks_moved"}, List{&m.tasks_added, "tasks_added"},
        List{&m.tasks_cancelled, "tasks_cancelled"}, List{&m.unallocatable, "unallocatable"}}) {
    if (Reason reason = check_ids(*seq, field)) return reason;
  }
  return check_text(m.reason, "reason");
}

std::optional<std::string> check_sample(const tcf_msg_TaskRequestReply& m) {
  // As coordinator/mission/request_check.cpp: only ids of 1..200 characters are answered.
  const std::size_t n = length(m.request_id, 200);
  if (n < 1 || n > 200) return std::string("request_id: must have 1 to 200 characters");
  // task_id echoes the request (a rejected cancel may name any id): any value is shown as is.
  if (m.plan_id < 0 || m.robot_id < -1 || m.step < -1) {
    return fmt::format("plan_id {} negative, robot_id {} or step {} < -1", m.plan_id, m.robot_id,
                       m.step);
  }
  return check_text(m.reason, "reason");
}

}  // namespace tcf::dds

#include "coordinator/mission/online_mission.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <sstream>

#include "common/core/clock.hpp"
#include "common/core/error.hpp"
#include "coordinator/allocation/replan.hpp"

namespace tcf::mission {
namespace {
bool contains(const std::vector<int>& ids, int id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}
}  // namespace

OnlineMission::OnlineMission(const Scenario& scenario,
                             const std::map<int, std::vector<int>>& first_plan,
                             const alloc::ProblemOptions& problem, std::uint64_t seed)
    : mission_(scenario),
      tracker_(scenario, first_plan),
      problem_(problem),
      reach_(mission_, problem_),
      rng_(seed + 1) {}

// Whether one of the first `visible` queued requests adds (cancels) the task.
bool OnlineMission::queued_add(int task_id, std::size_t visible) const {
  const auto end = queued_.begin() + static_cast<std::ptrdiff_t>(std::min(visible, queued_.size()));
  return std::any_of(queued_.begin(), end,
                     [&](const QueuedRequest& q) { return q.task && q.task->id == task_id; });
}

bool OnlineMission::queued_cancel(int task_id, std::size_t visible) const {
  const auto end = queued_.begin() + static_cast<std::ptrdiff_t>(std::min(visible, queued_.size()));
  return std::any_of(queued_.begin(), end, [&](const QueuedRequest& q) {
    return q.request.cancel && q.request.task_id == task_id;
  });
}

// `visible`: the queued requests applied before this one (it may build on them); a task id
// is a duplicate of any queued add.
std::optional<std::string> OnlineMission::check_add(const Task& task, std::size_t visible) const {
  if (tracker_.find(task.id) != nullptr || queued_add(task.id, queued_.size())) {
    return fmt::format("task.id: duplicate task id {}", task.id);
  }
  for (const int p : task.prerequisites) {
    const TaskRecord* record = tracker_.find(p);
    if (record == nullptr && !queued_add(p, visible)) {
      return fmt::format("task.prerequisites: unknown task {}", p);
    }
    if ((record != nullptr && record->phase == TaskPhase::kCancelled) ||
        queued_cancel(p, visible)) {
      return fmt::format("task.prerequisites: task {} is cancelled", p);
    }
  }
  const double s_min = problem_.min_suitability.value_or(mission_.min_suitability);
  std::vector<const Robot*> may_take;
  for (const Robot& robot : mission_.robots) {
    if (lost_.contains(robot.id)) continue;
    if (!task.only_robots.empty() && !contains(task.only_robots, robot.id)) continue;
    if (!problem_.constraints.suitability ||
        mission_.suitability_of(robot.type, task.type) >= s_min) {
      may_take.push_back(&robot);
    }
  }
  if (may_take.empty()) {
    return fmt::format("task.type: no live robot is suitable for a type {} task (s_min {})",
                       to_string(task.type), s_min);
  }
  return reach_.refusal(task, may_take, fleet_at_hold_, hold_time_s_);
}

// A task whose add waits for the same hold can be cancelled: the queue applies in order.
std::optional<std::string> OnlineMission::check_cancel(int task_id, std::size_t visible) const {
  if (queued_cancel(task_id, visible)) {
    return fmt::format("task_id: task {} is already cancelled", task_id);
  }
  const TaskRecord* record = tracker_.find(task_id);
  if (record == nullptr && queued_add(task_id, visible)) return std::nullopt;
  if (record == nullptr) return fmt::format("task_id: unknown task {}", task_id);
  if (record->phase == TaskPhase::kDone) return fmt::format("task_id: task {} is done", task_id);
  if (record->phase == TaskPhase::kCancelled) {
    return fmt::format("task_id: task {} is already cancelled", task_id);
  }
  return std::nullopt;
}

std::optional<std::string> OnlineMission::check_and_queue(const TaskRequestIn& request) {
  QueuedRequest queued{request, std::nullopt, TaskSource::kRequest};
  if (request.cancel) {
    if (auto reason = check_cancel(request.task_id, queued_.size())) return reason;
  } else {
    try {
      queued.task = parse_task_text(request.task_yaml, mission_);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    if (auto reason = check_add(*queued.task, queued_.size())) return reason;
  }
  queued_.push_back(std::move(queued));
  return std::nullopt;
}

bool OnlineMission::is_queued(const std::string& request_id) const {
  return std::any_of(queued_.begin(), queued_.end(),
                     [&](const QueuedRequest& q) { return q.request.request_id == request_id; });
}

void OnlineMission::add_task(const Task& task, TaskSource source, long long step, int source_tag) {
  mission_.tasks.push_back(task);
  tracker_.add_task(task, source, step, source_tag);
  added_.push_back(task.id);
}

// poi_tasks: a task per tag whose fused estimate has enough observations; a task not
// started yet follows its tag's estimate when it moves more than relocate_m.
std::vector<std::string> OnlineMission::apply_poi_tasks(
    const std::vector<perception::PoiEstimate>& fused, long long step, ReplanRecord& record) {
  std::vector<std::string> changes;
  if (!mission_.poi_tasks) return changes;
  const PoiTaskRule& rule = *mission_.poi_tasks;
  for (const perception::PoiEstimate& e : fused) {
    if (e.tag_id < 0 || e.observations < rule.min_observations) continue;
    const int id = rule.first_task_id + e.tag_id;
    const Eigen::Vector3d where(e.position_m.x(), e.position_m.y(), 0.0);
    const int index = mission_.task_index(id);
    if (index < 0) {
      Task task;
      task.id = id;
      task.type = rule.type;
      task.location = where;
      task.cost = rule.cost;
      task.geometry = rule.geometry;
      add_task(task, TaskSource::kPoi, step, e.tag_id);
      record.added.push_back(id);
      changes.push_back(fmt::format("tag {} -> task {}", e.tag_id, id));
      continue;
    }
    Task& task = mission_.tasks[static_cast<std::size_t>(index)];
    const TaskRecord* book = tracker_.find(id);
    const bool started = book->phase != TaskPhase::kAssigned &&
                         book->phase != TaskPhase::kUnassigned &&
                         book->phase != TaskPhase::kUnallocatable;
    if (!started && (task.location - where).norm() > rule.relocate_m) {
      changes.push_back(fmt::format("task {} moved {:.3f} m with tag {}", id,
                                    (task.location - where).norm(), e.tag_id));
      task.location = where;
    }
  }
  return changes;
}

void OnlineMission::restore(const Saved& saved) {
  plan_id_ = saved.plan_id;
  last_hold_step_ = saved.last_hold_step;
  lost_ = saved.lost;
  for (const auto& [task, source] : saved.added) add_task(task, source, -1, -1);
  replans_ = saved.replans;
  answered_ = saved.answered;
  if (!saved.rng_state.empty()) {
    std::istringstream in(saved.rng_state);
    in >> rng_;
    if (!in) throw InputError("rng: not a std::mt19937_64 state");
  }
}

std::string OnlineMission::rng_state() const {
  std::ostringstream out;
  out << rng_;
  return out.str();
}

HoldOutcome OnlineMission::on_hold(const TruthView& truth,
                                   const std::vector<perception::PoiEstimate>& fused_pois) {
  last_hold_step_ = truth.step;
  fleet_at_hold_ = truth.robots;
  hold_time_s_ = truth.time_s;
  HoldOutcome out;
  ReplanRecord& record = out.record;
  record.step = truth.step;
  std::vector<std::string> reasons;
  for (const int robot : truth.lost) {
    if (lost_.insert(robot).second) reasons.push_back(fmt::format("robot {} lost", robot));
  }
  // Scripted events first (in scenario order), then run-time requests (in arrival order):
  // each event goes in after the events before it, so it may name a task they add.
  std::size_t events_queued = 0;
  for (const ScenarioEvent& event : mission_.events) {
    if (event.step != truth.step || event.kind == ScenarioEvent::Kind::kFail) continue;
    TaskRequestIn in;
    in.request_id = fmt::format("event@{}", event.step);
    in.cancel = event.kind == ScenarioEvent::Kind::kCancel;
    in.task_id = in.cancel ? event.task_id : event.task.id;
    if (auto reason = in.cancel ? check_cancel(event.task_id, events_queued)
                                : check_add(event.task, events_queued)) {
      reasons.push_back(fmt::format("event at step {} skipped: {}", event.step, *reason));
      continue;
    }
    queued_.insert(queued_.begin() + static_cast<std::ptrdiff_t>(events_queued++),
                   {in, in.cancel ? std::nullopt : std::optional(event.task), TaskSource::kEvent});
  }
  for (const QueuedRequest& q : queued_) {
    TaskRequestReplyOut reply{q.request.request_id, true, -1, 0, -1, truth.step, ""};
    if (q.request.cancel) {
      const std::vector<int> cancelled =
          tracker_.cancel(q.request.task_id, fmt::format("cancelled ({})", q.request.request_id));
      record.cancelled.insert(record.cancelled.end(), cancelled.begin(), cancelled.end());
      reply.task_id = q.request.task_id;
      if (cancelled.size() > 1) {
        reply.reason = fmt::format("{} dependants cancelled too", cancelled.size() - 1);
      }
      reasons.push_back(fmt::format("{}: cancel task {}", q.request.request_id, reply.task_id));
    } else {
      add_task(*q.task, q.source, truth.step, -1);
      record.added.push_back(q.task->id);
      reply.task_id = q.task->id;
      reasons.push_back(fmt::format("{}: add task {}", q.request.request_id, reply.task_id));
    }
    out.replies.push_back(reply);
  }
  queued_.clear();
  const std::vector<std::string> poi = apply_poi_tasks(fused_pois, truth.step, record);
  reasons.insert(reasons.end(), poi.begin(), poi.end());
  if (reasons.empty()) return out;
  record.reason = fmt::format("{}", fmt::join(reasons, "; "));
  replan(truth, out);
  for (TaskRequestReplyOut& reply : out.replies) {
    reply.plan_id = plan_id_;
    const TaskRecord* task = tracker_.find(reply.task_id);
    const bool added = task != nullptr && task->phase != TaskPhase::kCancelled;
    if (added && reply.request_id.rfind("event@", 0) != 0) reply.robot_id = task->robot;
    if (added && task->phase == TaskPhase::kUnallocatable) {
      reply.reason = "accepted but unallocatable: " + task->reason;
    }
  }
  return out;
}

void OnlineMission::replan(const TruthView& truth, HoldOutcome& out) {
  const auto start = std::chrono::steady_clock::now();
  alloc::ReplanRequest request;
  request.scenario = &mission_;
  request.problem = problem_;
  for (const TaskRecord& r : tracker_.tasks()) {
    if (r.phase == TaskPhase::kDone) request.done.insert(r.id);
    if (r.phase == TaskPhase::kCancelled) request.excluded.insert(r.id);
  }
  for (const Robot& robot : mission_.robots) {
    request.current[robot.id] = tracker_.unfinished_of(robot.id);
    if (lost_.contains(robot.id) || !truth.robots.contains(robot.id)) continue;
    const RobotTruthView& seen = truth.robots.at(robot.id);
    alloc::LiveRobot live;
    live.robot_id = robot.id;
    live.position_m = seen.position_m;
    live.usage_m = seen.usage_m;
    // Frozen: the task it performs, or travels to with every prerequisite done (it will
    // not wait for anything, so no new order can deadlock on it). DESIGN.md: robots carry
    // on with these and switch plans at the end of them.
    const TaskRecord* current = seen.task_id >= 0 ? tracker_.find(seen.task_id) : nullptr;
    if (current != nullptr && MissionTracker::open(*current) && current->robot == robot.id) {
      const Task& task = mission_.tasks[static_cast<std::size_t>(mission_.task_index(current->id))];
      const bool ready = std::all_of(task.prerequisites.begin(), task.prerequisites.end(),
                                     [&](int p) { return request.done.contains(p); });
      if (seen.phase == AgentPhase::kActive || (seen.phase == AgentPhase::kTravelling && ready)) {
        live.frozen_task = current->id;
      }
    }
    request.live.push_back(live);
  }
  const alloc::ReplanResult result = alloc::replan(request, rng_);
  ++plan_id_;
  tracker_.set_plan(plan_id_, result.sequences);
  for (const alloc::Unallocatable& u : result.unallocatable) {
    tracker_.mark_unallocatable(u.task_id, u.reason);
    out.record.unallocatable.push_back(u.task_id);
  }
  out.replanned = true;
  out.sequences = result.sequences;
  out.planned_usage_m = result.usage_m;
  out.record.plan_id = plan_id_;
  out.record.moved = result.moved;
  out.record.runtime_s = seconds_since(start);
  replans_.push_back(out.record);
}

}  // namespace tcf::mission

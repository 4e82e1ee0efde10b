#include "robot_agent/agent/status_task_manager.hpp"

#include "common/core/error.hpp"
#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topic_names.hpp"
#include "common/motion/task_path_environment.hpp"
#include "robot_agent/agent/avoidance_planner.hpp"

namespace tcf::agent {
namespace {
motion::ArrivalTolerance tolerance_for(RobotType type) {
  motion::ArrivalTolerance tolerance;
  tolerance.check_height = is_aerial(type);
  return tolerance;
}
}  // namespace

StatusTaskManager::StatusTaskManager(const dds::Participant& participant, int robot_id,
                                     RobotType type, const RobotTypeParams& params,
                                     const Eigen::Vector3d& home_m, TaskListSubscriber& tasks,
                                     const environment::PathPlanner* planner)
    : robot_id_(robot_id),
      type_(type),
      params_(params),
      home_m_(home_m),
      tasks_(tasks),
      topic_(participant, topics::kTaskStatus),
      // Not latched_keep_all(): each task is a new key, and a plan that adds tasks is
      // published here on the lockstep's path (qos.hpp).
      writer_(participant, topic_, dds::qos::task_status()),
      planner_(planner),
      planning_radius_m_(params.radius_m) {}

void StatusTaskManager::plan_route(const Observation& observation, const motion::Waypoint& goal) {
  route_.reset();
  if (!planner_) return;
  route_.emplace(*planner_, observation.self.position_m, goal);
  if (!route_->found())
    log::warn("no global path to ({:.2f}, {:.2f}): going straight", goal.position_m.x(),
              goal.position_m.y());
}

void StatusTaskManager::publish(int task_id, tcf_msg_TaskState state, long long start_step,
                                long long finish_step, double usage_m) {
  tcf_msg_TaskStatus msg{};
  msg.task_id = task_id;
  msg.robot_id = robot_id_;
  msg.plan_id = plan_id_;
  msg.state = state;
  msg.start_step = start_step;
  msg.finish_step = finish_step;
  msg.usage_m = usage_m;
  msg.step = step_;
  writer_.write(msg);
}

void StatusTaskManager::start_plan(const Observation& observation) {
  step_ = observation.step;
  const TaskSequence& sequence = *tasks_.sequence();
  plan_id_ = sequence.plan_id;
  for (const Task& task : sequence.tasks) publish(task.id, tcf_msg_TASK_ASSIGNED, -1, -1, 0.0);
  stage_ = Stage::kIdle;
  current_.reset();
  follower_.reset();
  route_.reset();
  returned_ = false;
  own_done_.clear();
  const int no_progress_events = progress_.no_progress_events;
  progress_ = Progress{};
  progress_.no_progress_events = no_progress_events;
  log::info("plan {} at step {}: {} tasks", plan_id_, observation.step, sequence.tasks.size());
}

void StatusTaskManager::switch_plan(const Observation& observation) {
  step_ = observation.step;
  const TaskSequence& sequence = *tasks_.sequence();
  plan_id_ = sequence.plan_id;
  progress_.failed_tasks.clear();  // the sim has them: commands name the current plan's
  const bool carry_on =
      current_ && !sequence.tasks.empty() && sequence.tasks.front().id == current_->id;
  if (carry_on) {
    current_ = tasks_.next_task();  // the same task (its spec may be newer)
  } else {
    if (current_) log::info("plan {}: task {} dropped", plan_id_, current_->id);
    current_.reset();
    follower_.reset();
    route_.reset();
    stage_ = Stage::kIdle;
  }
  for (std::size_t i = carry_on ? 1 : 0; i < sequence.tasks.size(); ++i) {
    publish(sequence.tasks[i].id, tcf_msg_TASK_ASSIGNED, -1, -1, 0.0);
  }
  returned_ = false;
  log::info("plan {} at step {}: {} tasks{}", plan_id_, observation.step, sequence.tasks.size(),
            carry_on ? fmt::format(", carrying on with task {}", current_->id) : "");
}

void StatusTaskManager::fail_current(const char* why, int cause, double usage_m) {
  log::error("task {} fails: {} {}", current_->id, why, cause);
  failed_.insert(current_->id);
  progress_.failed_tasks.push_back(current_->id);  // the sim tells every agent (LocalTruth)
  publish(current_->id, tcf_msg_TASK_FAILED, -1, -1, usage_m);
  current_.reset();
  follower_.reset();
  route_.reset();
  stage_ = Stage::kIdle;
}

std::optional<int> StatusTaskManager::failed_prerequisite(const Observation& observation) const {
  for (const int p : current_->prerequisites) {
    if (failed_.contains(p) || observation.failed_tasks.contains(p)) return p;
  }
  return std::nullopt;
}

bool StatusTaskManager::prerequisites_done(const Observation& observation) const {
  for (const int p : current_->prerequisites) {
    if (!own_done_.contains(p) && !observation.done_tasks.contains(p)) return false;
  }
  return true;
}

bool StatusTaskManager::begin_next(const Observation& observation, double usage_m) {
  current_ = tasks_.next_task();
  if (!current_) {
    if (returned_ || !tasks_.sequence() || !tasks_.sequence()->return_to_start) return false;
    motion::TaskPath home;
    home.task_id = -1;
    home.type = is_aerial(type_) ? TaskType::kA2 : TaskType::kA1;
    home.waypoints.push_back({home_m_, std::nullopt});
    follower_.emplace(std::move(home), tolerance_for(type_));
    plan_route(observation, follower_->path().waypoints.front());
    stage_ = Stage::kReturning;
    return true;
  }
  if (!prerequisites_done(observation) &&
      tasks_.sequence()->wait_before_travel.contains(current_->id)) {
    stage_ = Stage::kWaitingInPlace;
    publish(current_->id, tcf_msg_TASK_WAITING, -1, -1, usage_m);
    return true;
  }
  return start_travel(observation, usage_m);
}

bool StatusTaskManager::start_travel(const Observation& observation, double usage_m) {
  try {
    // The path around the class's obstacles (task_path_environment.hpp); the non-motion part
    // of c_j is counted against the free-world path, as the coordinator's planned usage does.
    const motion::TaskPath free_world =
        motion::plan_task_path(*current_, type_, params_, observation.self.position_m);
    std::vector<Eigen::Vector3d> points;
    for (const motion::Waypoint& w : free_world.waypoints) points.push_back(w.position_m);
    free_world_length_m_ = planar_length(points);
    follower_.emplace(
        planner_ != nullptr ? motion::around_obstacles(free_world, *planner_) : free_world,
        tolerance_for(type_));
  } catch (const InputError& e) {
    log::error("task {}: {}", current_->id, e.what());
    fail_current("no path for it, task", current_->id, usage_m);
    return true;
  }
  plan_route(observation, follower_->path().waypoints.front());
  stage_ = Stage::kTravel;
  publish(current_->id, tcf_msg_TASK_TRAVELLING, -1, -1, usage_m);
  return true;
}

void StatusTaskManager::start_performing(const Observation& observation, double usage_m) {
  start_step_ = observation.step;
  stage_ = Stage::kActive;
  publish(current_->id, tcf_msg_TASK_ACTIVE, start_step_, -1, usage_m);
}

bool StatusTaskManager::advance(const Observation& observation, RobotUsage& usage) {
  const double usage_m = usage.usage_m();
  if (current_ && stage_ != Stage::kActive) {
    if (const auto p = failed_prerequisite(observation)) {
      fail_current("its prerequisite failed:", *p, usage_m);
      return true;
    }
  }
  switch (stage_) {
    case Stage::kIdle:
      return begin_next(observation, usage_m);
    case Stage::kWaitingInPlace:
      if (!prerequisites_done(observation)) return false;
      return start_travel(observation, usage_m);
    case Stage::kTravel:
      if (!follower_->at_target(observation.self, standing_)) return false;  // index 0
      route_.reset();
      if (prerequisites_done(observation)) {
        start_performing(observation, usage_m);
      } else {
        stage_ = Stage::kWaitingAtTask;
        publish(current_->id, tcf_msg_TASK_WAITING, -1, -1, usage_m);
      }
      return true;
    case Stage::kWaitingAtTask:
      if (!prerequisites_done(observation)) return false;
      start_performing(observation, usage_m);
      return true;
    case Stage::kActive:
      if (!follower_->update(observation.self, standing_)) return false;
      own_done_.insert(current_->id);
      progress_.done_tasks.push_back(current_->id);
      usage.add_task(current_->cost, free_world_length_m_);
      publish(current_->id, tcf_msg_TASK_DONE, start_step_, observation.step, usage.usage_m());
      current_.reset();
      follower_.reset();
      route_.reset();
      stage_ = Stage::kIdle;
      return true;
    case Stage::kReturning:
      if (!follower_->update(observation.self, standing_)) return false;
      returned_ = true;
      follower_.reset();
      route_.reset();
      stage_ = Stage::kIdle;
      return true;
  }
  return false;
}

void StatusTaskManager::note_standing(const Observation& observation) {
  standing_.clear();  // keeps its capacity: no allocation once the neighbourhood is known
  for (const Neighbour& n : observation.neighbours) {
    if (!n.standing) continue;
    // A lost robot only keeps its body clear (AvoidancePlanner), so it covers only that much.
    const double reach = n.lost ? lost_reach_m(n, params_.body_radius_m, planning_radius_m_)
                                : n.radius_m + params_.radius_m;
    standing_.push_back({n.position_m, reach});
  }
}

void StatusTaskManager::watch_progress(const Observation& observation) {
  if (stage_ != Stage::kTravel && stage_ != Stage::kActive && stage_ != Stage::kReturning) return;
  // Round an obstacle the way to the waypoint may lengthen for a while: the watch starts
  // once the global path's corners are behind.
  if (route_ && !route_->corners().empty()) return;
  if (!follower_->watch_progress(observation.self, standing_, observation.dt_s)) return;
  ++progress_.no_progress_events;
  const bool accepted = follower_->at_target(observation.self, standing_);
  log::info("r{}: no progress towards waypoint {} of task {} at step {}{}", robot_id_,
            follower_->index(), current_ ? current_->id : -1, observation.step,
            accepted ? ": a standing robot covers it, counted as reached" : "");
}

void StatusTaskManager::update(const Observation& observation, RobotUsage& usage) {
  step_ = observation.step;
  note_standing(observation);
  watch_progress(observation);
  // Every transition either consumes a task or moves one stage on, so this ends.
  while (advance(observation, usage)) {
  }
  if (route_) route_->update(observation.self.position_m);
  progress_.task_id = current_ ? current_->id : -1;
  switch (stage_) {
    case Stage::kTravel:
      progress_.phase = tcf_msg_PHASE_TRAVELLING;
      break;
    case Stage::kWaitingInPlace:
    case Stage::kWaitingAtTask:
      progress_.phase = tcf_msg_PHASE_WAITING;
      break;
    case Stage::kActive:
    case Stage::kReturning:
      progress_.phase = tcf_msg_PHASE_ACTIVE;
      break;
    case Stage::kIdle:
      progress_.phase = tcf_msg_PHASE_IDLE;
      break;
  }
  progress_.sequence_complete = stage_ == Stage::kIdle && tasks_.remaining() == 0;
}

std::optional<motion::Waypoint> StatusTaskManager::target() const {
  switch (stage_) {
    case Stage::kTravel:
      return route_ ? route_->target() : follower_->path().waypoints.front();
    case Stage::kReturning:
      return route_ ? route_->target() : follower_->target();
    case Stage::kActive:
      return follower_->target();
    case Stage::kWaitingInPlace:
    case Stage::kWaitingAtTask:
      // Hold without a goal, yielding to robots at work.
    case Stage::kIdle:
      break;
  }
  return std::nullopt;
}

}  // namespace tcf::agent

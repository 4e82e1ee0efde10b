#include "coordinator/mission/mission_tracker.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace tcf::mission {

const char* to_string(TaskPhase phase) {
  switch (phase) {
    case TaskPhase::kUnassigned:
      return "unassigned";
    case TaskPhase::kAssigned:
      return "assigned";
    case TaskPhase::kTravelling:
      return "travelling";
    case TaskPhase::kWaiting:
      return "waiting";
    case TaskPhase::kActive:
      return "active";
    case TaskPhase::kDone:
      return "done";
    case TaskPhase::kFailed:
      return "failed";
    case TaskPhase::kCancelled:
      return "cancelled";
    case TaskPhase::kUnallocatable:
      return "unallocatable";
  }
  return "?";
}

const char* to_string(TaskSource source) {
  switch (source) {
    case TaskSource::kScenario:
      return "scenario";
    case TaskSource::kEvent:
      return "event";
    case TaskSource::kRequest:
      return "request";
    case TaskSource::kPoi:
      return "poi";
  }
  return "?";
}

MissionTracker::MissionTracker(const Scenario& scenario,
                               const std::map<int, std::vector<int>>& sequences, int plan_id) {
  for (const Task& task : scenario.tasks) {
    index_[task.id] = tasks_.size();
    TaskRecord record;
    record.id = task.id;
    tasks_.push_back(record);
  }
  for (const Task& task : scenario.tasks) {
    for (const int p : task.prerequisites) dependants_[p].push_back(task.id);
  }
  set_plan(plan_id, sequences);
}

void MissionTracker::add_task(const Task& task, TaskSource source, long long step, int source_tag) {
  if (index_.contains(task.id)) return;
  index_[task.id] = tasks_.size();
  for (const int p : task.prerequisites) dependants_[p].push_back(task.id);
  TaskRecord record;
  record.id = task.id;
  record.source = source;
  record.requested_step = step;
  record.source_tag = source_tag;
  tasks_.push_back(record);
}

void MissionTracker::assign(TaskRecord& record, int robot) {
  if (record.robot != robot || record.assigned_to.empty()) record.assigned_to.push_back(robot);
  record.robot = robot;
  record.assigned_plan = plan_id_;
  if (record.phase == TaskPhase::kUnassigned || record.phase == TaskPhase::kUnallocatable ||
      record.phase == TaskPhase::kFailed) {
    record.phase = TaskPhase::kAssigned;
    record.reason.clear();
  }
}

void MissionTracker::set_plan(int plan_id, const std::map<int, std::vector<int>>& sequences) {
  plan_id_ = plan_id;
  for (const auto& [robot, ids] : sequences) {
    sequences_[robot] = ids;
    for (const int id : ids) {
      TaskRecord* record = find_mutable(id);
      if (record == nullptr || record->phase == TaskPhase::kDone ||
          record->phase == TaskPhase::kCancelled) {
        continue;
      }
      // A task moved to another robot starts again there.
      if (record->robot != robot && record->robot >= 0) {
        record->phase = TaskPhase::kAssigned;
        record->start_step = -1;
      }
      assign(*record, robot);
    }
  }
}

void MissionTracker::mark_unallocatable(int task_id, const std::string& reason) {
  TaskRecord* record = find_mutable(task_id);
  if (record == nullptr || record->phase == TaskPhase::kDone ||
      record->phase == TaskPhase::kCancelled) {
    return;
  }
  if (record->robot >= 0) {
    auto& seq = sequences_[record->robot];
    seq.erase(std::remove(seq.begin(), seq.end(), task_id), seq.end());
  }
  record->phase = TaskPhase::kUnallocatable;
  record->robot = -1;
  record->reason = reason;
}

std::vector<int> MissionTracker::cancel(int task_id, const std::string& reason) {
  std::vector<int> cancelled;
  std::vector<std::pair<int, std::string>> todo{{task_id, reason}};
  while (!todo.empty()) {
    const auto [id, why] = todo.back();
    todo.pop_back();
    TaskRecord* record = find_mutable(id);
    if (record == nullptr || !open(*record)) continue;
    record->phase = TaskPhase::kCancelled;
    record->reason = why;
    cancelled.push_back(id);
    if (const auto it = dependants_.find(id); it != dependants_.end()) {
      for (const int d : it->second) {
        todo.emplace_back(d, fmt::format("its prerequisite {} was cancelled", id));
      }
    }
  }
  std::sort(cancelled.begin(), cancelled.end());
  return cancelled;
}

void MissionTracker::restore(int plan_id, const std::vector<TaskRecord>& records,
                             const std::map<int, std::vector<int>>& sequences) {
  plan_id_ = plan_id;
  sequences_ = sequences;
  for (const TaskRecord& r : records) {
    const auto it = index_.find(r.id);
    if (it == index_.end()) {
      index_[r.id] = tasks_.size();
      tasks_.push_back(r);
    } else {
      tasks_[it->second] = r;
    }
  }
}

TaskRecord* MissionTracker::find_mutable(int task_id) {
  const auto it = index_.find(task_id);
  return it == index_.end() ? nullptr : &tasks_[it->second];
}

const TaskRecord* MissionTracker::find(int task_id) const {
  const auto it = index_.find(task_id);
  return it == index_.end() ? nullptr : &tasks_[it->second];
}

std::optional<std::string> MissionTracker::on_status(int task_id, int robot_id, int plan_id,
                                                     TaskPhase phase, long long start_step,
                                                     long long finish_step) {
  TaskRecord* record = find_mutable(task_id);
  if (record == nullptr) return fmt::format("unknown task id {}", task_id);
  if (plan_id < record->assigned_plan) return std::nullopt;  // from before a re-plan
  if (record->robot != robot_id) {
    // A robot still reporting a task it lost to a re-plan made at the same time.
    if (std::find(record->assigned_to.begin(), record->assigned_to.end(), robot_id) !=
        record->assigned_to.end()) {
      return std::nullopt;
    }
    return fmt::format("task {} is not in robot {}'s sequence", task_id, robot_id);
  }
  if (start_step >= 0) record->start_step = start_step;
  if (finish_step >= 0) record->finish_step = finish_step;
  // States only move forward; done, failed, cancelled and unallocatable are final here.
  if (!open(*record) || record->phase == TaskPhase::kFailed) return std::nullopt;
  if (static_cast<int>(phase) > static_cast<int>(record->phase)) record->phase = phase;
  return std::nullopt;
}

std::optional<std::string> MissionTracker::on_done(int task_id) {
  TaskRecord* record = find_mutable(task_id);
  if (record == nullptr) return fmt::format("unknown task id {}", task_id);
  if (record->phase != TaskPhase::kCancelled) {
    record->phase = TaskPhase::kDone;
    record->reason.clear();
  }
  return std::nullopt;
}

bool MissionTracker::open(const TaskRecord& record) {
  return record.phase != TaskPhase::kDone && record.phase != TaskPhase::kCancelled &&
         record.phase != TaskPhase::kUnallocatable;
}

int MissionTracker::done_count() const { return count(TaskPhase::kDone); }

int MissionTracker::count(TaskPhase phase) const {
  return static_cast<int>(std::count_if(tasks_.begin(), tasks_.end(),
                                        [&](const TaskRecord& r) { return r.phase == phase; }));
}

int MissionTracker::assigned_count() const {
  return static_cast<int>(std::count_if(tasks_.begin(), tasks_.end(),
                                        [](const TaskRecord& r) { return r.robot >= 0; }));
}

bool MissionTracker::completed() const {
  return std::none_of(tasks_.begin(), tasks_.end(), [](const TaskRecord& r) { return open(r); });
}

std::vector<int> MissionTracker::unfinished_of(int robot_id) const {
  std::vector<int> out;
  for (const int id : sequence_of(robot_id)) {
    const TaskRecord* record = find(id);
    if (record != nullptr && record->robot == robot_id && open(*record)) out.push_back(id);
  }
  return out;
}

const std::vector<int>& MissionTracker::sequence_of(int robot_id) const {
  static const std::vector<int> kNone;
  const auto it = sequences_.find(robot_id);
  return it == sequences_.end() ? kNone : it->second;
}

}  // namespace tcf::mission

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
  }
  return "?";
}

MissionTracker::MissionTracker(const Scenario& scenario,
                               const std::map<int, std::vector<int>>& sequences)
    : sequences_(sequences) {
  for (const Task& task : scenario.tasks) {
    index_[task.id] = tasks_.size();
    prerequisites_[task.id] = task.prerequisites;
    tasks_.push_back({task.id, -1, TaskPhase::kUnassigned, -1, -1});
  }
  for (const auto& [robot, ids] : sequences_) {
    for (const int id : ids) {
      if (TaskRecord* record = find_mutable(id)) {
        record->robot = robot;
        record->phase = TaskPhase::kAssigned;
      }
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

std::optional<std::string> MissionTracker::on_status(int task_id, int robot_id, TaskPhase phase,
                                                     long long start_step, long long finish_step) {
  TaskRecord* record = find_mutable(task_id);
  if (record == nullptr) return fmt::format("unknown task id {}", task_id);
  if (record->robot != robot_id) {
    return fmt::format("task {} is not in robot {}'s sequence", task_id, robot_id);
  }
  if (start_step >= 0) record->start_step = start_step;
  if (finish_step >= 0) record->finish_step = finish_step;
  // States only move forward; done and failed are final.
  if (record->phase == TaskPhase::kDone || record->phase == TaskPhase::kFailed) return std::nullopt;
  if (static_cast<int>(phase) > static_cast<int>(record->phase)) record->phase = phase;
  return std::nullopt;
}

std::optional<std::string> MissionTracker::on_done(int task_id) {
  TaskRecord* record = find_mutable(task_id);
  if (record == nullptr) return fmt::format("unknown task id {}", task_id);
  if (record->phase != TaskPhase::kFailed) record->phase = TaskPhase::kDone;
  return std::nullopt;
}

void MissionTracker::propagate_failures(std::vector<int>& newly_failed) {
  for (bool changed = true; changed;) {
    changed = false;
    for (TaskRecord& record : tasks_) {
      if (record.phase == TaskPhase::kDone || record.phase == TaskPhase::kFailed ||
          record.phase == TaskPhase::kUnassigned) {
        continue;
      }
      for (const int p : prerequisites_[record.id]) {
        const TaskRecord* pre = find(p);
        if (pre != nullptr && pre->phase == TaskPhase::kFailed) {
          record.phase = TaskPhase::kFailed;
          newly_failed.push_back(record.id);
          changed = true;
          break;
        }
      }
    }
  }
}

std::vector<int> MissionTracker::on_robot_lost(int robot_id) {
  std::vector<int> newly_failed;
  for (TaskRecord& record : tasks_) {
    if (record.robot == robot_id && record.phase != TaskPhase::kDone &&
        record.phase != TaskPhase::kFailed) {
      record.phase = TaskPhase::kFailed;
      newly_failed.push_back(record.id);
    }
  }
  propagate_failures(newly_failed);
  std::sort(newly_failed.begin(), newly_failed.end());
  return newly_failed;
}

int MissionTracker::done_count() const {
  return static_cast<int>(std::count_if(tasks_.begin(), tasks_.end(), [](const TaskRecord& r) {
    return r.phase == TaskPhase::kDone;
  }));
}

int MissionTracker::assigned_count() const {
  return static_cast<int>(std::count_if(tasks_.begin(), tasks_.end(),
                                        [](const TaskRecord& r) { return r.robot >= 0; }));
}

int MissionTracker::failed_count() const {
  return static_cast<int>(std::count_if(tasks_.begin(), tasks_.end(), [](const TaskRecord& r) {
    return r.phase == TaskPhase::kFailed;
  }));
}

bool MissionTracker::resolved() const {
  return std::all_of(tasks_.begin(), tasks_.end(), [](const TaskRecord& r) {
    return r.robot < 0 || r.phase == TaskPhase::kDone || r.phase == TaskPhase::kFailed;
  });
}

bool MissionTracker::completed() const {
  return std::all_of(tasks_.begin(), tasks_.end(),
                     [](const TaskRecord& r) { return r.phase == TaskPhase::kDone; });
}

std::vector<int> MissionTracker::unfinished_of(int robot_id) const {
  std::vector<int> out;
  const auto it = sequences_.find(robot_id);
  if (it == sequences_.end()) return out;
  for (const int id : it->second) {
    const TaskRecord* record = find(id);
    if (record != nullptr && record->phase != TaskPhase::kDone) out.push_back(id);
  }
  return out;
}

}  // namespace tcf::mission

#pragma once
// The system monitor's book of the mission (no DDS): every task's state, robot and
// start / finish steps, fed by the agents' task status and the sim's done set; robots
// reported lost fail their unfinished tasks and, transitively, every task that needs one.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"

namespace tcf::mission {

enum class TaskPhase { kUnassigned, kAssigned, kTravelling, kWaiting, kActive, kDone, kFailed };
const char* to_string(TaskPhase phase);

struct TaskRecord {
  int id = 0;
  int robot = -1;  ///< robot id of its sequence, -1 when unassigned
  TaskPhase phase = TaskPhase::kUnassigned;
  long long start_step = -1;   ///< step the robot started it, -1 if unknown
  long long finish_step = -1;  ///< step it was done, -1 if unknown
};

class MissionTracker {
 public:
  /// `sequences`: robot id -> its task ids in order (tasks in none are unassigned).
  MissionTracker(const Scenario& scenario, const std::map<int, std::vector<int>>& sequences);

  /// A status from `robot_id`'s agent. Returns the reason when it is inconsistent (unknown
  /// task, task not in that robot's sequence); the record is then left unchanged.
  std::optional<std::string> on_status(int task_id, int robot_id, TaskPhase phase,
                                       long long start_step, long long finish_step);

  /// Tasks the sim's snapshot lists as done. Returns the reason for an unknown id.
  std::optional<std::string> on_done(int task_id);

  /// Robot lost: its unfinished tasks fail, then every unfinished task with a failed
  /// prerequisite, transitively. Returns the ids that failed now, ascending.
  std::vector<int> on_robot_lost(int robot_id);

  const std::vector<TaskRecord>& tasks() const { return tasks_; }
  const TaskRecord* find(int task_id) const;
  int done_count() const;
  int assigned_count() const;
  int failed_count() const;
  /// Every assigned task is done or failed.
  bool resolved() const;
  /// Every task of the scenario is done.
  bool completed() const;
  /// Unfinished (not done) task ids of a robot's sequence, in order.
  std::vector<int> unfinished_of(int robot_id) const;

 private:
  TaskRecord* find_mutable(int task_id);
  void propagate_failures(std::vector<int>& newly_failed);

  std::vector<TaskRecord> tasks_;                  // scenario order
  std::map<int, std::size_t> index_;               // task id -> index
  std::map<int, std::vector<int>> prerequisites_;  // task id -> P_j
  std::map<int, std::vector<int>> sequences_;
};

}  // namespace tcf::mission

#pragma once
// The system monitor's book of the mission (no DDS): every task of the mission (the
// scenario's and those added while it runs), its state, the robot of its sequence and every
// robot it was assigned to, start / finish steps, fed by the agents' task status and the
// sim's done set. Re-plans move open tasks between robots; cancelled tasks take their open
// dependants with them; tasks no live robot can take are unallocatable, with the reason.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"

namespace tcf::mission {

enum class TaskPhase {
  kUnassigned,
  kAssigned,
  kTravelling,
  kWaiting,
  kActive,
  kDone,
  kFailed,
  kCancelled,
  kUnallocatable
};
const char* to_string(TaskPhase phase);

/// Where a task came from.
enum class TaskSource { kScenario, kEvent, kRequest, kPoi };
const char* to_string(TaskSource source);

struct TaskRecord {
  int id = 0;
  int robot = -1;  ///< robot id of its sequence, -1 when unassigned
  TaskPhase phase = TaskPhase::kUnassigned;
  long long start_step = -1;     ///< step the robot started it, -1 if unknown
  long long finish_step = -1;    ///< step it was done, -1 if unknown
  std::vector<int> assigned_to;  ///< every robot it was assigned to, in order
  int assigned_plan = 0;         ///< plan that gave it to `robot`: older statuses are stale
  TaskSource source = TaskSource::kScenario;
  long long requested_step = -1;  ///< step it was added at (added tasks)
  int source_tag = -1;            ///< POI-made tasks: the tag id
  std::string reason;             ///< why it was cancelled or is unallocatable
};

class MissionTracker {
 public:
  /// `sequences`: robot id -> its task ids in order (tasks in none are unassigned).
  MissionTracker(const Scenario& scenario, const std::map<int, std::vector<int>>& sequences,
                 int plan_id = 1);

  /// A task added while the mission runs (its id must be new).
  void add_task(const Task& task, TaskSource source, long long step, int source_tag = -1);

  /// A new plan: `sequences` gives every live robot's sequence (open tasks only matter).
  /// Open tasks in none of them stay where they were unless marked otherwise.
  void set_plan(int plan_id, const std::map<int, std::vector<int>>& sequences);

  /// Cancels a task that is not done and, transitively, every open task that needs it.
  /// Returns the ids cancelled, ascending (empty when the task is done or unknown).
  std::vector<int> cancel(int task_id, const std::string& reason);
  void mark_unallocatable(int task_id, const std::string& reason);

  /// A status from `robot_id`'s agent. Returns the reason when it is inconsistent (unknown
  /// task, task not in that robot's sequence); the record is then left unchanged. Statuses
  /// of a plan older than the task's assignment are stale and ignored quietly.
  std::optional<std::string> on_status(int task_id, int robot_id, int plan_id, TaskPhase phase,
                                       long long start_step, long long finish_step);

  /// Tasks the sim's snapshot lists as done. Returns the reason for an unknown id.
  std::optional<std::string> on_done(int task_id);

  const std::vector<TaskRecord>& tasks() const { return tasks_; }
  const TaskRecord* find(int task_id) const;
  int done_count() const;
  int assigned_count() const;
  int count(TaskPhase phase) const;
  /// Neither done, cancelled nor unallocatable.
  static bool open(const TaskRecord& record);
  /// Every task is done, cancelled or unallocatable (the allocatable ones are done).
  bool completed() const;
  /// Open task ids of a robot's current sequence, in order.
  std::vector<int> unfinished_of(int robot_id) const;
  /// The current sequence of a robot (every task, done ones too), in order.
  const std::vector<int>& sequence_of(int robot_id) const;
  int plan_id() const { return plan_id_; }

  /// A restarted coordinator's book from its journal (the records of every task it had,
  /// added ones included, and every robot's sequence).
  void restore(int plan_id, const std::vector<TaskRecord>& records,
               const std::map<int, std::vector<int>>& sequences);

 private:
  TaskRecord* find_mutable(int task_id);
  void assign(TaskRecord& record, int robot);

  std::vector<TaskRecord> tasks_;               // scenario order, then added ones
  std::map<int, std::size_t> index_;            // task id -> index
  std::map<int, std::vector<int>> dependants_;  // task id -> tasks that list it in P_j
  std::map<int, std::vector<int>> sequences_;
  int plan_id_ = 1;
};

}  // namespace tcf::mission

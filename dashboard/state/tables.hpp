#pragma once
// The tables every view shows (terminal, web side panel, --state-out), computed from a
// DashboardState: one row per robot, per task (with what the re-plans did to it), per POI
// tag, the mission summary, the re-plans and the request replies.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dashboard/state/dashboard_state.hpp"

namespace tcf::dash {

struct RobotRow {
  int id = 0;
  std::string type;
  std::optional<Pose> pose;
  int current_task = -1;                  ///< -1 when none
  double usage_m = 0.0;                   ///< u_i so far
  std::optional<double> planned_usage_m;  ///< u_i of the plan
  bool available = true;
  bool lost = false;
  int tasks_done = 0;   ///< of those, reported done
  int tasks_total = 0;  ///< tasks assigned to it (TaskRow::robot)
  /// One word: "lost", "done" (sequence complete), "waiting", "busy", "idle".
  std::string status;
};

struct TaskRow {
  int id = 0;
  std::string type;
  int robot = -1;  ///< assigned robot id, -1 if none
  int order = 0;   ///< 1-based place in the robot's sequence, 0 if none
  /// "unassigned", or the reported state ("assigned", "waiting", "active", "done",
  /// "failed"); "assigned" when in a sequence but not reported yet.
  std::string state;
  long long start_step = -1;
  long long finish_step = -1;
  std::vector<int> robots;     ///< every robot a sequence gave it to, in plan order
  int previous_robot = -1;     ///< re-assigned: the robot it had before the current one
  bool added = false;          ///< not in the first plan (a request, a scripted event, a POI)
  long long added_step = -1;   ///< step of the re-plan that added it, -1 if not known
  bool unallocatable = false;  ///< a re-plan found no robot for it and no later plan holds it
  /// What the re-plans did to it, "" if nothing; parts joined by "; ", in this order:
  /// "added at step 500 (r-7: add task 100)", "moved from r0 at step 800 (robot 0 lost)",
  /// "unallocatable since step 800 (...)", "cancelled at step 900 (r-9: cancel task 7)".
  /// The parenthesis is the part of the re-plan's reason that names the task, else all of it.
  std::string change;
};

struct PoiRow {
  int tag_id = 0;
  std::optional<Eigen::Vector3d> estimate;  ///< observation-weighted mean of the robots'
  int observations = 0;                     ///< summed over robots
  int robots = 0;                           ///< robots that estimated it
  std::optional<Eigen::Vector3d> truth;
  std::optional<double> error_m;  ///< |estimate - truth| when both are known
};

struct MissionRow {
  int plan_id = 0;
  std::string state;  ///< "waiting" before any mission status, else its state name
  std::string scenario;
  std::string algorithm;
  int tasks_total = 0;
  int tasks_assigned = 0;
  int tasks_done = 0;
  long long step = -1;
  double time_s = 0.0;
  double planned_makespan_s = 0.0;
  double makespan_estimate_s = 0.0;
  double total_cost_m = 0.0;
  double min_separation_m = 0.0;  ///< +inf until two robots were seen
  bool finished = false;
  std::string reason;  ///< mission status reason, else the sim's end reason
  int replans = 0;     ///< re-plans seen
  int tasks_added = 0;
  int tasks_reassigned = 0;  ///< tasks with a previous robot
  int tasks_cancelled = 0;
  int tasks_unallocatable = 0;
};

/// At most this many request replies go into the tables (the newest).
inline constexpr std::size_t kMaxReplyRows = 20;

struct Tables {
  MissionRow mission;
  std::vector<RobotRow> robots;          ///< by id
  std::vector<TaskRow> tasks;            ///< by id
  std::vector<PoiRow> pois;              ///< by tag id
  std::vector<ReplanMsg> replans;        ///< the plan changes, by plan id
  std::vector<RequestReplyMsg> replies;  ///< the newest kMaxReplyRows, oldest first
};

Tables make_tables(const DashboardState& state);

/// Tasks a robot holds now, and of those the ones reported done.
struct RobotTaskCount {
  int total = 0;
  int done = 0;
};
/// Per robot id (robots holding no task are absent), in one pass over the tasks.
std::map<int, RobotTaskCount> robot_task_counts(const DashboardState& state);
RobotRow make_robot_row(const RobotEntry& robot, const RobotTaskCount& count);
/// The robot's route in sequence order: its start, the locations of the tasks of its
/// sequence that it still holds, and its start again when it returns there.
std::vector<Point2> robot_route(const DashboardState& state, const RobotEntry& robot);

/// One row per POI tag.
std::vector<PoiRow> make_poi_rows(const DashboardState& state);
/// Rows of the tasks `ids` (each must exist), with what the re-plans did to them.
std::vector<TaskRow> make_task_rows(const DashboardState& state, const std::vector<int>& ids);

/// The task counts of the mission row, summed over task rows (add with sign -1 removes a
/// row, so a view can keep them up to date from the rows that changed).
struct TaskTally {
  int done = 0, assigned = 0, added = 0, reassigned = 0, cancelled = 0, unallocatable = 0;
  void add(const TaskRow& row, int sign = 1);
};
MissionRow make_mission_row(const DashboardState& state, const TaskTally& tally);

}  // namespace tcf::dash

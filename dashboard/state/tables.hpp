#pragma once
// The tables every view shows (terminal, web side panel, --state-out), computed from a
// DashboardState: one row per robot, per task, per POI tag, and the mission summary.
#include <Eigen/Core>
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
  int tasks_done = 0;   ///< tasks of its sequence reported done
  int tasks_total = 0;  ///< length of its sequence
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
};

struct Tables {
  MissionRow mission;
  std::vector<RobotRow> robots;  ///< by id
  std::vector<TaskRow> tasks;    ///< by id
  std::vector<PoiRow> pois;      ///< by tag id
};

Tables make_tables(const DashboardState& state);

}  // namespace tcf::dash

#pragma once
// The dashboard's picture of a mission, built only from the messages it is fed (no DDS):
// per robot its type, pose, trail, current task, usage vs planned usage, availability and
// whether it is lost; per task its robot, place in the sequence, state and start / finish
// steps; the mission's progress and makespan estimate; the POI estimates per tag; the
// coordinator's re-plans and its replies to run-time requests. An optional scenario
// supplies what no topic carries: POI ground truth, and task locations before the
// sequences arrive. tables.hpp turns it into the tables the views show.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "dashboard/state/change_index.hpp"
#include "dashboard/state/messages.hpp"

namespace tcf::dash {

/// A planar point of a trail or task path, metres.
using Point2 = std::array<double, 2>;

struct RobotEntry {
  int id = 0;
  std::string type;           ///< robot type name, empty until known
  std::optional<Pose> start;  ///< announced (or scenario) start pose
  double capacity_m = std::numeric_limits<double>::infinity();
  std::optional<Pose> pose;  ///< latest pose (truth or state, newest step)
  long long pose_step = -1;  ///< step of `pose`
  double radius_m = 0.0;     ///< safety (inflated) radius, 0 until a truth arrives
  double body_radius_m = 0.0;
  /// u_i reported so far: from the sim's truth once one arrived (as the coordinator's report
  /// takes it), else from fleet/state.
  double usage_m = 0.0;
  bool usage_from_truth = false;
  double travelled_m = 0.0;               ///< planar distance the sim integrated
  std::optional<double> planned_usage_m;  ///< from the task sequence
  int plan_id = 0;                        ///< plan of the latest sequence, 0 before one
  std::vector<int> sequence;              ///< task ids of that sequence in execution order
  bool return_to_start = false;           ///< route ends back at the start
  bool available = true;
  bool lost = false;
  int current_task = -1;
  AgentPhase phase = AgentPhase::kIdle;
  int tasks_done = 0;         ///< as the agent reports it
  std::vector<Point2> trail;  ///< poses seen, at least trail spacing apart
  /// The global path of the current travel leg (fleet/path): where the robot stood when it
  /// planned, the corners, the goal; empty when it follows none (and once it is lost).
  std::vector<Point2> path;
  long long path_step = -1;  ///< step it was planned from, -1 before one
  int path_task = -1;        ///< its leg's task, -1 home or none
  bool path_found = true;    ///< false: the planner found none (the leg is straight)
  int path_generation = 0;   ///< grows with every path taken in (the views resend it)
  int trail_generation = 0;  ///< grows when the trail is thinned (its points are rewritten)
};

struct TaskEntry {
  int id = 0;
  std::string type;
  double x = 0.0, y = 0.0, z = 0.0;  ///< location, m
  double cost_m = 0.0;
  std::vector<int> prerequisites;
  TaskGeometry geometry;  ///< Table 4.1 parameters (paths of C, D)
  /// Assigned robot: the one of the newest sequence that held it, while that robot's current
  /// sequence still holds it; else (done, then dropped from a re-plan's tails) the robot of
  /// its last status; -1 if none.
  int robot = -1;
  int order = 0;    ///< 1-based position in the robot's sequence, 0 if none
  int plan_id = 0;  ///< plan of the sequence that holds it, 0 if none
  /// Every plan whose sequences held it: plan id -> robot (assignment history).
  std::map<int, int> robot_by_plan;
  int status_robot = -1;           ///< robot of the last status, -1 before one
  bool from_scenario = false;      ///< preloaded from the scenario (so never "added")
  std::optional<TaskState> state;  ///< last reported state
  long long start_step = -1;
  long long finish_step = -1;
  std::vector<Point2> path;  ///< path while performing (raster, patrol), may be empty
};

struct PoiEntry {
  int tag_id = 0;
  std::map<int, PoiEstimateMsg> by_robot;  ///< latest estimate of each robot
  std::optional<Eigen::Vector3d> truth;    ///< ground truth when a scenario was given
};

/// Latest mission-wide facts.
struct MissionEntry {
  std::optional<MissionStatusMsg> status;
  long long step = -1;  ///< latest truth step
  double time_s = 0.0;
  double dt_s = 0.0;
  double min_separation_m = std::numeric_limits<double>::infinity();
  double min_clearance_m = std::numeric_limits<double>::infinity();
  bool sim_finished = false;
  std::string end_reason;
};

struct StateOptions {
  /// Trail points are kept at least this far apart, m, > 0.
  double trail_spacing_m = 0.02;
  /// At most this many trail points per robot; beyond it every other point is dropped and
  /// the spacing doubles. >= 16.
  int max_trail_points = 600;
};

class DashboardState {
 public:
  explicit DashboardState(const StateOptions& options = {});

  /// Preloads robots, tasks, POI ground truth and the environment (obstacles, map), and
  /// takes the robot type table (speeds for the makespan estimate, geometry for task paths)
  /// from the scenario.
  void set_scenario(const Scenario& scenario);
  /// Robot type table used when no scenario is given (configs/robot_types.yaml).
  void set_robot_types(const std::array<RobotTypeParams, kRobotTypeCount>& types);

  /// Takes one message in; returns human-readable notes on what changed that matters in a
  /// log (task state changes, mission state, robots announced or lost, sim finished).
  std::vector<std::string> apply(const Message& message);

  const StateOptions& options() const { return options_; }
  /// Grows by one with every message applied.
  long version() const { return version_; }
  const std::map<int, RobotEntry>& robots() const { return robots_; }
  const std::map<int, TaskEntry>& tasks() const { return tasks_; }
  const std::map<int, PoiEntry>& pois() const { return pois_; }
  const MissionEntry& mission() const { return mission_; }
  /// The scenario's obstacles and map (empty without a scenario: no topic carries them).
  const Environment& environment() const { return environment_; }
  /// Re-plans by plan id (mission/replan).
  const std::map<int, ReplanMsg>& replans() const { return replans_; }
  /// Request replies in arrival order, one per request id (a repeat replaces it in place).
  const std::vector<RequestReplyMsg>& replies() const { return replies_; }
  /// Lowest plan id of any sequence seen, 0 before one.
  int first_plan_id() const { return first_plan_id_; }

  /// Robots / tasks whose entries (or rows: a task's state changes its robot's counts)
  /// changed after state version `v`, in time proportional to the changes.
  std::vector<int> robots_changed_since(long v) const { return robot_changes_.since(v); }
  std::vector<int> tasks_changed_since(long v) const { return task_changes_.since(v); }
  /// Version of the last change that the per-entry indexes do not follow: a robot added
  /// (colours go by id order), a sequence (assignments, routes, task paths), a re-plan or
  /// request reply (task annotations), the scenario. A view redraws everything after one.
  long structure_version() const { return structure_version_; }
  /// Version of the last POI estimate.
  long poi_version() const { return poi_version_; }
  /// POIs (tag ids) with an estimate (or, from the scenario, their truth) after version `v`.
  std::vector<int> pois_changed_since(long v) const { return poi_changes_.since(v); }

  /// Tasks reported done.
  int tasks_done() const;
  /// Tasks of the mission: the mission status's count, or the tasks known if more (tasks
  /// added at run time).
  int tasks_total() const;
  /// The mission ended: mission status finished / aborted, or the sim's last snapshot.
  bool finished() const;
  /// Finished: last finish step x dt. Running: now + the longest remaining planned
  /// distance over V_max of its robot. Before any truth: the planned makespan.
  double makespan_estimate_s() const;

 private:
  std::vector<std::string> on(const AnnounceMsg& m);
  std::vector<std::string> on(const StateMsg& m);
  std::vector<std::string> on(const SequenceMsg& m);
  std::vector<std::string> on(const TaskStatusMsg& m);
  std::vector<std::string> on(const MissionStatusMsg& m);
  std::vector<std::string> on(const PoiEstimateMsg& m);
  std::vector<std::string> on(const TruthMsg& m);
  std::vector<std::string> on(const ReplanMsg& m);
  std::vector<std::string> on(const RequestReplyMsg& m);
  std::vector<std::string> on(const PathMsg& m);
  RobotEntry& robot(int id);
  void assign(TaskEntry& task);
  void update_paths(const RobotEntry& robot);
  void add_trail_point(RobotEntry& robot, const Pose& pose);
  void update_task_path(TaskEntry& task, const RobotEntry& robot, Eigen::Vector3d& position);
  std::optional<double> max_speed_mps(const std::string& type) const;

  StateOptions options_;
  std::optional<std::array<RobotTypeParams, kRobotTypeCount>> robot_types_;
  std::map<int, RobotEntry> robots_;
  std::map<int, TaskEntry> tasks_;
  std::map<int, PoiEntry> pois_;
  std::map<int, double> trail_spacing_;  // robot id -> current spacing
  std::map<int, ReplanMsg> replans_;
  std::vector<RequestReplyMsg> replies_;
  int first_plan_id_ = 0;
  MissionEntry mission_;
  Environment environment_;
  long version_ = 0;
  long structure_version_ = 0;
  long poi_version_ = 0;
  ChangeIndex robot_changes_;
  ChangeIndex task_changes_;
  ChangeIndex poi_changes_;
};

}  // namespace tcf::dash

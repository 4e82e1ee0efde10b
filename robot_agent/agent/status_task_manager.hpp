#pragma once
// StatusTaskManager (Table 5.2 status_task_manager): turns the next task of the sequence
// into goal poses (the motion library's task path and waypoint follower), keeps the
// robot's availability a_i, and reports every task's status on mission/task_status.
//
// Each task goes: travel to its first goal pose -> wait there until every prerequisite is
// done, as the allocation's timeline assumes -> perform it along its path -> done. A task
// that lies in a prerequisite's working area (its raster or patrol square; the sequence
// flags it) is waited for where the robot is instead, so that dependants do not crowd the
// square the prerequisite's robot is patrolling. Prerequisites of other robots are known
// from the lockstep truth, so every agent sees a completion at the same step. A task whose
// prerequisite failed fails too.
//
// With obstacles, travel legs (to a task's first goal pose, and home) follow the
// global path of the robot's class planner (motion::GlobalRoute): its corners are the
// targets until the robot sees the goal; arrival is still the task's first waypoint.
#include <optional>
#include <set>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "robot_agent/agent/observation.hpp"
#include "robot_agent/agent/robot_usage.hpp"
#include "robot_agent/agent/task_list_subscriber.hpp"
#include "robot_agent/motion/global_route.hpp"
#include "robot_agent/motion/waypoint_follower.hpp"

namespace tcf::agent {

/// What the robot is doing, as reported with each command.
struct Progress {
  int task_id = -1;  ///< current task, -1 when none
  tcf_msg_AgentPhase phase = tcf_msg_PHASE_IDLE;
  std::vector<int> done_tasks;     ///< this robot's completed tasks, in order
  std::vector<int> failed_tasks;   ///< this robot's tasks of the current plan that failed
  bool sequence_complete = false;  ///< nothing left to do in the plan
  int no_progress_events = 0;      ///< WaypointFollower::watch_progress() events, all tasks
};

class StatusTaskManager {
 public:
  /// `home_m` is where the robot returns after its last task when the plan asks for it.
  /// `planner`: the global planner of the robot's class (outlives the manager), nullptr in
  /// an empty world (travel legs are straight, as in the open plane).
  StatusTaskManager(const dds::Participant& participant, int robot_id, RobotType type,
                    const RobotTypeParams& params, const Eigen::Vector3d& home_m,
                    TaskListSubscriber& tasks, const environment::PathPlanner* planner = nullptr);

  /// The radius the robot's avoidance planner keeps clear (AvoidancePlanner::planning_radius_m();
  /// before this is set: the type's radius): how close it can come to a lost robot.
  void set_planning_radius_m(double radius_m) { planning_radius_m_ = radius_m; }

  /// The first plan arrived: reports every task ASSIGNED and starts from its first task.
  void start_plan(const Observation& observation);

  /// A re-plan (DESIGN.md, During the mission): the truth names a new plan. Done tasks stay
  /// done. When the new sequence starts with the task the robot is on, the robot carries
  /// on with it (the coordinator froze it); otherwise it drops the task at once (it was
  /// waiting for it, or the task was moved or cancelled) and starts the new sequence.
  void switch_plan(const Observation& observation);

  /// Advances with step k (possibly through several tasks at once); completed tasks add
  /// their non-motion cost to `usage`.
  void update(const Observation& observation, RobotUsage& usage);

  /// The waypoint to drive to now; nullopt when idle or waiting (hold position, yielding).
  std::optional<motion::Waypoint> target() const;
  const Progress& progress() const { return progress_; }
  /// The global path of the current travel leg; nullptr when none (no obstacles, or not
  /// travelling).
  const motion::GlobalRoute* route() const { return route_ ? &*route_ : nullptr; }
  bool available() const { return stage_ == Stage::kIdle; }  ///< a_i

 private:
  enum class Stage { kIdle, kWaitingInPlace, kTravel, kWaitingAtTask, kActive, kReturning };

  void publish(int task_id, tcf_msg_TaskState state, long long start_step, long long finish_step,
               double usage_m);
  void fail_current(const char* why, int cause, double usage_m);
  /// One transition; false when nothing more can happen this step.
  bool advance(const Observation& observation, RobotUsage& usage);
  bool begin_next(const Observation& observation, double usage_m);
  bool start_travel(const Observation& observation, double usage_m);
  void start_performing(const Observation& observation, double usage_m);
  std::optional<int> failed_prerequisite(const Observation& observation) const;
  bool prerequisites_done(const Observation& observation) const;
  /// The neighbours that hold their position, for the waypoint follower.
  void note_standing(const Observation& observation);
  /// A travel leg to `goal` begins: its global path, when there are obstacles.
  void plan_route(const Observation& observation, const motion::Waypoint& goal);
  /// Feeds the follower's no-progress watch while the robot drives.
  void watch_progress(const Observation& observation);

  int robot_id_;
  RobotType type_;
  RobotTypeParams params_;
  Eigen::Vector3d home_m_;
  TaskListSubscriber& tasks_;
  dds::Topic<tcf_msg_TaskStatus> topic_;
  dds::Writer<tcf_msg_TaskStatus> writer_;
  int plan_id_ = 0;
  Stage stage_ = Stage::kIdle;
  std::optional<Task> current_;
  std::optional<motion::WaypointFollower> follower_;
  double free_world_length_m_ = 0.0;  ///< planar length of the current task's free-world path
  const environment::PathPlanner* planner_;
  std::optional<motion::GlobalRoute> route_;     ///< while travelling, with a planner
  std::vector<motion::StandingRobot> standing_;  ///< this step's, see note_standing()
  double planning_radius_m_;                     ///< set_planning_radius_m()
  long long start_step_ = -1;
  long long step_ = 0;  ///< the observation being handled: what each status is stamped with
  bool returned_ = false;
  std::set<int> own_done_;
  std::set<int> failed_;  // this robot's failed tasks (others' come with the truth)
  Progress progress_;
};

}  // namespace tcf::agent

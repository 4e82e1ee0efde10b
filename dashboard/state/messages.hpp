#pragma once
// What the dashboard is fed: plain C++ mirrors of the IDL topics it subscribes to
// (idl/fleet.idl, mission.idl, perception.idl, sim.idl). The DDS layer (dashboard/dds)
// converts received samples into these (and a replay decodes recorded samples into them),
// so the state model and its tests never need DDS.
#include <array>
#include <string>
#include <variant>
#include <vector>

#include "common/scenario/scenario.hpp"

namespace tcf::dash {

/// Pose in RF_G: metres, yaw in radians (roll and pitch are not shown).
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double yaw_rad = 0.0;
};

/// fleet/announce (RobotAnnounce).
struct AnnounceMsg {
  int robot_id = 0;
  std::string type;  ///< robot type name (alpha, beta, ...)
  Pose start;
  double capacity_m = 0.0;  ///< u_i,max; +inf when unlimited
};

/// fleet/state (RobotState).
struct StateMsg {
  int robot_id = 0;
  int plan_id = 0;
  long long step = 0;
  Pose pose;
  double usage_m = 0.0;   ///< u_i travelled so far
  bool available = true;  ///< a_i: not moving to or performing a task
  int current_task = -1;  ///< task id, -1 when none
  int tasks_done = 0;
};

/// One task of a sequence (TaskSpec).
struct TaskSpecMsg {
  int id = 0;
  std::string type;  ///< A1, A2, B, C, D, E, F
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double cost_m = 0.0;
  std::vector<int> prerequisites;
  TaskGeometry geometry;
};

/// r<i>/task_sequence (TaskSequence).
struct SequenceMsg {
  int robot_id = 0;
  int plan_id = 0;
  double planned_usage_m = 0.0;
  bool return_to_start = false;    ///< drives back to its start after the last task
  std::vector<TaskSpecMsg> tasks;  ///< in execution order
};

/// Task life cycle (idl TaskState): travelling to it, waiting at it for a prerequisite,
/// performing it.
enum class TaskState { kAssigned, kTravelling, kWaiting, kActive, kDone, kFailed, kCancelled };

/// mission/task_status (TaskStatus).
struct TaskStatusMsg {
  int task_id = 0;
  int robot_id = 0;
  int plan_id = 0;
  TaskState state = TaskState::kAssigned;
  long long start_step = -1;   ///< -1 if not started
  long long finish_step = -1;  ///< -1 if not done
  double usage_m = 0.0;
};

enum class MissionState { kAllocating, kRunning, kFinished, kAborted };

/// mission/status (MissionStatus).
struct MissionStatusMsg {
  int plan_id = 0;
  MissionState state = MissionState::kAllocating;
  std::string scenario;
  std::string algorithm;
  int tasks_total = 0;
  int tasks_assigned = 0;
  int tasks_done = 0;
  double planned_makespan_s = 0.0;
  double total_cost_m = 0.0;
  std::string reason;  ///< why the mission ended, empty while running
};

/// poi/estimates (PoiEstimate): one robot's estimate of one tag.
struct PoiEstimateMsg {
  int robot_id = 0;
  int tag_id = 0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  int observations = 0;
  long long step = 0;
};

enum class AgentPhase { kIdle, kTravelling, kWaiting, kActive };

/// One robot in a truth snapshot (RobotTruth).
struct RobotTruthMsg {
  int robot_id = 0;
  std::string type;
  Pose pose;
  double radius_m = 0.0;       ///< inflated (safety) radius
  double body_radius_m = 0.0;  ///< physical radius
  bool lost = false;
  int task_id = -1;
  AgentPhase phase = AgentPhase::kIdle;
  double usage_m = 0.0;
  double travelled_m = 0.0;
};

/// sim/truth (TruthSnapshot).
struct TruthMsg {
  long long step = 0;
  double time_s = 0.0;
  double dt_s = 0.0;
  int plan_id = 0;
  std::vector<RobotTruthMsg> robots;
  std::vector<int> done_tasks;
  double min_separation_m = 0.0;
  double min_clearance_m = 0.0;
  double min_obstacle_clearance_m = 1e9;  ///< body to blocking obstacle, m (1e9: none)
  bool finished = false;
  std::string end_reason;
};

/// mission/replan (MissionReplan): one re-plan of the coordinator, keyed by plan id.
struct ReplanMsg {
  int plan_id = 0;
  long long step = 0;                ///< lockstep step it took effect at
  std::string reason;                ///< "robot 1 lost; r-7: add task 100; tag 3 -> task 1003", ...
  std::vector<int> tasks_moved;      ///< open tasks that changed robot
  std::vector<int> tasks_added;      ///< tasks new in this plan (requests, POIs)
  std::vector<int> tasks_cancelled;  ///< tasks cancelled by this plan
  std::vector<int> unallocatable;    ///< tasks no live robot can take
  double runtime_s = 0.0;            ///< time the re-plan took
};

/// mission/task_request_reply (TaskRequestReply): the answer to one run-time request.
struct RequestReplyMsg {
  std::string request_id;
  bool accepted = false;
  int task_id = -1;     ///< the task added or cancelled
  int plan_id = 0;      ///< plan that contains the change (accepted)
  int robot_id = -1;    ///< robot the added task went to, -1 otherwise
  long long step = -1;  ///< step the change took effect at
  std::string reason;   ///< why it was rejected ("key: reason"), or what else changed
};

/// fleet/path (RobotPath): the global path of a robot's current travel leg.
struct PathMsg {
  int robot_id = 0;
  int plan_id = 0;
  long long step = 0;                            ///< step whose truth it was planned from
  int task_id = -1;                              ///< the leg's task, -1 for the way home
  int revision = 0;                              ///< grows with every path the agent writes
  bool found = true;                             ///< false: no path, the leg is straight
  std::vector<std::array<double, 2>> waypoints;  ///< start, corners, goal (m); empty: no leg
};

using Message = std::variant<AnnounceMsg, StateMsg, SequenceMsg, TaskStatusMsg, MissionStatusMsg,
                             PoiEstimateMsg, TruthMsg, ReplanMsg, RequestReplyMsg, PathMsg>;

/// A message with the sim time it belongs to (a replay's pace: step x dt).
struct RecordedMessage {
  double time_s = 0.0;  ///< >= 0
  Message message;
};

/// Where a live poll (dashboard/dds/fleet_subscriber.cpp) takes the message's topic:
/// announcements, mission status, sequences, truth, states, re-plans, replies, task
/// statuses, POI estimates. The recorder applies the samples of one step in this order and a
/// replay plays them so, so both build the state a live dashboard would.
int poll_rank(const Message& message);

const char* to_string(TaskState state);     ///< "assigned", "travelling", ...
const char* to_string(MissionState state);  ///< "allocating", "running", ...
const char* to_string(AgentPhase phase);    ///< "idle", "travelling", "waiting", "active"
bool task_state_from_string(const std::string& name, TaskState& out);
bool mission_state_from_string(const std::string& name, MissionState& out);
bool agent_phase_from_string(const std::string& name, AgentPhase& out);

}  // namespace tcf::dash

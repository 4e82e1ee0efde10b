#pragma once
// The plain views of the mission the coordinator's logic works on (OnlineMission, the report,
// the tracker's callers), with no DDS type in them: the DDS side (SystemMonitor,
// OnlineChannels, request_check) fills them from samples, and a unit test builds them by hand.
#include <Eigen/Core>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace tcf::mission {

/// What an agent is doing about its current task (the IDL's AgentPhase, same order).
enum class AgentPhase { kIdle, kTravelling, kWaiting, kActive };

/// A run-time request as read from mission/task_request, checked.
struct TaskRequestIn {
  std::string request_id;
  bool cancel = false;
  std::string task_yaml;  ///< add: the task as a YAML flow map
  int task_id = -1;       ///< cancel: the task to cancel
};

/// When a request was written (its sample's source timestamp), taken by the coordinator and
/// first answered, wall-clock s since the epoch (0: not yet). For the report: where the
/// time of a request's answer goes (delivery to the coordinator, its hold, delivery back).
struct RequestTiming {
  double written_unix_s = 0.0;
  double taken_unix_s = 0.0;
  double replied_unix_s = 0.0;
};

struct TaskRequestReplyOut {
  std::string request_id;
  bool accepted = false;
  int task_id = -1;
  int plan_id = 0;
  int robot_id = -1;
  long long step = -1;
  std::string reason;
};

/// One re-plan, as published and reported.
struct ReplanRecord {
  int plan_id = 0;
  long long step = 0;
  std::string reason;
  std::vector<int> moved, added, cancelled, unallocatable;
  double runtime_s = 0.0;
};

/// The latest fleet/state of a robot.
struct RobotView {
  long long step = -1;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double usage_m = 0.0;
  bool available = true;
  int current_task = -1;
  int no_progress_events = 0;  ///< its follower's no-progress events so far
};

/// One robot in the latest truth snapshot.
struct RobotTruthView {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  int task_id = -1;  ///< as its agent last reported
  AgentPhase phase = AgentPhase::kIdle;
  double usage_m = 0.0;  ///< agent-reported usage so far, m
  int poi_revision = 0;  ///< PoiEstimate samples the agent had written
  bool lost = false;
};

/// The latest truth snapshot, summarised. The robots' entries (robots, usage_m,
/// travelled_m) are those of the last hold or final snapshot: the coordinator reads them
/// only there; step by step, fleet/state carries each robot's state.
struct TruthView {
  long long step = 0;
  int plan_id = 0;
  bool hold = false;  ///< the sim waits at `step` for a re-plan
  std::map<int, RobotTruthView> robots;
  double time_s = 0.0;
  double dt_s = 0.1;
  std::set<int> lost;                 ///< robots lost so far
  std::map<int, double> usage_m;      ///< agent-reported usage per robot
  std::map<int, double> travelled_m;  ///< sim-integrated planar distance per robot
  double min_separation_m = 0.0;
  double min_clearance_m = 0.0;
  double min_obstacle_clearance_m = 1e9;  ///< body to blocking obstacle, m (1e9: none)
  bool finished = false;
  std::string end_reason;
};

}  // namespace tcf::mission

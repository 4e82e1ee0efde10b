#pragma once
// The one table of topic names (ROS 2 style): fleet-wide topics keyed by robot or task id,
// per-robot streams under the robot's namespace "r<i>/" (thesis Figure 5.6).
#include <string>

namespace tcf::topics {

inline constexpr const char* kAnnounce = "fleet/announce";                      ///< RobotAnnounce
inline constexpr const char* kState = "fleet/state";                            ///< RobotState
inline constexpr const char* kPath = "fleet/path";                              ///< RobotPath
inline constexpr const char* kTaskStatus = "mission/task_status";               ///< TaskStatus
inline constexpr const char* kMissionStatus = "mission/status";                 ///< MissionStatus
inline constexpr const char* kTruth = "sim/truth";                              ///< TruthSnapshot
inline constexpr const char* kPoiEstimates = "poi/estimates";                   ///< PoiEstimate
inline constexpr const char* kPoiDetections = "poi/detections";                 ///< PoiDetections
inline constexpr const char* kSimControl = "sim/control";                       ///< SimControl
inline constexpr const char* kTaskRequest = "mission/task_request";             ///< TaskRequest
inline constexpr const char* kTaskRequestReply = "mission/task_request_reply";  ///< reply
inline constexpr const char* kReplan = "mission/replan";                        ///< MissionReplan
inline constexpr const char* kAgentHosts = "sim/agent_hosts";                   ///< AgentHostHello
inline constexpr const char* kHostCmdVel = "sim/host_cmd_vel";                  ///< HostCommands

/// Namespace of robot `robot_id`: "r<id>".
std::string robot_namespace(int robot_id);
/// "r<id>/task_sequence": TaskSequence, coordinator -> agent.
std::string task_sequence(int robot_id);
/// "r<id>/cmd_vel": VelocityCommand, agent -> sim.
std::string cmd_vel(int robot_id);
/// "r<id>/truth": LocalTruth, sim -> agent (its entry and neighbourhood of sim/truth).
std::string truth(int robot_id);
/// "h<host_id>/truth": HostTruth, sim -> an agent process hosting several robots.
std::string host_truth(int host_id);
/// "r<id>/camera/image": CameraFrame, sim -> UAV agent.
std::string camera_image(int robot_id);
/// "r<id>/camera/preview": CameraFrame at half resolution, sim -> views (dashboard), written
/// only while a reader is matched.
std::string camera_preview(int robot_id);

}  // namespace tcf::topics

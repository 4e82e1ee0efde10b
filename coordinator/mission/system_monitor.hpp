#pragma once
// SystemMonitor (Table 5.1 system_monitor): follows the fleet over DDS - announces, each
// robot's pose S_i, usage u_i and availability a_i, task status, and the sim's truth
// (step, lost robots, separation, the last snapshot), the UAVs' POI estimates and their raw
// detections. Malformed
// messages (unknown robot or task id, non-finite pose, wrong robot type) are rejected with a logged
// error.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/perception/poi_estimate.hpp"
#include "common/scenario/scenario.hpp"
#include "coordinator/mission/mission_tracker.hpp"

namespace tcf::mission {

/// The latest fleet/state of a robot.
struct RobotView {
  long long step = -1;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double usage_m = 0.0;
  bool available = true;
  int current_task = -1;
};

/// One robot in the latest truth snapshot.
struct RobotTruthView {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  int task_id = -1;  ///< as its agent last reported
  tcf_msg_AgentPhase phase = tcf_msg_PHASE_IDLE;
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

class SystemMonitor {
 public:
  SystemMonitor(const dds::Participant& participant, const Scenario& scenario);

  std::vector<dds_entity_t> conditions() const;

  /// Takes everything received. Task status and done sets go to `tracker` when given.
  void poll(MissionTracker* tracker);

  /// Scenario robots that have not announced yet, ascending.
  std::vector<int> missing_announces() const;
  const std::map<int, RobotView>& robots() const { return robots_; }
  const std::optional<TruthView>& truth() const { return truth_; }
  /// Each robot's latest estimate of each tag it saw, keyed (robot id, tag id).
  const std::map<std::pair<int, int>, perception::PoiEstimate>& poi_estimates() const {
    return poi_estimates_;
  }
  /// Every raw detection received (poi/detections), in arrival order; each robot's in step
  /// order.
  const std::vector<perception::RawObservation>& poi_detections() const { return poi_detections_; }
  /// Robots whose fleet/state liveliness ended (their agent died or hung), ascending.
  const std::set<int>& liveliness_lost() const { return liveliness_lost_; }
  /// Highest PoiEstimate revision received per robot id.
  const std::map<int, int>& poi_revisions() const { return poi_revisions_; }
  /// Raw detections received per (robot id, tag id).
  const std::map<std::pair<int, int>, int>& detection_counts() const { return detection_counts_; }

 private:
  void take_announces();
  void take_states();
  void take_statuses(MissionTracker* tracker);
  void take_truth(MissionTracker* tracker);
  void update_truth(const tcf_msg_TruthSnapshot& msg, bool with_robots);
  void take_poi_estimates();
  void take_poi_detections();

  const Scenario& scenario_;
  std::uint32_t done_seen_ = 0;  ///< length of the last done list given to the tracker
  dds::Topic<tcf_msg_RobotAnnounce> announce_topic_;
  dds::Reader<tcf_msg_RobotAnnounce> announce_reader_;
  dds::Topic<tcf_msg_RobotState> state_topic_;
  dds::Reader<tcf_msg_RobotState> state_reader_;
  dds::Topic<tcf_msg_TaskStatus> status_topic_;
  dds::Reader<tcf_msg_TaskStatus> status_reader_;
  dds::Topic<tcf_msg_TruthSnapshot> truth_topic_;
  dds::Reader<tcf_msg_TruthSnapshot> truth_reader_;
  dds::Topic<tcf_msg_PoiEstimate> poi_topic_;
  dds::Reader<tcf_msg_PoiEstimate> poi_reader_;
  dds::Topic<tcf_msg_PoiDetections> detection_topic_;
  dds::Reader<tcf_msg_PoiDetections> detection_reader_;
  std::set<int> announced_;
  std::map<int, RobotView> robots_;
  std::optional<TruthView> truth_;
  std::map<std::pair<int, int>, perception::PoiEstimate> poi_estimates_;
  std::vector<perception::RawObservation> poi_detections_;
  std::map<std::pair<int, int>, int> detection_counts_;
  std::map<int, int> poi_revisions_;
  std::set<int> liveliness_lost_;
};

}  // namespace tcf::mission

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
#include "coordinator/mission/mission_views.hpp"
#include "coordinator/mission/poi_book.hpp"

namespace tcf::mission {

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
    return pois_.estimates();
  }
  /// Every raw detection received (poi/detections), in arrival order; each robot's in step
  /// order.
  const std::vector<perception::RawObservation>& poi_detections() const {
    return pois_.detections();
  }
  /// Robots whose fleet/state liveliness ended (their agent died or hung), ascending.
  const std::set<int>& liveliness_lost() const { return liveliness_lost_; }
  /// Highest PoiEstimate revision received per robot id.
  const std::map<int, int>& poi_revisions() const { return pois_.revisions(); }
  /// Raw detections received per (robot id, tag id).
  const std::map<std::pair<int, int>, int>& detection_counts() const {
    return pois_.detection_counts();
  }
  /// All of the above, as journaled for lost robots (poi_book.hpp).
  const PoiBook& pois() const { return pois_; }
  PoiBook& pois() { return pois_; }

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
  PoiBook pois_;
  std::set<int> liveliness_lost_;
};

}  // namespace tcf::mission

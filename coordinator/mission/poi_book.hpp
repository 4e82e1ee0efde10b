#pragma once
// What the coordinator received on poi/estimates and poi/detections (SystemMonitor), kept
// per robot and tag, and the part of it a journal must keep: a lost robot's agent stops, and
// its latched samples die with its writers, so a coordinator restarted after the loss gets
// them only from its own file (lost_pois_to_json / restore_lost_pois).
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>
#include <vector>

#include "common/perception/poi_estimate.hpp"

namespace tcf::mission {

class PoiBook {
 public:
  /// Keeps `estimate` as robot's estimate of tag unless a newer revision is held (a restarted
  /// agent may send an older one again). Returns whether it was kept.
  bool add_estimate(int robot_id, int revision, const perception::PoiEstimate& estimate);
  /// Keeps one frame's detections of a robot; a frame already taken is ignored (a restarted
  /// agent may send it again). Returns whether they were kept.
  bool add_frame(int robot_id, long long step, const std::vector<perception::RawObservation>& seen);

  /// Each robot's latest estimate of each tag it saw, keyed (robot id, tag id).
  const std::map<std::pair<int, int>, perception::PoiEstimate>& estimates() const {
    return estimates_;
  }
  /// Highest estimate revision received per robot id.
  const std::map<int, int>& revisions() const { return revisions_; }
  /// Every raw detection kept, in arrival order; each robot's in step order.
  const std::vector<perception::RawObservation>& detections() const { return detections_; }
  /// Raw detections per (robot id, tag id).
  const std::map<std::pair<int, int>, int>& detection_counts() const { return detection_counts_; }

 private:
  std::map<std::pair<int, int>, perception::PoiEstimate> estimates_;
  std::map<std::pair<int, int>, int> estimate_revisions_;  // (robot, tag) -> newest
  std::map<int, int> revisions_;
  std::vector<perception::RawObservation> detections_;
  std::map<std::pair<int, int>, int> detection_counts_;
  std::set<std::pair<int, long long>> frames_;  // (robot, step) taken

  friend nlohmann::json lost_pois_to_json(const PoiBook& book, const std::set<int>& robots);
};

/// The estimates (with their revisions) and the detections of `robots`.
nlohmann::json lost_pois_to_json(const PoiBook& book, const std::set<int>& robots);
/// Adds what lost_pois_to_json wrote to `book` (as samples received again). Throws
/// nlohmann::json exceptions on a malformed document (the caller names the file).
void restore_lost_pois(const nlohmann::json& json, PoiBook& book);

}  // namespace tcf::mission

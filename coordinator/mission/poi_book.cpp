#include "coordinator/mission/poi_book.hpp"

#include <algorithm>

namespace tcf::mission {

bool PoiBook::add_estimate(int robot_id, int revision, const perception::PoiEstimate& estimate) {
  int& newest = estimate_revisions_[{robot_id, estimate.tag_id}];
  if (revision < newest) return false;
  newest = revision;
  estimates_[{robot_id, estimate.tag_id}] = estimate;
  int& robot_revision = revisions_[robot_id];
  robot_revision = std::max(robot_revision, revision);
  return true;
}

bool PoiBook::add_frame(int robot_id, long long step,
                        const std::vector<perception::RawObservation>& seen) {
  if (!frames_.emplace(robot_id, step).second) return false;
  for (const perception::RawObservation& o : seen) {
    detections_.push_back(o);
    ++detection_counts_[{o.robot_id, o.tag_id}];
  }
  return true;
}

namespace {
nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d vec(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}
}  // namespace

// Doubles are written with 17 significant digits (nlohmann), so they come back bit for bit:
// a restarted coordinator fuses exactly what the unkilled one would.
nlohmann::json lost_pois_to_json(const PoiBook& book, const std::set<int>& robots) {
  nlohmann::json estimates = nlohmann::json::array();
  for (const auto& [key, estimate] : book.estimates_) {
    if (!robots.contains(key.first)) continue;
    nlohmann::json covariance = nlohmann::json::array();
    for (int i = 0; i < 9; ++i) covariance.push_back(estimate.covariance_m2(i / 3, i % 3));
    estimates.push_back({{"robot", key.first},
                         {"revision", book.estimate_revisions_.at(key)},
                         {"id", estimate.id},
                         {"tag_id", estimate.tag_id},
                         {"position_m", vec(estimate.position_m)},
                         {"covariance_m2", covariance},
                         {"observations", estimate.observations},
                         {"inlier_weight", estimate.inlier_weight}});
  }
  nlohmann::json detections = nlohmann::json::array();
  for (const perception::RawObservation& o : book.detections_) {
    if (!robots.contains(o.robot_id)) continue;
    detections.push_back(
        {o.robot_id, o.step, o.tag_id, vec(o.position_m), vec(o.camera_m), o.range_m});
  }
  return {{"robots", robots}, {"estimates", estimates}, {"detections", detections}};
}

void restore_lost_pois(const nlohmann::json& json, PoiBook& book) {
  for (const nlohmann::json& e : json.at("estimates")) {
    perception::PoiEstimate estimate;
    estimate.id = e.at("id").get<int>();
    estimate.tag_id = e.at("tag_id").get<int>();
    estimate.position_m = vec(e.at("position_m"));
    const nlohmann::json& c = e.at("covariance_m2");
    for (int i = 0; i < 9; ++i) estimate.covariance_m2(i / 3, i % 3) = c.at(i).get<double>();
    estimate.observations = e.at("observations").get<int>();
    estimate.inlier_weight = e.at("inlier_weight").get<double>();
    book.add_estimate(e.at("robot").get<int>(), e.at("revision").get<int>(), estimate);
  }
  // A robot's revision (its estimate count) is the newest kept one: add_estimate() made it.
  // Frame by frame, in the order they were received.
  std::vector<perception::RawObservation> frame;
  const nlohmann::json& detections = json.at("detections");
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const nlohmann::json& d = detections.at(i);
    perception::RawObservation o;
    o.robot_id = d.at(0).get<int>();
    o.step = d.at(1).get<long>();
    o.tag_id = d.at(2).get<int>();
    o.position_m = vec(d.at(3));
    o.camera_m = vec(d.at(4));
    o.range_m = d.at(5).get<double>();
    frame.push_back(o);
    const bool last = i + 1 == detections.size() || detections.at(i + 1).at(0) != d.at(0) ||
                      detections.at(i + 1).at(1) != d.at(1);
    if (last) {
      book.add_frame(o.robot_id, o.step, frame);
      frame.clear();
    }
  }
}

}  // namespace tcf::mission

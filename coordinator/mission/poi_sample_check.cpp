#include "coordinator/mission/poi_sample_check.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/dds/sequence.hpp"

namespace tcf::mission {
namespace {
bool known_tag(int tag_id) { return tag_id >= -1 && tag_id <= kMaxTagId; }
}  // namespace

Checked<perception::PoiEstimate> check_poi_estimate(const tcf_msg_PoiEstimate& msg,
                                                    const Scenario& scenario) {
  if (scenario.robot_index(msg.robot_id) < 0) {
    return fmt::format("unknown robot id {}", msg.robot_id);
  }
  bool finite = std::isfinite(msg.x) && std::isfinite(msg.y) && std::isfinite(msg.z);
  for (const double c : msg.covariance_m2) finite = finite && std::isfinite(c);
  if (!finite || msg.observations < 1) {
    return fmt::format("robot {} tag {}: non-finite or no observations", msg.robot_id, msg.tag_id);
  }
  // A larger id would overflow the POI task id (first_task_id + tag_id).
  if (!known_tag(msg.tag_id)) {
    return fmt::format("robot {}: tag {} not in tag36h11 (0..{})", msg.robot_id, msg.tag_id,
                       kMaxTagId);
  }
  perception::PoiEstimate e;
  e.id = msg.tag_id;
  e.tag_id = msg.tag_id;
  e.position_m = Eigen::Vector3d(msg.x, msg.y, msg.z);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) e.covariance_m2(r, c) = msg.covariance_m2[3 * r + c];
  }
  e.observations = msg.observations;
  return e;
}

Checked<std::vector<perception::RawObservation>> check_poi_detections(
    const tcf_msg_PoiDetections& msg, const Scenario& scenario) {
  if (scenario.robot_index(msg.robot_id) < 0) {
    return fmt::format("unknown robot id {}", msg.robot_id);
  }
  std::vector<perception::RawObservation> out;
  for (const tcf_msg_PoiDetection& d : dds::view(msg.detections)) {
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) ||
        !std::isfinite(d.range_m)) {
      return fmt::format("robot {} step {}: non-finite position", msg.robot_id, msg.step);
    }
    if (!known_tag(d.tag_id)) {
      return fmt::format("robot {} step {}: tag {} not in tag36h11 (0..{})", msg.robot_id, msg.step,
                         d.tag_id, kMaxTagId);
    }
    perception::RawObservation o;
    o.tag_id = d.tag_id;
    o.position_m = Eigen::Vector3d(d.x, d.y, d.z);
    o.range_m = d.range_m;
    o.step = static_cast<long>(msg.step);
    o.robot_id = msg.robot_id;
    out.push_back(o);
  }
  return out;
}

}  // namespace tcf::mission

#include "coordinator/mission/poi_sample_check.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/dds/sequence.hpp"
#include "common/perception/poi_messages.hpp"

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
  return perception::from_message(msg);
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
    out.push_back(perception::from_message(d, msg.robot_id, msg.step));
  }
  return out;
}

}  // namespace tcf::mission

#include "common/perception/poi_messages.hpp"

namespace tcf::perception {

tcf_msg_PoiEstimate to_message(const PoiEstimate& e, int robot_id, long long step, int revision) {
  tcf_msg_PoiEstimate msg{};
  msg.robot_id = robot_id;
  msg.tag_id = e.tag_id;
  msg.x = e.position_m.x();
  msg.y = e.position_m.y();
  msg.z = e.position_m.z();
  msg.observations = e.observations;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) msg.covariance_m2[3 * r + c] = e.covariance_m2(r, c);
  }
  msg.step = step;
  msg.revision = revision;
  return msg;
}

PoiEstimate from_message(const tcf_msg_PoiEstimate& msg) {
  PoiEstimate e;
  e.id = msg.tag_id;
  e.tag_id = msg.tag_id;
  e.position_m = Eigen::Vector3d(msg.x, msg.y, msg.z);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) e.covariance_m2(r, c) = msg.covariance_m2[3 * r + c];
  }
  e.observations = msg.observations;
  return e;
}

tcf_msg_PoiDetection to_message(const RawObservation& o) {
  return {o.tag_id, o.position_m.x(), o.position_m.y(), o.position_m.z(), o.range_m};
}

RawObservation from_message(const tcf_msg_PoiDetection& d, int robot_id, long long step) {
  RawObservation o;
  o.tag_id = d.tag_id;
  o.position_m = Eigen::Vector3d(d.x, d.y, d.z);
  o.range_m = d.range_m;
  o.step = static_cast<long>(step);
  o.robot_id = robot_id;
  return o;
}

}  // namespace tcf::perception

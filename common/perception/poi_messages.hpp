#pragma once
// The POI types (poi_estimate.hpp) to and from their DDS messages (idl/perception.idl), written
// once for the agent that publishes them and the coordinator that reads them. Only the
// fields are copied: a received sample is validated first (coordinator/mission/
// poi_sample_check). In a library of its own (tcf_poi_messages) so that
// tcf_perception_common stays free of the IDL and DDS.
#include "common/perception/poi_estimate.hpp"
#include "idl/perception.h"

namespace tcf::perception {

/// Robot `robot_id`'s estimate `e` for poi/estimates, of the frame at `step`, its
/// `revision`-th PoiEstimate sample.
tcf_msg_PoiEstimate to_message(const PoiEstimate& e, int robot_id, long long step, int revision);

/// A received estimate (id = tag id, as grouped by tag id).
PoiEstimate from_message(const tcf_msg_PoiEstimate& msg);

/// One raw estimate for poi/detections (robot and step are the sample's).
tcf_msg_PoiDetection to_message(const RawObservation& o);

/// A received detection of robot `robot_id`'s frame at `step` (camera_m is not sent: zero).
RawObservation from_message(const tcf_msg_PoiDetection& d, int robot_id, long long step);

}  // namespace tcf::perception

#pragma once
// Validation of the POI samples the coordinator reads (poi/estimates, poi/detections), pure
// (no DDS call) so that libFuzzer drives it: a robot of the scenario, finite numbers, a tag
// id of tag36h11 (or -1, unknown), an estimate fused from >= 1 observation.
#include <vector>

#include "common/core/checked.hpp"
#include "common/dds/sample_check.hpp"
#include "common/perception/poi_estimate.hpp"
#include "common/scenario/scenario.hpp"
#include "idl/perception.h"

namespace tcf::mission {

/// Largest tag36h11 code id; the POI task of a tag has id first_task_id + tag_id.
inline constexpr int kMaxTagId = dds::kMaxPoiTagId;

/// The estimate converted, or why it is rejected.
Checked<perception::PoiEstimate> check_poi_estimate(const tcf_msg_PoiEstimate& msg,
                                                    const Scenario& scenario);

/// The frame's detections converted (robot and step set), or why the sample is rejected.
Checked<std::vector<perception::RawObservation>> check_poi_detections(
    const tcf_msg_PoiDetections& msg, const Scenario& scenario);

}  // namespace tcf::mission

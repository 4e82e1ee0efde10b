#pragma once
// Validation of one mission/task_request sample, pure (no DDS call) so that libFuzzer
// drives it: a request id of 1 to 200 characters and a known kind. The task of an add is
// then read by parse_task_text and checked against the mission (OnlineMission).
#include <string>

#include "common/core/checked.hpp"
#include "coordinator/mission/mission_views.hpp"
#include "idl/mission.h"

namespace tcf::mission {

/// A request as received (not yet checked against the mission).

/// True when the request's id can name it in a reply (1 to 200 characters).
bool has_usable_request_id(const tcf_msg_TaskRequest& msg);

/// The request converted, or why it is rejected (answered in a reply when the id is
/// usable, else only logged).
Checked<TaskRequestIn> check_request(const tcf_msg_TaskRequest& msg);

}  // namespace tcf::mission

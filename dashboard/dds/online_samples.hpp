#pragma once
// Samples of mission/replan and mission/task_request_reply as the dashboard reads them (the
// IDL types; their MessageTraits are in common/dds/messages.hpp).
#include "common/dds/messages.hpp"

namespace tcf::dash {

using ReplanSample = tcf_msg_MissionReplan;
using RequestReplySample = tcf_msg_TaskRequestReply;

}  // namespace tcf::dash

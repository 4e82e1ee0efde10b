#pragma once
// Samples of mission/replan and mission/task_request_reply as the dashboard reads them.
// common/dds/messages.hpp maps IDL types to topic descriptors (MessageTraits) and, at this
// commit, has no entry for these two types; the coordinator's side will add them there.
// Deriving a type of the same layout gives the dashboard its own entry that cannot clash
// with that one (a second explicit specialization of the same type would not compile).
// Once messages.hpp has them, these two can become plain aliases of the IDL types.
#include "common/dds/messages.hpp"

namespace tcf::dash {

struct ReplanSample : tcf_msg_MissionReplan {};
struct RequestReplySample : tcf_msg_TaskRequestReply {};

}  // namespace tcf::dash

namespace tcf::dds {

template <>
struct MessageTraits<dash::ReplanSample> {
  static const dds_topic_descriptor_t* descriptor() { return &tcf_msg_MissionReplan_desc; }
};
template <>
struct MessageTraits<dash::RequestReplySample> {
  static const dds_topic_descriptor_t* descriptor() { return &tcf_msg_TaskRequestReply_desc; }
};

}  // namespace tcf::dds

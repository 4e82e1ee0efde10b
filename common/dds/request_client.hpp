#pragma once
// The client side of run-time requests, as `tcf request` and the request-storm benchmark use
// it: a participant with the client discovery profile (client_config.hpp: it announces itself
// only to the fleet's first indices, so a storm of clients does not discover each other), the
// mission/task_request writer (latched, keep-all: none may be lost, a coordinator that matches
// later still gets it) and the mission/task_request_reply reader (latched), with a waitset on
// the replies.
#include "common/dds/client_config.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"
#include "common/dds/waitset.hpp"
#include "idl/mission.h"

namespace tcf::dds {

struct RequestClient {
  /// `name` names the participant (for Cyclone's logs and traces).
  RequestClient(const DdsOptions& options, const char* name)
      : participant(with_client_profile(options), name),
        request_topic(participant, topics::kTaskRequest),
        writer(participant, request_topic, qos::latched_keep_all()),
        reply_topic(participant, topics::kTaskRequestReply),
        reader(participant, reply_topic, qos::latched()),
        waitset(participant) {
    waitset.attach(reader.data_available());
  }

  Participant participant;
  Topic<tcf_msg_TaskRequest> request_topic;
  Writer<tcf_msg_TaskRequest> writer;
  Topic<tcf_msg_TaskRequestReply> reply_topic;
  Reader<tcf_msg_TaskRequestReply> reader;
  WaitSet waitset;

 private:
  static DdsOptions with_client_profile(DdsOptions options) {
    options.config_text = client_config(resolve_config(options), options.domain_id);
    return options;
  }
};

}  // namespace tcf::dds

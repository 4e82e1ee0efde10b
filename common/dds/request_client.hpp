#pragma once
// The client side of run-time requests, as `tcf request` and the request-storm benchmark use
// it: a participant with the client discovery profile (client_config.hpp: it announces itself
// only to the fleet's first indices, so a storm of clients does not discover each other), the
// mission/task_request writer and the mission/task_request_reply reader, with a waitset on
// the replies.
// QoS: both latched (reliable, transient-local, keep last 1 per instance). Every request is
// an instance of its own (the key is its id), so keep-last 1 loses none, and a coordinator
// that matches later still gets it. Not the keep-last 100000 of poi/detections: Cyclone's
// writer history indexes each new instance with an array of `depth` slots, allocated and
// cleared when the instance is first written (800 kB and 100000 stores per request), which
// made a write of a new request cost ~18 ms on a loaded machine and spread a burst of 100
// written from one process over 1.8 s (docs/benchmarks/requests.md).
#include <chrono>
#include <thread>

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
        writer(participant, request_topic, qos::latched()),
        reply_topic(participant, topics::kTaskRequestReply),
        reader(participant, reply_topic, qos::latched()),
        waitset(participant) {
    waitset.attach(reader.data_available());
  }

  /// Waits until the coordinator's request reader and reply writer are both matched (or the
  /// deadline passes; false then). Written after this, a request travels as live data and
  /// its reply finds the reader matched, instead of each waiting for the other side's
  /// discovery and a history exchange (heartbeat, acknack, retransmit).
  template <class Clock>
  bool wait_for_coordinator(typename Clock::time_point deadline) {
    while (writer.matched_readers() == 0 || reader.matched_writers() == 0) {
      if (Clock::now() >= deadline) return false;
      // Not the waitset: replies to other requests (the reply writer's history) may already
      // be waiting unread, and would wake it at once, every time.
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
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

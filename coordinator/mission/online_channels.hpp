#pragma once
// The coordinator's DDS side of online coordination (DESIGN.md, During the mission):
// run-time requests in (mission/task_request) and their replies out
// (mission/task_request_reply), the lockstep's control out (sim/control: hold requests,
// robots found lost, releases of holds under a plan) and each re-plan (mission/replan) for
// the dashboard. QoS: all latched keep-last 1 (a request is an instance of its own, keyed by
// its id, so none is lost).
#include <map>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "coordinator/mission/mission_views.hpp"
#include "coordinator/mission/request_check.hpp"

namespace tcf::mission {

class OnlineChannels {
 public:
  explicit OnlineChannels(const dds::Participant& participant);

  dds_entity_t requests_available() const { return request_reader_.data_available(); }
  /// Requests that arrived since the last call, in arrival order. A message with an empty
  /// request id or an unknown kind is answered with a rejection here.
  std::vector<TaskRequestIn> take_requests();
  void reply(const TaskRequestReplyOut& reply);

  /// sim/control: the hold at `step` is answered; the robots execute `plan_id` from it.
  /// Hold requests made after this call ask for the next hold (released_hold_request).
  void release(int plan_id, long long step);
  /// sim/control: asks the sim to hold at its next step (a request is waiting).
  void request_hold(int plan_id);
  /// sim/control: robots the coordinator found lost (liveliness); the sim stops waiting.
  void declare_lost(int plan_id, const std::vector<int>& robots);
  /// Task ids added to the mission (sent with every control sample from now on).
  void set_added_tasks(const std::vector<int>& ids) { added_tasks_ = ids; }
  /// The hold-request counter (a restarted coordinator continues its predecessor's).
  long hold_counter() const { return hold_counter_; }
  void set_hold_counter(long counter) { hold_counter_ = released_hold_counter_ = counter; }

  void publish_replan(const ReplanRecord& record);

  /// Per request id, the first sample's timing.
  const std::map<std::string, RequestTiming>& timings() const { return timings_; }

 private:
  void write_control(int plan_id);

  dds::Topic<tcf_msg_TaskRequest> request_topic_;
  dds::Reader<tcf_msg_TaskRequest> request_reader_;
  dds::Topic<tcf_msg_TaskRequestReply> reply_topic_;
  dds::Writer<tcf_msg_TaskRequestReply> reply_writer_;
  dds::Topic<tcf_msg_SimControl> control_topic_;
  dds::Writer<tcf_msg_SimControl> control_writer_;
  dds::Topic<tcf_msg_MissionReplan> replan_topic_;
  dds::Writer<tcf_msg_MissionReplan> replan_writer_;
  long long release_step_ = -1;
  long hold_counter_ = 0;
  long released_hold_counter_ = 0;  // hold_counter_ at the last release
  std::vector<int> lost_;
  std::vector<int> added_tasks_;
  std::map<std::string, RequestTiming> timings_;
};

}  // namespace tcf::mission

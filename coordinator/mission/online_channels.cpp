#include "coordinator/mission/online_channels.hpp"

#include <chrono>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::mission {
namespace {
double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
}  // namespace

OnlineChannels::OnlineChannels(const dds::Participant& participant)
    : request_topic_(participant, topics::kTaskRequest),
      request_reader_(participant, request_topic_, dds::qos::latched()),
      reply_topic_(participant, topics::kTaskRequestReply),
      reply_writer_(participant, reply_topic_, dds::qos::latched()),
      control_topic_(participant, topics::kSimControl),
      control_writer_(participant, control_topic_, dds::qos::latched()),
      replan_topic_(participant, topics::kReplan),
      replan_writer_(participant, replan_topic_, dds::qos::latched()) {}

std::vector<TaskRequestIn> OnlineChannels::take_requests() {
  std::vector<TaskRequestIn> out;
  const double now_s = unix_now_s();
  request_reader_.take_each([&](const tcf_msg_TaskRequest& msg, const dds_sample_info_t& info) {
    if (has_usable_request_id(msg)) {
      RequestTiming& t = timings_[dds::text(msg.request_id)];
      if (t.taken_unix_s == 0.0)
        t = {static_cast<double>(info.source_timestamp) * 1e-9, now_s, 0.0};
    }
    Checked<TaskRequestIn> in = check_request(msg);
    if (const std::string* reason = rejection(in)) {
      if (has_usable_request_id(msg)) {
        reply({dds::text(msg.request_id), false, -1, 0, -1, -1, *reason});
      } else {
        log::error("rejected {}: {}", request_topic_.name(), *reason);
      }
      return;
    }
    out.push_back(std::move(std::get<TaskRequestIn>(in)));
  });
  return out;
}

void OnlineChannels::reply(const TaskRequestReplyOut& r) {
  tcf_msg_TaskRequestReply msg{};
  msg.request_id = dds::borrow(r.request_id);
  msg.accepted = r.accepted;
  msg.task_id = r.task_id;
  msg.plan_id = r.plan_id;
  msg.robot_id = r.robot_id;
  msg.step = r.step;
  msg.reason = dds::borrow(r.reason);
  reply_writer_.write(msg);
  if (const auto it = timings_.find(r.request_id);
      it != timings_.end() && it->second.replied_unix_s == 0.0) {
    it->second.replied_unix_s = unix_now_s();
  }
  if (r.accepted) {
    log::info("request {} accepted: task {} (plan {}, robot {}, step {}){}", r.request_id,
              r.task_id, r.plan_id, r.robot_id, r.step, r.reason.empty() ? "" : "; " + r.reason);
  } else {
    log::error("request {} rejected: {}", r.request_id, r.reason);
  }
}

void OnlineChannels::write_control(int plan_id) {
  std::vector<int32_t> lost(lost_.begin(), lost_.end());
  std::vector<int32_t> added(added_tasks_.begin(), added_tasks_.end());
  tcf_msg_SimControl msg{};
  msg.plan_id = plan_id;
  msg.release_step = release_step_;
  msg.hold_request = hold_counter_;
  msg.released_hold_request = released_hold_counter_;
  dds::borrow(msg.lost_robots, lost);
  dds::borrow(msg.added_tasks, added);
  control_writer_.write(msg);
}

void OnlineChannels::release(int plan_id, long long step) {
  release_step_ = step;
  released_hold_counter_ = hold_counter_;  // every request taken so far is in this plan
  write_control(plan_id);
}

void OnlineChannels::request_hold(int plan_id) {
  ++hold_counter_;
  write_control(plan_id);
}

void OnlineChannels::declare_lost(int plan_id, const std::vector<int>& robots) {
  lost_ = robots;
  write_control(plan_id);
}

void OnlineChannels::publish_replan(const ReplanRecord& r) {
  std::vector<int32_t> moved(r.moved.begin(), r.moved.end());
  std::vector<int32_t> added(r.added.begin(), r.added.end());
  std::vector<int32_t> cancelled(r.cancelled.begin(), r.cancelled.end());
  std::vector<int32_t> unallocatable(r.unallocatable.begin(), r.unallocatable.end());
  tcf_msg_MissionReplan msg{};
  msg.plan_id = r.plan_id;
  msg.step = r.step;
  msg.reason = dds::borrow(r.reason);
  dds::borrow(msg.tasks_moved, moved);
  dds::borrow(msg.tasks_added, added);
  dds::borrow(msg.tasks_cancelled, cancelled);
  dds::borrow(msg.unallocatable, unallocatable);
  msg.runtime_s = r.runtime_s;
  replan_writer_.write(msg);
}

}  // namespace tcf::mission

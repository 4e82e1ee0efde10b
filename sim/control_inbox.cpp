#include "sim/control_inbox.hpp"

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::sim {

ControlInbox::ControlInbox(const dds::Participant& participant)
    : topic_(participant, topics::kSimControl), reader_(participant, topic_, dds::qos::latched()) {}

bool ControlInbox::poll() {
  bool changed = false;
  reader_.take_each([&](const tcf_msg_SimControl& msg) {
    const auto reject = [&](const char* reason) {
      log::error("rejected {}: {}", topic_.name(), reason);
    };
    if (msg.plan_id <= 0) return reject("plan id must be > 0");
    if (msg.release_step < -1) return reject("release step below -1");
    ControlState s;
    s.plan_id = msg.plan_id;
    s.release_step = msg.release_step;
    s.hold_request = msg.hold_request;
    for (const int32_t id : dds::view(msg.lost_robots)) {
      if (id < 0) return reject("negative robot id");
      s.lost_robots.push_back(id);
    }
    for (const int32_t id : dds::view(msg.added_tasks)) {
      if (id < 0) return reject("negative task id");
      s.added_tasks.push_back(id);
    }
    state_ = std::move(s);
    changed = true;
  });
  return changed;
}

}  // namespace tcf::sim

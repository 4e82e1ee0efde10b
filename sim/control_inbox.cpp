#include "sim/control_inbox.hpp"

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::sim {

ControlInbox::ControlInbox(const dds::Participant& participant)
    : topic_(participant, topics::kSimControl), reader_(participant, topic_, dds::qos::latched()) {}

bool ControlInbox::poll() {
  bool changed = false;
  reader_.take_each([&](const tcf_msg_SimControl& msg) {
    Checked<ControlState> checked = check_control(msg);
    if (const std::string* reason = rejection(checked)) {
      log::error("rejected {}: {}", topic_.name(), *reason);
      return;
    }
    state_ = std::move(std::get<ControlState>(checked));
    changed = true;
  });
  return changed;
}

}  // namespace tcf::sim

#pragma once
// The sim's side of sim/control (coordinator -> sim): the answers to holds (release of step
// k under a plan), hold requests, robots the coordinator found lost, and task ids added to
// the mission. Samples with non-positive plan ids or negative robot / task ids are rejected
// with a logged error.
#include <optional>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "sim/control_check.hpp"

namespace tcf::sim {

class ControlInbox {
 public:
  explicit ControlInbox(const dds::Participant& participant);

  dds_entity_t data_available() const { return reader_.data_available(); }

  /// Takes what arrived; true when a new valid sample came in.
  bool poll();
  /// The newest valid sample (nullopt before the first).
  const std::optional<ControlState>& state() const { return state_; }

 private:
  dds::Topic<tcf_msg_SimControl> topic_;
  dds::Reader<tcf_msg_SimControl> reader_;
  std::optional<ControlState> state_;
};

}  // namespace tcf::sim

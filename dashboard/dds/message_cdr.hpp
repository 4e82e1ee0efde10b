#pragma once
// The inverse of convert.hpp: a dashboard message as the raw DDS sample it came from (CDR of
// its IDL type), on its topic. Fields the message does not keep (velocities, covariances,
// revisions) are zero. With it a synthetic mission (synthetic_fleet.hpp) becomes a recording
// `dashboard --replay` plays, and tests check that recording and replay lose nothing.
#include <string>

#include "dashboard/state/messages.hpp"

namespace tcf::dash {

struct RawSample {
  std::string topic;    ///< "fleet/state", "r3/task_sequence", ...
  std::string type;     ///< IDL type name, "tcf::msg::RobotState"
  std::string cdr;      ///< XCDR1 little endian with its encapsulation header
  long long step = -1;  ///< the sample's own sim step, -1 when it has none
};

RawSample raw_sample(const Message& message);

}  // namespace tcf::dash

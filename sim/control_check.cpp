#include "sim/control_check.hpp"

#include "common/dds/sequence.hpp"

namespace tcf::sim {

Checked<ControlState> check_control(const tcf_msg_SimControl& msg) {
  if (msg.plan_id <= 0) return std::string("plan id must be > 0");
  if (msg.release_step < -1) return std::string("release step below -1");
  ControlState s;
  s.plan_id = msg.plan_id;
  s.release_step = msg.release_step;
  if (msg.released_hold_request < 0 || msg.released_hold_request > msg.hold_request) {
    return std::string("released hold request outside [0, hold_request]");
  }
  s.hold_request = msg.hold_request;
  s.released_hold_request = msg.released_hold_request;
  for (const int32_t id : dds::view(msg.lost_robots)) {
    if (id < 0) return std::string("negative robot id");
    s.lost_robots.push_back(id);
  }
  for (const int32_t id : dds::view(msg.added_tasks)) {
    if (id < 0) return std::string("negative task id");
    s.added_tasks.push_back(id);
  }
  return s;
}

}  // namespace tcf::sim

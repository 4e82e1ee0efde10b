#include "robot_agent/agent/local_truth_check.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/dds/finite.hpp"
#include "common/dds/sequence.hpp"

namespace tcf::agent {
namespace {
bool finite_truth(const tcf_msg_RobotTruth& r) {
  if (!dds::finite(r.pose) || !dds::finite(r.velocity)) return false;
  for (const double v : {r.radius_m, r.body_radius_m, r.usage_m, r.travelled_m}) {
    if (!std::isfinite(v)) return false;
  }
  return r.radius_m > 0.0 && r.body_radius_m >= 0.0;
}
}  // namespace

std::optional<std::string> check_local_truth(const tcf_msg_LocalTruth& msg, int robot_id) {
  if (msg.step < 0 || !(msg.dt_s > 0.0) || !std::isfinite(msg.dt_s) || !std::isfinite(msg.time_s)) {
    return "bad step, time or dt";
  }
  if (msg.plan_id < 0) return fmt::format("negative plan id {}", msg.plan_id);
  if (msg.robot_id != robot_id || msg.self.robot_id != robot_id) {
    return fmt::format("it is for robot {} (entry of robot {})", msg.robot_id, msg.self.robot_id);
  }
  if (!finite_truth(msg.self)) return "its own pose, velocity or radius is not valid";
  long long previous_id = -1;  // ids are >= 0 and ascending: no duplicate, no set needed
  for (const tcf_msg_RobotTruth& r : dds::view(msg.neighbours)) {
    if (!finite_truth(r)) {
      return fmt::format("neighbour {} has a non-finite pose or velocity or a bad radius",
                         r.robot_id);
    }
    if (r.robot_id == robot_id) return "the robot is its own neighbour";
    if (r.robot_id <= previous_id) {
      return fmt::format("neighbour ids not ascending ({} after {})", r.robot_id, previous_id);
    }
    previous_id = r.robot_id;
  }
  return std::nullopt;
}

}  // namespace tcf::agent

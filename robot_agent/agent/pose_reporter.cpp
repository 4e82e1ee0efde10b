#include "robot_agent/agent/pose_reporter.hpp"

#include <cmath>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::agent {
namespace {
bool finite_truth(const tcf_msg_RobotTruth& r) {
  for (const double v : {r.pose.x, r.pose.y, r.pose.z, r.pose.roll, r.pose.pitch, r.pose.yaw,
                         r.velocity.vx, r.velocity.vy, r.velocity.vz, r.velocity.yaw_rate,
                         r.radius_m, r.body_radius_m, r.usage_m, r.travelled_m}) {
    if (!std::isfinite(v)) return false;
  }
  return r.radius_m > 0.0 && r.body_radius_m >= 0.0;
}
}  // namespace

PoseReporter::PoseReporter(const dds::Participant& participant, int robot_id)
    : robot_id_(robot_id),
      truth_topic_(participant, topics::kTruth),
      truth_reader_(participant, truth_topic_, dds::qos::lockstep()),
      state_topic_(participant, topics::kState),
      state_writer_(participant, state_topic_, dds::qos::state()) {}

std::optional<Observation> PoseReporter::convert(const tcf_msg_TruthSnapshot& msg) const {
  if (msg.step < 0 || !(msg.dt_s > 0.0) || !std::isfinite(msg.dt_s) || !std::isfinite(msg.time_s)) {
    log::error("rejected sim/truth step {}: bad step, time or dt", msg.step);
    return std::nullopt;
  }
  Observation obs;
  obs.step = msg.step;
  obs.time_s = msg.time_s;
  obs.dt_s = msg.dt_s;
  obs.plan_id = msg.plan_id;
  obs.finished = msg.finished;
  obs.end_reason = dds::text(msg.end_reason);
  bool found_self = false;
  std::set<int> ids;
  for (const tcf_msg_RobotTruth& r : dds::view(msg.robots)) {
    if (!finite_truth(r)) {
      log::error("rejected sim/truth step {}: robot {} has a non-finite pose or velocity", msg.step,
                 r.robot_id);
      return std::nullopt;
    }
    if (!ids.insert(r.robot_id).second) {
      log::error("rejected sim/truth step {}: robot {} appears twice", msg.step, r.robot_id);
      return std::nullopt;
    }
    const Eigen::Vector3d position(r.pose.x, r.pose.y, r.pose.z);
    const Eigen::Vector3d velocity(r.velocity.vx, r.velocity.vy, r.velocity.vz);
    if (r.robot_id == robot_id_) {
      found_self = true;
      obs.self.position_m = position;
      obs.self.yaw_rad = r.pose.yaw;
      obs.self.velocity_mps = velocity;
      obs.self.yaw_rate_radps = r.velocity.yaw_rate;
      obs.self_lost = r.lost;
      obs.camera_frame = r.camera_frame;
    } else {
      obs.neighbours.push_back(
          {r.robot_id, position, velocity, r.pose.yaw, r.radius_m, r.body_radius_m, r.lost});
    }
  }
  if (!found_self) {
    log::error("rejected sim/truth step {}: robot {} is not in it", msg.step, robot_id_);
    return std::nullopt;
  }
  for (const int32_t id : dds::view(msg.done_tasks)) obs.done_tasks.insert(id);
  return obs;
}

std::optional<Observation> PoseReporter::poll(long long after_step) {
  std::optional<Observation> newest;
  truth_reader_.take_each([&](const tcf_msg_TruthSnapshot& msg) {
    if (msg.step <= after_step && !msg.finished) return;
    if (msg.hold) return;  // the sim waits for a re-plan; step k comes again, for real
    std::optional<Observation> obs = convert(msg);  // logs what it rejects
    if (!obs) return;
    // Lockstep: the sim starts at step 0 and after step k only k + 1 can come; anything
    // further ahead is not from the sim this agent follows, and taking it would make the
    // agent ignore the real next steps.
    if (msg.step > after_step + 1 && !msg.finished) {
      log::error("rejected sim/truth step {}: the next step is {}", msg.step, after_step + 1);
      return;
    }
    if (!newest || obs->step >= newest->step) newest = std::move(obs);
  });
  return newest;
}

void PoseReporter::publish_state(const Observation& observation, const StateReport& report) {
  tcf_msg_RobotState msg{};
  msg.robot_id = robot_id_;
  msg.plan_id = observation.plan_id;
  msg.step = observation.step;
  msg.pose.x = observation.self.position_m.x();
  msg.pose.y = observation.self.position_m.y();
  msg.pose.z = observation.self.position_m.z();
  msg.pose.yaw = observation.self.yaw_rad;
  msg.velocity.vx = observation.self.velocity_mps.x();
  msg.velocity.vy = observation.self.velocity_mps.y();
  msg.velocity.vz = observation.self.velocity_mps.z();
  msg.velocity.yaw_rate = observation.self.yaw_rate_radps;
  msg.usage_m = report.usage_m;
  msg.available = report.available;
  msg.current_task = report.current_task;
  msg.tasks_done = report.tasks_done;
  state_writer_.write(msg);
}

}  // namespace tcf::agent

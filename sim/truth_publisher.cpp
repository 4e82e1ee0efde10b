#include "sim/truth_publisher.hpp"

#include <cmath>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::sim {

const char* phase_name(tcf_msg_AgentPhase phase) {
  switch (phase) {
    case tcf_msg_PHASE_TRAVELLING:
      return "travelling";
    case tcf_msg_PHASE_WAITING:
      return "waiting";
    case tcf_msg_PHASE_ACTIVE:
      return "active";
    case tcf_msg_PHASE_IDLE:
      break;
  }
  return "idle";
}

TruthPublisher::TruthPublisher(const dds::Participant& participant)
    : topic_(participant, topics::kTruth), writer_(participant, topic_, dds::qos::lockstep()) {}

void TruthPublisher::publish(const World& world, int plan_id,
                             const std::vector<RobotReport>& reports,
                             const std::vector<int>& done_tasks,
                             const std::vector<bool>& camera_frames, bool finished,
                             const std::string& end_reason, bool hold) {
  const auto& bodies = world.bodies();
  std::vector<tcf_msg_RobotTruth> robots(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Body& b = bodies[i];
    tcf_msg_RobotTruth& r = robots[i];
    r.robot_id = b.id;
    r.type = const_cast<char*>(to_string(b.type));  // static string, only read
    r.pose.x = b.state.position_m.x();
    r.pose.y = b.state.position_m.y();
    r.pose.z = b.state.position_m.z();
    r.pose.yaw = b.state.yaw_rad;
    r.velocity.vx = b.state.velocity_mps.x();
    r.velocity.vy = b.state.velocity_mps.y();
    r.velocity.vz = b.state.velocity_mps.z();
    r.velocity.yaw_rate = b.state.yaw_rate_radps;
    r.radius_m = b.radius_m;
    r.body_radius_m = b.body_radius_m;
    r.lost = b.lost;
    r.task_id = reports[i].task_id;
    r.phase = reports[i].phase;
    r.usage_m = reports[i].usage_m;
    r.travelled_m = b.travelled_m;
    r.camera_frame = i < camera_frames.size() && camera_frames[i];
    r.poi_revision = reports[i].poi_revision;
  }
  std::vector<int32_t> done(done_tasks.begin(), done_tasks.end());
  const auto& separation = world.separation().record();
  tcf_msg_TruthSnapshot snapshot{};
  snapshot.step = world.step();
  snapshot.time_s = world.time_s();
  snapshot.dt_s = world.dt_s();
  snapshot.plan_id = plan_id;
  dds::borrow(snapshot.robots, robots);
  dds::borrow(snapshot.done_tasks, done);
  // A single robot has no pair: report a large finite number rather than infinity.
  snapshot.min_separation_m = std::isfinite(separation.distance_m) ? separation.distance_m : 1e9;
  snapshot.min_clearance_m = std::isfinite(separation.clearance_m) ? separation.clearance_m : 1e9;
  snapshot.finished = finished;
  snapshot.end_reason = dds::borrow(end_reason);
  snapshot.hold = hold;
  writer_.write(snapshot);
}

void TruthPublisher::wait_for_acks(double timeout_s) const {
  const dds_return_t rc =
      dds_wait_for_acks(writer_.get(), static_cast<dds_duration_t>(timeout_s * 1e9));
  // Not fatal (the readers may be gone already), but a reader may have missed the end.
  if (rc != DDS_RETCODE_OK) {
    log::warn("final sim/truth not acknowledged by every reader within {} s: {}", timeout_s,
              dds_strretcode(rc));
  }
}

}  // namespace tcf::sim

#include "robot_agent/agent/pose_reporter.hpp"

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"
#include "robot_agent/agent/local_truth_check.hpp"

namespace tcf::agent {
namespace {
Neighbour neighbour_of(const tcf_msg_RobotTruth& r) {
  return {r.robot_id,
          Eigen::Vector3d(r.pose.x, r.pose.y, r.pose.z),
          Eigen::Vector3d(r.velocity.vx, r.velocity.vy, r.velocity.vz),
          r.pose.yaw,
          r.radius_m,
          r.body_radius_m,
          r.lost,
          r.lost || r.phase == tcf_msg_PHASE_IDLE || r.phase == tcf_msg_PHASE_WAITING};
}

// Fills `obs` from a valid sample; the done and failed sets grow by the sample's changes.
void update(Observation& obs, const tcf_msg_LocalTruth& msg) {
  obs.step = msg.step;
  obs.time_s = msg.time_s;
  obs.dt_s = msg.dt_s;
  obs.plan_id = msg.plan_id;
  obs.finished = msg.finished;
  obs.end_reason = dds::text(msg.end_reason);
  const tcf_msg_RobotTruth& r = msg.self;
  obs.self.position_m = Eigen::Vector3d(r.pose.x, r.pose.y, r.pose.z);
  obs.self.yaw_rad = r.pose.yaw;
  obs.self.velocity_mps = Eigen::Vector3d(r.velocity.vx, r.velocity.vy, r.velocity.vz);
  obs.self.yaw_rate_radps = r.velocity.yaw_rate;
  obs.self_lost = r.lost;
  obs.camera_frame = r.camera_frame;
  obs.neighbours.clear();
  for (const tcf_msg_RobotTruth& n : dds::view(msg.neighbours)) {
    obs.neighbours.push_back(neighbour_of(n));
  }
  const auto done = dds::view(msg.newly_done_tasks);
  const auto failed = dds::view(msg.newly_failed_tasks);
  obs.newly_done.assign(done.begin(), done.end());
  obs.newly_failed.assign(failed.begin(), failed.end());
  obs.done_tasks.insert(obs.newly_done.begin(), obs.newly_done.end());
  obs.failed_tasks.insert(obs.newly_failed.begin(), obs.newly_failed.end());
}
}  // namespace

PoseReporter::PoseReporter(const dds::Participant& participant, int robot_id)
    : robot_id_(robot_id),
      truth_topic_(participant, topics::truth(robot_id)),
      truth_reader_(participant, truth_topic_, dds::qos::lockstep()),
      state_topic_(participant, topics::kState),
      state_writer_(participant, state_topic_, dds::qos::state()) {}

const Observation* PoseReporter::poll(long long after_step) {
  bool taken = false;
  truth_reader_.take_each([&](const tcf_msg_LocalTruth& msg) {
    taken = accept(msg, after_step, truth_reader_.topic_name()) || taken;
  });
  return taken ? &observation_ : nullptr;
}

const Observation* PoseReporter::offer(const tcf_msg_LocalTruth& msg, long long after_step,
                                       const std::string& topic) {
  return accept(msg, after_step, topic) ? &observation_ : nullptr;
}

bool PoseReporter::accept(const tcf_msg_LocalTruth& msg, long long after_step,
                          const std::string& topic) {
  if (msg.step <= after_step && !msg.finished) return false;
  if (auto reason = check_local_truth(msg, robot_id_)) {
    log::error("rejected {} step {}: {}", topic, msg.step, *reason);
    return false;
  }
  // Lockstep: the sim starts at step 0 and after step k only k + 1 can come; anything
  // further ahead is not from the sim this agent follows, and taking it would make the
  // agent ignore the real next steps (and miss their done tasks).
  // A snapshot saying this robot is lost is taken whatever its step (an agent restarted
  // while its robot was declared lost resumes at an older step).
  if (msg.step > after_step + 1 && !msg.finished && !msg.self.lost) {
    log::error("rejected {} step {}: the next step is {}", topic, msg.step, after_step + 1);
    return false;
  }
  update(observation_, msg);
  return true;
}

const Observation& PoseReporter::restore(const Observation& journaled) {
  std::set<int> done = std::move(observation_.done_tasks);
  std::set<int> failed = std::move(observation_.failed_tasks);
  observation_ = journaled;
  done.insert(journaled.newly_done.begin(), journaled.newly_done.end());
  failed.insert(journaled.newly_failed.begin(), journaled.newly_failed.end());
  observation_.done_tasks = std::move(done);
  observation_.failed_tasks = std::move(failed);
  return observation_;
}

void PoseReporter::publish_state(const Observation& observation, const StateReport& report) {
  const bool changed = !state_written_ || observation.plan_id != last_plan_id_ ||
                       report.available != last_state_.available ||
                       report.current_task != last_state_.current_task ||
                       report.tasks_done != last_state_.tasks_done ||
                       report.no_progress_events != last_state_.no_progress_events;
  if (!changed) return;
  state_written_ = true;
  last_plan_id_ = observation.plan_id;
  last_state_ = report;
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
  msg.no_progress_events = report.no_progress_events;
  state_writer_.write(msg);
}

}  // namespace tcf::agent

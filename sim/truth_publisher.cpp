#include "sim/truth_publisher.hpp"

#include <algorithm>
#include <chrono>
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

TruthPublisher::TruthPublisher(const dds::Participant& participant, const World& world)
    : topic_(participant, topics::kTruth), writer_(participant, topic_, dds::qos::lockstep()) {
  local_topics_.reserve(world.bodies().size());
  local_writers_.reserve(world.bodies().size());
  for (const Body& body : world.bodies()) {
    local_topics_.emplace_back(participant, topics::truth(body.id));
    local_writers_.emplace_back(participant, local_topics_.back(), dds::qos::lockstep());
  }
  batch_slot_.resize(world.bodies().size());
  const auto& bodies = world.bodies();
  ids_ascending_ = std::is_sorted(bodies.begin(), bodies.end(),
                                  [](const Body& a, const Body& b) { return a.id < b.id; });
  host_neighbours_.resize(world.bodies().size());
}

void TruthPublisher::add_host(const dds::Participant& participant, const AgentHost& host) {
  dds::Topic<tcf_msg_HostTruth> topic(participant, topics::host_truth(host.host_id));
  dds::Writer<tcf_msg_HostTruth> writer(participant, topic, dds::qos::lockstep());
  const int slot = static_cast<int>(hosts_.size());
  hosts_.push_back(std::make_unique<HostWriter>(
      HostWriter{host.host_id, std::move(topic), std::move(writer), {}}));
  // Entries in the order of the host's robot ids (ascending), whatever the scenario's order.
  hosts_.back()->batch.resize(host.indices.size());
  for (std::size_t k = 0; k < host.indices.size(); ++k) {
    batch_slot_[static_cast<std::size_t>(host.indices[k])] = {slot, static_cast<int>(k)};
  }
}

void TruthPublisher::publish(const World& world, const SnapshotContent& content) {
  const std::span<const RobotReport> reports = content.reports;
  const std::vector<bool> no_frames;
  const std::vector<bool>& camera_frames =
      content.camera_frames != nullptr ? *content.camera_frames : no_frames;
  const auto& bodies = world.bodies();
  robots_.resize(bodies.size());
  lost_.clear();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Body& b = bodies[i];
    if (b.lost) lost_.push_back(b.id);
    tcf_msg_RobotTruth& r = robots_[i];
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
  plan_id_ = content.plan_id;
  done_.assign(content.done_tasks.begin(), content.done_tasks.end());
  const auto& separation = world.separation().record();
  tcf_msg_TruthSnapshot snapshot{};
  snapshot.step = world.step();
  snapshot.time_s = world.time_s();
  snapshot.dt_s = world.dt_s();
  snapshot.plan_id = content.plan_id;
  dds::borrow(snapshot.robots, robots_);
  dds::borrow(snapshot.done_tasks, done_);
  // A single robot has no pair: report a large finite number rather than infinity.
  snapshot.min_separation_m = std::isfinite(separation.distance_m) ? separation.distance_m : 1e9;
  snapshot.min_clearance_m = std::isfinite(separation.clearance_m) ? separation.clearance_m : 1e9;
  const double obstacle_m = world.obstacle_clearance().record().clearance_m;
  snapshot.min_obstacle_clearance_m = std::isfinite(obstacle_m) ? obstacle_m : 1e9;
  snapshot.finished = content.kind == SnapshotKind::kFinal;
  snapshot.end_reason = dds::borrow(content.end_reason);
  snapshot.hold = content.kind == SnapshotKind::kHold;
  std::sort(lost_.begin(), lost_.end());
  dds::borrow(snapshot.lost_robots, lost_);
  writer_.write(snapshot);
}

void TruthPublisher::publish_local(const World& world, const LocalContent& content) {
  const auto& bodies = world.bodies();
  planar_.resize(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) planar_[i] = bodies[i].state.position_m.head<2>();
  grid_.build(planar_, motion::kNeighbourhoodRadiusM);
  newly_done_.assign(content.newly_done.begin(), content.newly_done.end());
  newly_failed_.assign(content.newly_failed.begin(), content.newly_failed.end());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    grid_.query(i, near_);
    // Neighbours go by id (check_local_truth requires it), the grid gives scenario indices.
    if (!ids_ascending_) {
      std::sort(near_.begin(), near_.end(), [&](int a, int b) {
        return bodies[static_cast<std::size_t>(a)].id < bodies[static_cast<std::size_t>(b)].id;
      });
    }
    const BatchSlot& slot = batch_slot_[i];
    std::vector<tcf_msg_RobotTruth>& neighbours = slot.host < 0 ? neighbours_ : host_neighbours_[i];
    neighbours.clear();
    for (const int j : near_) neighbours.push_back(robots_[static_cast<std::size_t>(j)]);
    tcf_msg_LocalTruth msg{};
    msg.robot_id = bodies[i].id;
    msg.step = world.step();
    msg.time_s = world.time_s();
    msg.dt_s = world.dt_s();
    msg.plan_id = plan_id_;
    msg.self = robots_[i];
    dds::borrow(msg.neighbours, neighbours);
    dds::borrow(msg.newly_done_tasks, newly_done_);
    dds::borrow(msg.newly_failed_tasks, newly_failed_);
    msg.finished = content.kind == SnapshotKind::kFinal;
    msg.end_reason = dds::borrow(content.end_reason);
    if (slot.host < 0) {
      local_writers_[i].write(msg);
    } else {
      hosts_[static_cast<std::size_t>(slot.host)]->batch[static_cast<std::size_t>(slot.entry)] =
          msg;
    }
  }
  for (auto& host : hosts_) {
    tcf_msg_HostTruth batch{};
    batch.host_id = host->host_id;
    dds::borrow(batch.robots, host->batch);
    host->writer.write(batch);
  }
}

void TruthPublisher::wait_for_acks(double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto wait = [&](dds_entity_t writer, const std::string& topic) {
    const double left = std::max(
        0.0, std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count());
    const dds_return_t rc = dds_wait_for_acks(writer, static_cast<dds_duration_t>(left * 1e9));
    // Not fatal (the readers may be gone already), but a reader may have missed the end.
    if (rc != DDS_RETCODE_OK) {
      log::warn("final {} not acknowledged by every reader within {} s: {}", topic, timeout_s,
                dds_strretcode(rc));
    }
  };
  wait(writer_.get(), topic_.name());
  for (std::size_t i = 0; i < local_writers_.size(); ++i) {
    wait(local_writers_[i].get(), local_topics_[i].name());
  }
  for (const auto& host : hosts_) wait(host->writer.get(), host->topic.name());
}

}  // namespace tcf::sim

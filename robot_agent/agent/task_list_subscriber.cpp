#include "robot_agent/agent/task_list_subscriber.hpp"

#include <chrono>
#include <cmath>
#include <set>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/topic_names.hpp"
#include "common/dds/waitset.hpp"

namespace tcf::agent {
namespace {
std::optional<double> flagged(bool has, double value) {
  return has ? std::optional<double>(value) : std::nullopt;
}
}  // namespace

TaskListSubscriber::TaskListSubscriber(const dds::Participant& participant, int robot_id)
    : robot_id_(robot_id),
      topic_(participant, topics::task_sequence(robot_id)),
      reader_(participant, topic_, dds::qos::latched()),
      waitset_(participant) {
  waitset_.attach(reader_.data_available());
}

std::optional<TaskSequence> TaskListSubscriber::convert(const tcf_msg_TaskSequence& msg) const {
  const auto reject = [&](const std::string& reason) {
    log::error("rejected {} plan {}: {}", topic_.name(), msg.plan_id, reason);
    return std::nullopt;
  };
  if (msg.robot_id != robot_id_) return reject(fmt::format("addressed to robot {}", msg.robot_id));
  if (msg.plan_id <= 0) return reject("plan id must be > 0");
  if (!std::isfinite(msg.planned_usage_m)) return reject("non-finite planned usage");
  TaskSequence sequence;
  sequence.plan_id = msg.plan_id;
  sequence.planned_usage_m = msg.planned_usage_m;
  sequence.return_to_start = msg.return_to_start;
  std::set<int> ids;
  for (const tcf_msg_TaskSpec& spec : dds::view(msg.tasks)) {
    const auto type = task_type_from_string(dds::text(spec.type));
    if (!type)
      return reject(fmt::format("task {}: unknown type '{}'", spec.id, dds::text(spec.type)));
    if (!ids.insert(spec.id).second) return reject(fmt::format("task {} appears twice", spec.id));
    const tcf_msg_TaskGeometry& g = spec.geometry;
    for (const double v : {spec.x, spec.y, spec.z, spec.cost_m, g.height_m, g.width_m, g.side_m,
                           g.heading_rad, g.swath_m}) {
      if (!std::isfinite(v)) return reject(fmt::format("task {}: non-finite number", spec.id));
    }
    Task task;
    task.id = spec.id;
    task.type = *type;
    task.location = Eigen::Vector3d(spec.x, spec.y, spec.z);
    task.cost = spec.cost_m;
    for (const int32_t p : dds::view(spec.prerequisites)) task.prerequisites.push_back(p);
    task.geometry.height_m = flagged(g.has_height, g.height_m);
    task.geometry.width_m = flagged(g.has_width, g.width_m);
    task.geometry.side_m = flagged(g.has_side, g.side_m);
    task.geometry.heading_rad = flagged(g.has_heading, g.heading_rad);
    task.geometry.swath_m = flagged(g.has_swath, g.swath_m);
    if (spec.wait_before_travel) sequence.wait_before_travel.insert(task.id);
    sequence.tasks.push_back(std::move(task));
  }
  return sequence;
}

void TaskListSubscriber::poll() {
  reader_.take_each([&](const tcf_msg_TaskSequence& msg) {
    std::optional<TaskSequence> sequence = convert(msg);
    if (!sequence) return;
    if (sequence_ && sequence_->plan_id == sequence->plan_id) return;  // repeat of the same plan
    log::info("received plan {}: {} tasks", sequence->plan_id, sequence->tasks.size());
    received_[sequence->plan_id] = std::move(*sequence);
  });
}

bool TaskListSubscriber::wait_for_plan(int plan_id, double timeout_s) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    poll();
    if (sequence_ && sequence_->plan_id == plan_id) return true;
    if (auto it = received_.find(plan_id); it != received_.end()) {
      sequence_ = std::move(it->second);
      cursor_ = 0;
      received_.erase(it);
      return true;
    }
    // After a stop signal the waitset returns at once: leave instead of spinning.
    if (Clock::now() >= deadline || dds::stop_requested()) return false;
    waitset_.wait(deadline - Clock::now());
  }
}

std::optional<Task> TaskListSubscriber::next_task() {
  if (!sequence_ || cursor_ >= sequence_->tasks.size()) return std::nullopt;
  return sequence_->tasks[cursor_++];
}

int TaskListSubscriber::remaining() const {
  if (!sequence_) return 0;
  return static_cast<int>(sequence_->tasks.size() - cursor_);
}

}  // namespace tcf::agent

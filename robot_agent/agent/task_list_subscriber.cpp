#include "robot_agent/agent/task_list_subscriber.hpp"

#include <chrono>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/topic_names.hpp"
#include "common/dds/waitset.hpp"

namespace tcf::agent {

TaskListSubscriber::TaskListSubscriber(const dds::Participant& participant, int robot_id)
    : robot_id_(robot_id),
      topic_(participant, topics::task_sequence(robot_id)),
      reader_(participant, topic_, dds::qos::latched()),
      waitset_(participant) {
  waitset_.attach(reader_.data_available());
}

std::optional<TaskSequence> TaskListSubscriber::convert(const tcf_msg_TaskSequence& msg) const {
  Checked<TaskSequence> checked = check_sequence(msg, robot_id_);
  if (const std::string* reason = rejection(checked)) {
    log::error("rejected {} plan {}: {}", topic_.name(), msg.plan_id, *reason);
    return std::nullopt;
  }
  return std::move(std::get<TaskSequence>(checked));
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

void TaskListSubscriber::adopt(const TaskSequence& sequence) {
  sequence_ = sequence;
  cursor_ = 0;
  received_.erase(sequence.plan_id);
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

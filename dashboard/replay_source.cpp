#include "dashboard/replay_source.hpp"

#include <algorithm>

#include "common/core/clock.hpp"

namespace tcf::dash {

ReplaySource::ReplaySource(const std::string& path, double speed)
    : messages_(read_recording(path)), speed_(std::max(0.0, speed)), start_(Clock::now()) {}

double ReplaySource::due_s(std::size_t i) const {
  if (speed_ <= 0.0 || messages_.empty()) return 0.0;
  return (messages_[i].time_s - messages_.front().time_s) / speed_;
}

int ReplaySource::deliver_due(const std::function<void(const Message&)>& sink) {
  const double now_s = seconds_since(start_);
  int n = 0;
  while (next_ < messages_.size() && due_s(next_) <= now_s) {
    sink(messages_[next_].message);
    ++next_;
    ++n;
  }
  return n;
}

std::chrono::duration<double> ReplaySource::until_next() const {
  if (done()) return std::chrono::duration<double>(0.0);
  const double now_s = seconds_since(start_);
  return std::chrono::duration<double>(std::max(0.0, due_s(next_) - now_s));
}

}  // namespace tcf::dash

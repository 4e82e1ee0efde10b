#pragma once
// Plays an MCAP recording (--replay FILE.mcap) into the dashboard without DDS, at the sim's
// pace (the messages' log times, step x dt) times a speed factor (0: as fast as possible).
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "dashboard/dds/recording_reader.hpp"

namespace tcf::dash {

class ReplaySource {
 public:
  using Clock = std::chrono::steady_clock;

  /// Reads the whole recording (tcf::InputError naming the file, offset or channel and the
  /// reason if it is bad: not MCAP, truncated, a CRC mismatch, a sample that does not decode).
  /// speed: 1 replays in real time, 2 twice as fast, 0 without waiting; >= 0.
  ReplaySource(const std::string& path, double speed);

  /// Delivers every message that is due by now; returns how many.
  int deliver_due(const std::function<void(const Message&)>& sink);
  /// Time to sleep before the next message is due (zero if one is due, or when done).
  std::chrono::duration<double> until_next() const;

  bool done() const { return next_ >= messages_.size(); }
  std::size_t delivered() const { return next_; }
  std::size_t total() const { return messages_.size(); }

 private:
  double due_s(std::size_t i) const;

  std::vector<RecordedMessage> messages_;
  double speed_;
  Clock::time_point start_;
  std::size_t next_ = 0;
};

}  // namespace tcf::dash

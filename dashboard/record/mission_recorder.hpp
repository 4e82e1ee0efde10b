#pragma once
// `dashboard --record FILE.mcap`: the mission as an MCAP file Foxglove opens, with the
// channels of FoxgloveViews (foxglove_views.hpp: raw DDS samples as cdr / ros2idl, /tf,
// /scene, /log as json, UAV camera frames).
// Reproducible: log and publish times are the sim's clock, step x dt, in ns. Samples are
// held back `lag_steps` behind the newest truth and written sorted by (step, topic, bytes),
// so arrival order between topics does not change the file; channels and schemas get their
// ids in that order too.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "common/record/mcap_writer.hpp"
#include "dashboard/record/foxglove_views.hpp"

namespace tcf::dash {

struct RecordOptions {
  record::Compression compression = record::Compression::kZstd;
  /// Samples are written once the newest truth is this many steps past them.
  long long lag_steps = 200;
};

class MissionRecorder {
 public:
  /// Records every message of `views` from now on (the recorder must not outlive it).
  /// Throws tcf::InputError naming `path` if it cannot be created.
  MissionRecorder(const std::string& path, FoxgloveViews& views, RecordOptions options = {});
  ~MissionRecorder();
  MissionRecorder(const MissionRecorder&) = delete;
  MissionRecorder& operator=(const MissionRecorder&) = delete;

  /// Writes what is held back and closes the file. Idempotent.
  void close();

  /// Messages written so far.
  std::uint64_t messages() const { return writer_.message_count(); }
  /// Samples that arrived after later steps were written (stamped with the last written).
  long long late() const { return late_; }

 private:
  struct Pending {
    long long step;
    std::string topic;
    std::string data;
    bool operator<(const Pending& o) const {
      return std::tie(step, topic, data) < std::tie(o.step, o.topic, o.data);
    }
  };

  void add(const ChannelSpec& spec, long long step, const std::string& data);
  void flush(long long before_step);
  std::uint16_t channel(const std::string& topic);

  record::McapWriter writer_;
  RecordOptions options_;
  const FoxgloveViews& views_;
  std::map<std::string, ChannelSpec> specs_;  // by topic
  std::map<std::string, std::uint16_t> schemas_;
  std::map<std::string, std::uint16_t> channels_;
  std::multiset<Pending> pending_;
  long long written_step_ = 0;
  long long late_ = 0;
  bool closed_ = false;
};

}  // namespace tcf::dash

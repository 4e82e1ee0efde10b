#pragma once
// `dashboard --record FILE.mcap`: the mission as an MCAP file Foxglove opens, with the
// channels of FoxgloveViews (foxglove_views.hpp: raw DDS samples as cdr / ros2idl, /tf,
// /scene, /log as json, UAV camera frames as JPEG).
// Identical missions give identical files: every sample is stamped with the sim step it
// carries, held until the newest truth is `lag_steps` past that step, and then the step is
// written whole, its samples applied in a fixed order (their topics' order in a live poll,
// then topic and bytes) to the recorder's own state, from which its own views derive /tf,
// /scene and /log; what the step produced is written sorted by (topic, bytes) at step x dt.
// So arrival order and timing reach neither the raw channels nor the derived ones, and a
// replay (dashboard --replay) rebuilds the same state in the same order.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/record/mcap_writer.hpp"
#include "dashboard/record/foxglove_views.hpp"
#include "dashboard/record/frame_encoder.hpp"

namespace tcf::dash {

struct RecordOptions {
  record::Compression compression = record::Compression::kZstd;
  /// A step is written once the newest truth is this many steps past it.
  long long lag_steps = 200;
  double camera_hz = 2.0;  ///< camera frames kept per UAV and second of sim time; 0: none
  int jpeg_quality = 50;
};

class MissionRecorder {
 public:
  /// `initial`: the state before any sample (robot types, scenario), which the recorder's
  /// views start from. Throws tcf::InputError naming `path` if it cannot be created.
  MissionRecorder(const std::string& path, DashboardState initial, RecordOptions options = {});
  ~MissionRecorder();
  MissionRecorder(const MissionRecorder&) = delete;
  MissionRecorder& operator=(const MissionRecorder&) = delete;

  /// A raw DDS sample of `topic`, IDL type `type` ("tcf::msg::RobotState"), CDR with its
  /// encapsulation header, of sim step `step`, and the message it converts to.
  void sample(const std::string& topic, const std::string& type, std::string cdr, long long step,
              Message message);
  /// A UAV camera frame (mono8, row-major) of sim step `step`: kept at most `camera_hz`
  /// per second of sim time (by step, so the same frames in every run), as JPEG encoded on
  /// a worker thread (frame_encoder.hpp).
  /// The pixels are held, not copied, until encoded.
  void camera(int robot_id, long long step, int width, int height,
              std::shared_ptr<const std::uint8_t> pixels);

  /// Writes what is held back and closes the file. Idempotent.
  void close();

  /// Messages written so far.
  std::uint64_t messages() const { return writer_.message_count(); }
  /// Samples that arrived after their step was written (written with the next step).
  long long late() const { return late_; }

 private:
  struct Sample {
    int rank;
    std::string topic, type, cdr;
    Message message;
  };
  struct Built {
    /// The views' own (their map keeps it) or camera_specs_': not copied per message (a
    /// ros2idl schema is kilobytes, and 1000 robots write 1000 transforms a step).
    const ChannelSpec* spec;
    std::string data;
  };

  long long unwritten(long long step);
  void flush(long long before_step);
  void write_step(long long step);
  std::uint16_t channel(const ChannelSpec& spec);

  record::McapWriter writer_;
  RecordOptions options_;
  DashboardState state_;
  FoxgloveViews views_;
  std::vector<Built> out_;                            // what the step being written produced
  std::map<long long, std::vector<Sample>> samples_;  // by step
  FrameEncoder encoder_;
  std::map<long long, std::vector<Built>> frames_;  // encoded camera frames by step
  std::map<int, ChannelSpec> camera_specs_;         // robot -> its camera channel
  std::map<std::string, std::uint16_t> schemas_;
  std::map<std::string, std::uint16_t> channels_;
  std::map<int, long long> camera_step_;  // robot -> step of the last frame kept
  double dt_s_ = 0.0;                     // from the first truth
  long long newest_truth_ = -1;
  long long written_ = -1;  // steps up to this one are in the file
  long long late_ = 0;
  bool closed_ = false;
};

}  // namespace tcf::dash

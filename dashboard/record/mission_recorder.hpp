#pragma once
// `dashboard --record FILE.mcap`: the mission as an MCAP file Foxglove opens. Two families:
//   - every DDS sample the dashboard reads, on its topic (fleet/state, sim/truth, ...,
//     r<i>/task_sequence), `cdr` with the IDL type as a `ros2idl` schema;
//   - Foxglove views as `json` with `jsonschema` schemas: /tf (foxglove.FrameTransform
//     world -> r<id>, one per robot per step), /scene (foxglove.SceneUpdate of the
//     entities that changed, all of them every 100 steps), /log (foxglove.Log, the state's notes:
//     re-plans, requests, losses, task changes), r<id>/camera/compressed (UAV frames as JPEG,
//     sensor_msgs/msg/ CompressedImage in cdr, at most `camera_hz` per second of sim time).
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
#include "common/record/ros2idl.hpp"
#include "dashboard/record/scene_view.hpp"
#include "dashboard/state/dashboard_state.hpp"

namespace tcf::dash {

struct RecordOptions {
  record::Compression compression = record::Compression::kZstd;
  /// Samples are written once the newest truth is this many steps past them.
  long long lag_steps = 200;
  /// Camera frames kept per UAV and second of sim time; 0: none.
  double camera_hz = 2.0;
  int jpeg_quality = 50;  // 16T-3R: about 30 KB a frame at 640 x 480
};

class MissionRecorder {
 public:
  /// Throws tcf::InputError naming `path` if it cannot be created.
  MissionRecorder(const std::string& path, RecordOptions options = {});
  ~MissionRecorder();

  /// A raw DDS sample of `topic`, IDL type `type` ("tcf::msg::RobotState"), serialised CDR
  /// with its 4-byte encapsulation header, stamped with sim step `step` (>= 0).
  void raw(const std::string& topic, const std::string& type, std::string cdr, long long step);
  /// After `state` applied `message` and returned `notes`: the Foxglove views.
  void view(const DashboardState& state, const Message& message,
            const std::vector<std::string>& notes);
  /// A UAV camera frame (mono8, row-major) of sim step `step`.
  void camera(int robot_id, long long step, int width, int height, const std::uint8_t* pixels);
  /// Writes what is held back and closes the file. Idempotent.
  void close();

  /// Messages written so far.
  std::uint64_t messages() const { return writer_.message_count(); }
  /// Samples that arrived after later steps were written (stamped with the last written).
  long long late() const { return late_; }

 private:
  struct Spec {
    std::string schema_name, schema_encoding, schema_data, message_encoding;
  };
  struct Pending {
    long long step;
    std::string topic;
    std::string data;
    bool operator<(const Pending& o) const {
      return std::tie(step, topic, data) < std::tie(o.step, o.topic, o.data);
    }
  };

  void add(long long step, const std::string& topic, std::string data);
  void json_spec(const std::string& topic, const std::string& schema_name,
                 const std::string& schema);
  void flush(long long before_step);
  std::uint16_t channel(const std::string& topic);
  std::uint64_t ns(long long step) const;

  record::McapWriter writer_;
  RecordOptions options_;
  std::vector<record::IdlDeclaration> idl_;
  std::map<std::string, Spec> specs_;  // by topic
  std::map<std::string, std::uint16_t> schemas_;
  std::map<std::string, std::uint16_t> channels_;
  std::multiset<Pending> pending_;
  double dt_s_ = 0.0;
  long long newest_step_ = 0;
  long long tf_step_ = -1;                // step of the newest transforms
  std::map<int, long long> camera_step_;  // robot -> step of the last frame kept
  long long written_step_ = 0;
  long long late_ = 0;
  SceneTracker scene_;
};

}  // namespace tcf::dash

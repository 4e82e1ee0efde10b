#pragma once
// The one source of the dashboard's Foxglove channels, shared by the MCAP recording
// (mission_recorder.hpp) and the live Foxglove WebSocket server (dashboard/foxglove/):
//   - every DDS sample the dashboard reads, on its topic (fleet/state, sim/truth, ...,
//     r<i>/task_sequence), `cdr` with the IDL type as a `ros2idl` schema;
//   - Foxglove views as `json` with `jsonschema` schemas: /tf (foxglove.FrameTransform
//     world -> r<id>, one per robot per step), /scene (foxglove.SceneUpdate of the
//     entities that changed, all of them every 100 steps), /log (foxglove.Log, the state's notes:
//     re-plans, requests, losses, task changes), r<id>/camera/compressed (UAV frames as JPEG,
//     sensor_msgs/msg/CompressedImage in cdr, at most `camera_hz` per second of sim time).
// Each message goes to every sink in arrival order, with its channel's spec and sim step;
// times are the sim's clock, step x dt, in ns.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/record/ros2idl.hpp"
#include "dashboard/record/channel_spec.hpp"
#include "dashboard/record/scene_view.hpp"
#include "dashboard/state/dashboard_state.hpp"

namespace tcf::dash {

struct ViewsOptions {
  /// Camera frames kept per UAV and second of sim time; 0: none.
  double camera_hz = 2.0;
  int jpeg_quality = 50;  // 16T-3R: about 2-3 KB a 320 x 240 preview
};

class FoxgloveViews {
 public:
  /// (channel, sim step, message bytes).
  using Sink = std::function<void(const ChannelSpec&, long long, const std::string&)>;

  explicit FoxgloveViews(ViewsOptions options = {});

  void add_sink(Sink sink) { sinks_.push_back(std::move(sink)); }

  /// A raw DDS sample of `topic`, IDL type `type` ("tcf::msg::RobotState"), serialised CDR
  /// with its 4-byte encapsulation header, stamped with sim step `step` (>= 0).
  void raw(const std::string& topic, const std::string& type, const std::string& cdr,
           long long step);
  /// After `state` applied `message` and returned `notes`: the Foxglove views.
  void view(const DashboardState& state, const Message& message,
            const std::vector<std::string>& notes);
  /// A UAV camera frame (mono8, row-major) of sim step `step`.
  void camera(int robot_id, long long step, int width, int height, const std::uint8_t* pixels);

  /// Sim time of `step` in ns (0 before the first truth gave dt).
  std::uint64_t ns(long long step) const;
  double dt_s() const { return dt_s_; }
  /// Newest sim/truth step seen.
  long long newest_step() const { return newest_step_; }

 private:
  const ChannelSpec& spec(const std::string& topic) const { return specs_.at(topic); }
  void json_spec(const std::string& topic, const std::string& schema_name,
                 const std::string& schema);
  void emit(const ChannelSpec& spec, long long step, const std::string& data);

  ViewsOptions options_;
  std::vector<record::IdlDeclaration> idl_;
  std::map<std::string, ChannelSpec> specs_;  // by topic
  std::vector<Sink> sinks_;
  double dt_s_ = 0.0;
  long long newest_step_ = 0;
  long long tf_step_ = -1;                // step of the newest transforms
  std::map<int, long long> camera_step_;  // robot -> step of the last frame kept
  SceneTracker scene_;
};

}  // namespace tcf::dash

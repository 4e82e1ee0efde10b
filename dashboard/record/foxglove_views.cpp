#include "dashboard/record/foxglove_views.hpp"

#include <algorithm>
#include <cmath>

#include "dashboard/record/camera_image.hpp"
#include "dashboard/record/foxglove_json.hpp"
#include "dashboard/record/idl_texts.hpp"

namespace tcf::dash {
namespace {

constexpr const char* kTf = "/tf";
constexpr const char* kScene = "/scene";
constexpr const char* kLog = "/log";

std::vector<record::IdlDeclaration> load_idl() {
  std::vector<std::string_view> texts;
  for (const auto& [name, text] : idl_texts()) texts.push_back(text);
  return record::idl_declarations(texts);
}

fox::LogLevel level_of(const std::string& note) {
  return note.find("lost") != std::string::npos || note.find("failed") != std::string::npos
             ? fox::LogLevel::kWarning
             : fox::LogLevel::kInfo;
}

}  // namespace

FoxgloveViews::FoxgloveViews(ViewsOptions options) : options_(options), idl_(load_idl()) {
  json_spec(kTf, "foxglove.FrameTransform", fox::frame_transform_schema());
  json_spec(kScene, "foxglove.SceneUpdate", fox::scene_update_schema());
  json_spec(kLog, "foxglove.Log", fox::log_schema());
}

void FoxgloveViews::json_spec(const std::string& topic, const std::string& schema_name,
                              const std::string& schema) {
  specs_[topic] = {topic, schema_name, "jsonschema", schema, "json"};
}

std::uint64_t FoxgloveViews::ns(long long step) const {
  return static_cast<std::uint64_t>(std::llround(static_cast<double>(step) * dt_s_ * 1e9));
}

void FoxgloveViews::emit(const ChannelSpec& spec, long long step, const std::string& data) {
  for (const Sink& sink : sinks_) sink(spec, std::max(step, 0LL), data);
}

void FoxgloveViews::raw(const std::string& topic, const std::string& type, const std::string& cdr,
                        long long step) {
  if (specs_.count(topic) == 0) {
    std::string name = type;
    for (std::size_t p; (p = name.find("::")) != std::string::npos;) name.replace(p, 2, "/");
    specs_[topic] = {topic, name, "ros2idl", record::ros2idl_schema(name, idl_), "cdr"};
  }
  emit(spec(topic), step, cdr);
}

void FoxgloveViews::view(const DashboardState& state, const Message& message,
                         const std::vector<std::string>& notes) {
  const long long step = std::max(state.mission().step, 0LL);
  if (const auto* truth = std::get_if<TruthMsg>(&message)) {
    if (dt_s_ == 0.0) dt_s_ = truth->dt_s;
    // One transform per robot and step: the sim's closing snapshot repeats the last step.
    const bool new_step = truth->step > tf_step_;
    tf_step_ = std::max(tf_step_, truth->step);
    newest_step_ = std::max(newest_step_, truth->step);
    for (const RobotTruthMsg& r : truth->robots) {
      if (!new_step) break;
      emit(spec(kTf), truth->step,
           fox::frame_transform_text(ns(truth->step), "world", "r" + std::to_string(r.robot_id),
                                     r.pose.x, r.pose.y, r.pose.z, r.pose.yaw_rad));
    }
    // The entities of the scene that changed, if any.
    if (auto scene = scene_.update(state, truth->step, ns(truth->step))) {
      emit(spec(kScene), truth->step, *scene);
    }
  }
  for (const std::string& note : notes) {
    emit(spec(kLog), step, fox::log(ns(step), level_of(note), note, "dashboard").dump());
  }
}

void FoxgloveViews::camera(int robot_id, long long step, int width, int height,
                           const std::uint8_t* pixels) {
  if (options_.camera_hz <= 0.0 || dt_s_ <= 0.0) return;
  const long long period_steps = std::max(1LL, std::llround(1.0 / (options_.camera_hz * dt_s_)));
  const auto last = camera_step_.find(robot_id);
  if (last != camera_step_.end() && step < last->second + period_steps) return;
  camera_step_[robot_id] = step;
  const std::string topic = "r" + std::to_string(robot_id) + "/camera/compressed";
  if (specs_.count(topic) == 0) {
    specs_[topic] = {topic, "sensor_msgs/msg/CompressedImage", "ros2idl", compressed_image_schema(),
                     "cdr"};
  }
  const std::string jpeg = encode_jpeg_gray(pixels, width, height, options_.jpeg_quality);
  emit(spec(topic), step,
       compressed_image_cdr(ns(step), "r" + std::to_string(robot_id), "jpeg", jpeg));
}

}  // namespace tcf::dash

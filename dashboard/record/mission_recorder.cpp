#include "dashboard/record/mission_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/core/error.hpp"
#include "dashboard/record/camera_image.hpp"
#include "dashboard/record/foxglove_json.hpp"
#include "dashboard/record/idl_texts.hpp"
#include "dashboard/record/scene_view.hpp"

namespace tcf::dash {
namespace {

constexpr const char* kTf = "/tf";
constexpr const char* kScene = "/scene";
constexpr const char* kLog = "/log";

record::McapWriter open_writer(const std::string& path, const RecordOptions& options) {
  try {
    return record::McapWriter(path, {options.compression, 1u << 20, 3, "", "tcf_record"});
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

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

MissionRecorder::MissionRecorder(const std::string& path, RecordOptions options)
    : writer_(open_writer(path, options)), options_(options), idl_(load_idl()) {
  json_spec(kTf, "foxglove.FrameTransform", fox::frame_transform_schema());
  json_spec(kScene, "foxglove.SceneUpdate", fox::scene_update_schema());
  json_spec(kLog, "foxglove.Log", fox::log_schema());
}

MissionRecorder::~MissionRecorder() {
  try {
    close();
  } catch (...) {
  }
}

void MissionRecorder::json_spec(const std::string& topic, const std::string& schema_name,
                                const std::string& schema) {
  specs_[topic] = {schema_name, "jsonschema", schema, "json"};
}

std::uint64_t MissionRecorder::ns(long long step) const {
  return static_cast<std::uint64_t>(std::llround(static_cast<double>(step) * dt_s_ * 1e9));
}

void MissionRecorder::raw(const std::string& topic, const std::string& type, std::string cdr,
                          long long step) {
  if (specs_.count(topic) == 0) {
    std::string name = type;
    for (std::size_t p; (p = name.find("::")) != std::string::npos;) name.replace(p, 2, "/");
    specs_[topic] = {name, "ros2idl", record::ros2idl_schema(name, idl_), "cdr"};
  }
  add(step, topic, std::move(cdr));
}

void MissionRecorder::add(long long step, const std::string& topic, std::string data) {
  step = std::max(step, 0LL);
  if (step < written_step_) {
    ++late_;
    step = written_step_;
  }
  pending_.insert({step, topic, std::move(data)});
}

void MissionRecorder::view(const DashboardState& state, const Message& message,
                           const std::vector<std::string>& notes) {
  const long long step = std::max(state.mission().step, 0LL);
  if (const auto* truth = std::get_if<TruthMsg>(&message)) {
    if (dt_s_ == 0.0) dt_s_ = truth->dt_s;
    // One transform per robot and step: the sim's closing snapshot repeats the last step.
    const bool new_step = truth->step > tf_step_;
    tf_step_ = std::max(tf_step_, truth->step);
    newest_step_ = std::max(newest_step_, truth->step);
    for (const RobotTruthMsg& r : new_step ? truth->robots : std::vector<RobotTruthMsg>{}) {
      const auto tf =
          fox::frame_transform(ns(truth->step), "world", "r" + std::to_string(r.robot_id), r.pose.x,
                               r.pose.y, r.pose.z, r.pose.yaw_rad);
      add(truth->step, kTf, tf.dump());
    }
    // The entities of the scene that changed, if any.
    if (auto scene = scene_.update(state, truth->step, ns(truth->step))) {
      add(truth->step, kScene, std::move(*scene));
    }
  }
  for (const std::string& note : notes) {
    add(step, kLog, fox::log(ns(step), level_of(note), note, "dashboard").dump());
  }
  if (dt_s_ > 0.0) flush(newest_step_ - options_.lag_steps);
}

void MissionRecorder::camera(int robot_id, long long step, int width, int height,
                             const std::uint8_t* pixels) {
  if (options_.camera_hz <= 0.0 || dt_s_ <= 0.0) return;
  const long long period_steps = std::max(1LL, std::llround(1.0 / (options_.camera_hz * dt_s_)));
  const auto last = camera_step_.find(robot_id);
  if (last != camera_step_.end() && step < last->second + period_steps) return;
  camera_step_[robot_id] = step;
  const std::string topic = "r" + std::to_string(robot_id) + "/camera/compressed";
  if (specs_.count(topic) == 0) {
    specs_[topic] = {"sensor_msgs/msg/CompressedImage", "ros2idl", compressed_image_schema(),
                     "cdr"};
  }
  const std::string jpeg = encode_jpeg_gray(pixels, width, height, options_.jpeg_quality);
  add(step, topic, compressed_image_cdr(ns(step), "r" + std::to_string(robot_id), "jpeg", jpeg));
}

std::uint16_t MissionRecorder::channel(const std::string& topic) {
  const auto found = channels_.find(topic);
  if (found != channels_.end()) return found->second;
  const Spec& spec = specs_.at(topic);
  auto schema = schemas_.find(spec.schema_name);
  if (schema == schemas_.end()) {
    schema =
        schemas_
            .emplace(spec.schema_name,
                     writer_.add_schema(spec.schema_name, spec.schema_encoding, spec.schema_data))
            .first;
  }
  const auto id = writer_.add_channel(schema->second, topic, spec.message_encoding);
  channels_[topic] = id;
  return id;
}

void MissionRecorder::flush(long long before_step) {
  while (!pending_.empty() && pending_.begin()->step < before_step) {
    auto node = pending_.extract(pending_.begin());
    Pending& p = node.value();
    written_step_ = p.step;
    const std::uint64_t t = ns(p.step);
    writer_.write(channel(p.topic), t, t, p.data);
  }
}

void MissionRecorder::close() {
  flush(std::numeric_limits<long long>::max());
  writer_.close();
}

}  // namespace tcf::dash

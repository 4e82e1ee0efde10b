#include "dashboard/record/mission_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "common/core/error.hpp"
#include "dashboard/record/camera_image.hpp"

namespace tcf::dash {
namespace {

record::McapWriter open_writer(const std::string& path, const RecordOptions& options) {
  try {
    return record::McapWriter(path, {options.compression, 1u << 20, 3, "", "tcf_record"});
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

}  // namespace

MissionRecorder::MissionRecorder(const std::string& path, DashboardState initial,
                                 RecordOptions options)
    : writer_(open_writer(path, options)),
      options_(options),
      state_(std::move(initial)),
      views_(ViewsOptions{0.0, options.jpeg_quality}),
      encoder_(options.jpeg_quality) {
  views_.add_sink([this](const ChannelSpec& spec, long long, const std::string& data) {
    out_.push_back({&spec, data});
  });
}

MissionRecorder::~MissionRecorder() {
  try {
    close();
  } catch (...) {
  }
}

long long MissionRecorder::unwritten(long long step) {
  if (step > written_) return step;
  ++late_;
  return written_ + 1;
}

void MissionRecorder::sample(const std::string& topic, const std::string& type, std::string cdr,
                             long long step, Message message) {
  if (closed_) return;
  if (const auto* truth = std::get_if<TruthMsg>(&message)) {
    if (dt_s_ == 0.0) dt_s_ = truth->dt_s;
    newest_truth_ = std::max(newest_truth_, truth->step);
  }
  const int rank = poll_rank(message);
  samples_[unwritten(step)].push_back({rank, topic, type, std::move(cdr), std::move(message)});
  flush(newest_truth_ - options_.lag_steps);
}

void MissionRecorder::camera(int robot_id, long long step, int width, int height,
                             std::shared_ptr<const std::uint8_t> pixels) {
  if (closed_ || options_.camera_hz <= 0.0 || dt_s_ <= 0.0) return;
  const long long period_steps = std::max(1LL, std::llround(1.0 / (options_.camera_hz * dt_s_)));
  const auto last = camera_step_.find(robot_id);
  if (last != camera_step_.end() && step < last->second + period_steps) return;
  camera_step_[robot_id] = step;
  const auto ns = static_cast<std::uint64_t>(std::llround(static_cast<double>(step) * dt_s_ * 1e9));
  encoder_.submit({unwritten(step), ns, robot_id, width, height, std::move(pixels)});
}

std::uint16_t MissionRecorder::channel(const ChannelSpec& spec) {
  const auto found = channels_.find(spec.topic);
  if (found != channels_.end()) return found->second;
  auto schema = schemas_.find(spec.schema_name);
  if (schema == schemas_.end()) {
    schema =
        schemas_
            .emplace(spec.schema_name,
                     writer_.add_schema(spec.schema_name, spec.schema_encoding, spec.schema_data))
            .first;
  }
  const auto id = writer_.add_channel(schema->second, spec.topic, spec.message_encoding);
  channels_[spec.topic] = id;
  return id;
}

void MissionRecorder::write_step(long long step) {
  out_.clear();
  if (auto it = samples_.find(step); it != samples_.end()) {
    std::vector<Sample>& samples = it->second;
    std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) {
      return std::tie(a.rank, a.topic, a.cdr) < std::tie(b.rank, b.topic, b.cdr);
    });
    for (const Sample& s : samples) {
      views_.raw(s.topic, s.type, s.cdr, step);
      const auto notes = state_.apply(s.message);
      views_.view(state_, s.message, notes);
    }
    samples_.erase(it);
  }
  if (auto it = frames_.find(step); it != frames_.end()) {
    for (Built& b : it->second) out_.push_back(std::move(b));
    frames_.erase(it);
  }
  std::sort(out_.begin(), out_.end(), [](const Built& a, const Built& b) {
    return std::tie(a.spec->topic, a.data) < std::tie(b.spec->topic, b.data);
  });
  const std::uint64_t t = views_.ns(step);
  for (const Built& b : out_) writer_.write(channel(*b.spec), t, t, b.data);
  written_ = step;
}

void MissionRecorder::flush(long long before_step) {
  if (before_step <= written_ + 1) return;
  for (FrameEncoder::Encoded& e : encoder_.take(before_step)) {
    auto spec = camera_specs_.find(e.robot_id);
    if (spec == camera_specs_.end()) {
      const std::string topic = "r" + std::to_string(e.robot_id) + "/camera/compressed";
      spec = camera_specs_
                 .emplace(e.robot_id, ChannelSpec{topic, "sensor_msgs/msg/CompressedImage",
                                                  "ros2idl", compressed_image_schema(), "cdr"})
                 .first;
    }
    frames_[e.step].push_back({&spec->second, std::move(e.cdr)});
  }
  // Steps in order; a step with nothing held needs no write.
  while (true) {
    const long long next_sample =
        samples_.empty() ? std::numeric_limits<long long>::max() : samples_.begin()->first;
    const long long next_frame =
        frames_.empty() ? std::numeric_limits<long long>::max() : frames_.begin()->first;
    const long long step = std::min(next_sample, next_frame);
    if (step == std::numeric_limits<long long>::max() || step >= before_step) return;
    write_step(step);
  }
}

void MissionRecorder::close() {
  if (closed_) return;
  flush(std::numeric_limits<long long>::max());
  writer_.close();
  closed_ = true;
}

}  // namespace tcf::dash

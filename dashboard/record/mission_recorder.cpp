#include "dashboard/record/mission_recorder.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "common/core/error.hpp"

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

MissionRecorder::MissionRecorder(const std::string& path, FoxgloveViews& views,
                                 RecordOptions options)
    : writer_(open_writer(path, options)), options_(options), views_(views) {
  views.add_sink([this](const ChannelSpec& spec, long long step, const std::string& data) {
    add(spec, step, data);
  });
}

MissionRecorder::~MissionRecorder() {
  try {
    close();
  } catch (...) {
  }
}

void MissionRecorder::add(const ChannelSpec& spec, long long step, const std::string& data) {
  if (closed_) return;
  if (specs_.count(spec.topic) == 0) specs_[spec.topic] = spec;
  if (step < written_step_) {
    ++late_;
    step = written_step_;
  }
  pending_.insert({step, spec.topic, data});
  if (views_.dt_s() > 0.0) flush(views_.newest_step() - options_.lag_steps);
}

std::uint16_t MissionRecorder::channel(const std::string& topic) {
  const auto found = channels_.find(topic);
  if (found != channels_.end()) return found->second;
  const ChannelSpec& spec = specs_.at(topic);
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
    const std::uint64_t t = views_.ns(p.step);
    writer_.write(channel(p.topic), t, t, p.data);
  }
}

void MissionRecorder::close() {
  if (closed_) return;
  flush(std::numeric_limits<long long>::max());
  writer_.close();
  closed_ = true;
}

}  // namespace tcf::dash

#include "dashboard/dds/recording_reader.hpp"

#include <algorithm>
#include <stdexcept>

#include "common/core/error.hpp"
#include "common/record/mcap_reader.hpp"
#include "dashboard/dds/recorded_sample.hpp"

namespace tcf::dash {
namespace {

std::vector<RecordedMessage> messages_of(const record::McapReader& reader,
                                         const std::string& name) {
  struct Timed {
    std::uint64_t ns;
    int rank;
    Message message;
  };
  std::vector<Timed> timed;
  reader.for_each_message([&](const record::McapMessage& m) {
    if (m.schema == nullptr || m.channel->message_encoding != "cdr" ||
        m.schema->encoding != "ros2idl") {
      return;
    }
    try {
      if (auto message = decode_recorded(m.schema->name, m.data)) {
        const int rank = poll_rank(*message);
        timed.push_back({m.log_time_ns, rank, std::move(*message)});
      }
    } catch (const std::invalid_argument& e) {
      throw InputError(name + ": channel '" + m.channel->topic + "' message " +
                       std::to_string(m.sequence) + ": " + e.what());
    }
  });
  std::stable_sort(timed.begin(), timed.end(), [](const Timed& a, const Timed& b) {
    return a.ns != b.ns ? a.ns < b.ns : a.rank < b.rank;
  });
  std::vector<RecordedMessage> out;
  out.reserve(timed.size());
  for (Timed& t : timed) out.push_back({1e-9 * static_cast<double>(t.ns), std::move(t.message)});
  return out;
}

}  // namespace

std::vector<RecordedMessage> read_recording(const std::string& path) {
  try {
    const record::McapReader reader(path);
    return messages_of(reader, path);
  } catch (const record::McapError& e) {
    throw InputError(e.what());
  }
}

std::vector<RecordedMessage> read_recording_bytes(std::string bytes, const std::string& name) {
  try {
    const record::McapReader reader(std::move(bytes), name);
    return messages_of(reader, name);
  } catch (const record::McapError& e) {
    throw InputError(e.what());
  }
}

}  // namespace tcf::dash

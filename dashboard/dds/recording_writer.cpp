#include "dashboard/dds/recording_writer.hpp"

#include <algorithm>

#include "dashboard/dds/message_cdr.hpp"
#include "dashboard/record/mission_recorder.hpp"

namespace tcf::dash {

void write_recording(const std::string& path, const std::vector<Message>& messages) {
  MissionRecorder recorder(path, DashboardState{});
  long long newest_step = 0;
  for (const Message& m : messages) {
    RawSample raw = raw_sample(m);
    if (raw.step >= 0) newest_step = std::max(newest_step, raw.step);
    recorder.sample(raw.topic, raw.type, std::move(raw.cdr), raw.step >= 0 ? raw.step : newest_step,
                    m);
  }
  recorder.close();
}

}  // namespace tcf::dash

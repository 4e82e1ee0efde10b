#include "dashboard/dds/recording_writer.hpp"

#include <algorithm>

#include "dashboard/dds/message_cdr.hpp"
#include "dashboard/record/mission_recorder.hpp"

namespace tcf::dash {

void write_recording(const std::string& path, const std::vector<Message>& messages) {
  DashboardState state;
  FoxgloveViews views(ViewsOptions{0.0, 50});
  MissionRecorder recorder(path, views);
  long long truth_step = 0;
  for (const Message& m : messages) {
    if (const auto* truth = std::get_if<TruthMsg>(&m)) {
      truth_step = std::max(truth_step, truth->step);
    }
    const RawSample raw = raw_sample(m);
    views.raw(raw.topic, raw.type, raw.cdr, raw.step >= 0 ? raw.step : truth_step);
    const auto notes = state.apply(m);
    views.view(state, m, notes);
  }
  recorder.close();
}

}  // namespace tcf::dash

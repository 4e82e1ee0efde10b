#include "dashboard/state/messages.hpp"

#include <array>

namespace tcf::dash {
namespace {

constexpr std::array<const char*, 7> kTaskStates = {"assigned", "travelling", "waiting",  "active",
                                                    "done",     "failed",     "cancelled"};
constexpr std::array<const char*, 4> kMissionStates = {"allocating", "running", "finished",
                                                       "aborted"};
constexpr std::array<const char*, 4> kPhases = {"idle", "travelling", "waiting", "active"};

template <class E, std::size_t N>
bool from_string(const std::array<const char*, N>& names, const std::string& name, E& out) {
  for (std::size_t i = 0; i < N; ++i) {
    if (name == names[i]) {
      out = static_cast<E>(i);
      return true;
    }
  }
  return false;
}

}  // namespace

int poll_rank(const Message& message) {
  // By Message's alternatives: announce, state, sequence, task status, mission status, POI,
  // truth, re-plan, reply.
  static constexpr std::array<int, std::variant_size_v<Message>> kRank{0, 4, 2, 7, 1, 8, 3, 5, 6};
  return kRank[message.index()];
}

const char* to_string(TaskState state) { return kTaskStates[static_cast<int>(state)]; }
const char* to_string(MissionState state) { return kMissionStates[static_cast<int>(state)]; }
const char* to_string(AgentPhase phase) { return kPhases[static_cast<int>(phase)]; }
bool task_state_from_string(const std::string& name, TaskState& out) {
  return from_string(kTaskStates, name, out);
}
bool mission_state_from_string(const std::string& name, MissionState& out) {
  return from_string(kMissionStates, name, out);
}
bool agent_phase_from_string(const std::string& name, AgentPhase& out) {
  return from_string(kPhases, name, out);
}

}  // namespace tcf::dash

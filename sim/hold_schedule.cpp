#include "sim/hold_schedule.hpp"

#include <fmt/format.h>

#include <charconv>

#include "common/core/error.hpp"

namespace tcf::sim {
namespace {
// Parses a whole decimal integer; nullopt unless every character is a digit.
template <class T>
std::optional<T> whole_number(std::string_view text) {
  T value{};
  if (text.empty()) return std::nullopt;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < 0) return std::nullopt;
  return value;
}
}  // namespace

HoldSchedule hold_schedule(const Scenario& scenario, const std::vector<std::string>& failures) {
  HoldSchedule schedule;
  for (const std::string& flag : failures) {
    const auto at = flag.find('@');
    const auto robot = whole_number<int>(std::string_view(flag).substr(0, at));
    const auto step = at == std::string::npos
                          ? std::nullopt
                          : whole_number<long long>(std::string_view(flag).substr(at + 1));
    if (!robot || !step) {
      throw InputError(fmt::format("--fail: '{}' is not ROBOT@STEP (two whole numbers)", flag));
    }
    if (scenario.robot_index(*robot) < 0) {
      throw InputError(fmt::format("--fail: '{}': robot {} is not in the scenario", flag, *robot));
    }
    schedule.fail_at[*step].push_back(*robot);
  }
  for (const ScenarioEvent& event : scenario.events) {
    if (event.kind == ScenarioEvent::Kind::kFail) {
      schedule.fail_at[event.step].push_back(event.robot_id);
    } else {
      schedule.events_at.insert(event.step);
    }
  }
  // POIs become tasks at holds: at most one a second of simulated time at dt = 0.1 s.
  if (scenario.poi_tasks) schedule.poi_period_steps = 10;
  return schedule;
}

}  // namespace tcf::sim

#include "tests/perception/harness/offline_run.hpp"

#include <algorithm>
#include <string>

#include "common/core/error.hpp"
#include "common/perception/poi_report.hpp"
#include "common/scenario/scenario_io.hpp"

namespace tcf::perception {

OfflineRunResult run_offline(const OfflineRun& run) {
  OfflineRunResult out;
  out.scenario = load_scenario(run.scenario);
  if (run.camera) {
    for (int t = 0; t < kRobotTypeCount; ++t) {
      if (is_aerial(static_cast<RobotType>(t))) out.scenario.robot_types[t].camera = run.camera;
    }
  }
  out.pois = run.pois.empty() ? out.scenario.pois : load_ground_truth_pois(run.pois);
  if (out.pois.empty()) throw InputError(run.scenario.string() + ": no pois to observe");
  std::vector<std::vector<int>> sequences = run.sequences;
  if (sequences.empty()) {
    std::vector<int> all;
    for (const Task& t : out.scenario.tasks) all.push_back(t.id);
    std::sort(all.begin(), all.end());
    sequences.push_back(all);
  }
  out.trajectories = fly_sequences(out.scenario, sequences, run.flight);
  std::vector<ObservedUav> uavs;
  for (std::size_t r = 0; r < out.trajectories.size(); ++r) {
    const Robot& robot = out.scenario.robots[r];
    const auto& camera = out.scenario.params(robot.type).camera;
    if (!camera) {
      throw InputError(run.scenario.string() + ": robot " + std::to_string(robot.id) + " (" +
                       to_string(robot.type) + ") has no camera");
    }
    uavs.push_back({robot.id, *camera, out.trajectories[r]});
  }
  AerialObservationParams observation = run.observation;
  observation.sensing = run.sensing.value_or(out.scenario.sensing);
  out.observation = run_aerial_observation(uavs, out.pois, observation);
  return out;
}

}  // namespace tcf::perception

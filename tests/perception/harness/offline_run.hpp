#pragma once
// One offline aerial-observation run from files: a scenario (robots, tasks, robot types),
// its ground-truth POIs, and the task sequence each UAV flies. Used by the tests and
// bench/perception/perception_offline.
#include <filesystem>
#include <optional>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "tests/perception/harness/aerial_observation.hpp"
#include "tests/perception/harness/synthetic_flight.hpp"

namespace tcf::perception {

struct OfflineRun {
  std::filesystem::path scenario;      ///< scenario YAML (tcf::load_scenario)
  std::filesystem::path pois;          ///< ground-truth POI YAML; empty: the scenario's pois
  std::optional<CameraConfig> camera;  ///< camera for every aerial type; else the type's own
  /// Task ids per robot (scenario.robots order). Empty: the first robot flies every task
  /// in id order.
  std::vector<std::vector<int>> sequences;
  FlightParams flight;                  ///< synthetic flight settings
  AerialObservationParams observation;  ///< render, localise, filter, evaluate settings
  /// The sensing model; unset: the scenario's (observation.sensing is replaced by it).
  std::optional<SensingModel> sensing;
};

struct OfflineRunResult {
  Scenario scenario;                     ///< as loaded (camera override applied)
  std::vector<Poi> pois;                 ///< ground truth used
  std::vector<Trajectory> trajectories;  ///< one per flying robot
  AerialObservationResult observation;   ///< estimates and evaluation
};

/// Throws InputError for bad files, missing cameras or unknown task ids.
OfflineRunResult run_offline(const OfflineRun& run);

}  // namespace tcf::perception

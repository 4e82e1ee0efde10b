#pragma once
// Picture of an executed mission, like thesis Figures 6.3, 6.4, 6.7 and 6.10: the robots'
// trajectories from the sim log (one <path class="trajectory"> per robot) over the task
// locations, planned vs actual usage per robot as bars, and, when the mission estimated
// POIs, the raw detections (one <circle class="poi-detection"> each, in the robot's
// colour), the filtered estimates and the ground truth (crosses) with their errors. With a
// scenario, its obstacles and occupancy map lie under everything (environment_layer.hpp).
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "common/plot/mission_data.hpp"
#include "common/plot/svg.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::plot {

struct MissionPlotInput {
  const MissionReport* report = nullptr;  ///< required; must outlive the call
  /// Planar trajectory per robot id (read_trajectory); may be empty.
  std::map<int, std::vector<Eigen::Vector2d>> trajectories;
  /// Task locations, robot starts and POI ground truth; null: not drawn.
  const Scenario* scenario = nullptr;
  /// POI ground truth; null: the scenario's pois (if any).
  const std::vector<Poi>* ground_truth = nullptr;
  std::string title;  ///< empty: "<scenario>: <algorithm> mission"
};

SvgDocument mission_plot(const MissionPlotInput& input);

}  // namespace tcf::plot

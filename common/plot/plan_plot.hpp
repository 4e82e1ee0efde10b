#pragma once
// Picture of a task allocation, like thesis Figure 6.2: robot start poses, task locations
// by type (marker shape) with their ids, one colour per robot, and each robot's route from
// its start through its tasks in sequence order (one <path class="route"> per robot, an
// arrow on every leg, the position in the sequence next to each task). Paths followed while
// performing a task (raster, patrol square) are drawn thin in the robot's colour. Obstacles
// and the occupancy map's cells lie under everything (environment_layer.hpp).
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "common/plot/svg.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::plot {

struct PlanPlotInput {
  /// The scenario planned (robots, tasks); must outlive the call.
  const Scenario* scenario = nullptr;
  /// Task ids per robot in execution order, one entry per scenario robot (scenario order).
  std::vector<std::vector<int>> sequences;
  /// Planned usage u_i per robot (eq. 3.10), metres, same order; empty: not shown.
  std::vector<double> usage_m;
  /// Path followed while performing a task (task id -> planar points, metres).
  std::map<int, std::vector<Eigen::Vector2d>> task_paths;
  std::string title;     ///< first heading line
  std::string subtitle;  ///< second line (e.g. "C = 12.3 m, F = 20.1 m")
};

/// The plan as an SVG document. Throws tcf::InputError if a sequence names an unknown
/// task or the number of sequences differs from the number of robots.
SvgDocument plan_plot(const PlanPlotInput& input);

}  // namespace tcf::plot

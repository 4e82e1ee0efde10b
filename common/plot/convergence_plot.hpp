#pragma once
// Allocation convergence, like thesis Figure 3.6: the best global objective F (eq. 3.12)
// found so far against computation time, one step line per run (<path class="series">).
#include <vector>

#include "common/plot/mission_data.hpp"
#include "common/plot/svg.hpp"

namespace tcf::plot {

struct ConvergencePlotInput {
  std::vector<ProgressSeries> series;  ///< at least one, each with at least one point
  std::string title = "Allocation convergence";
  std::string y_label = "objective F";  ///< the objective's name
};

/// Throws tcf::InputError when there is no series or a series has no point.
SvgDocument convergence_plot(const ConvergencePlotInput& input);

}  // namespace tcf::plot

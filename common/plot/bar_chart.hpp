#pragma once
// Grouped vertical bar chart on Axes (usage planned vs actual per robot, POI errors per
// tag): one group per category, one bar per series in each group.
#include <string>
#include <vector>

#include "common/plot/axes.hpp"
#include "common/plot/svg.hpp"

namespace tcf::plot {

struct BarSeries {
  std::string label;                 ///< legend text
  std::vector<double> values;        ///< one per category
  std::vector<std::string> colours;  ///< one per category, or a single colour for all
  double opacity = 1.0;              ///< bar fill opacity, (0, 1]
};

struct BarChartInput {
  Rect area;                            ///< plotting frame, pixels
  std::vector<std::string> categories;  ///< group labels under the x axis
  std::vector<BarSeries> series;
  std::string y_label;
  std::string y_unit;
  std::string bar_class = "bar";  ///< class attribute of every bar <rect>
  bool value_labels = true;       ///< print each value above its bar
};

/// Draws axes (y from 0), the bars (class bar_class, data-category, data-series) and the
/// category labels.
void draw_bar_chart(SvgDocument& svg, const BarChartInput& input);

}  // namespace tcf::plot

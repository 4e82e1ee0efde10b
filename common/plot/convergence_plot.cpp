#include "common/plot/convergence_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "common/core/error.hpp"
#include "common/plot/axes.hpp"
#include "common/plot/legend.hpp"
#include "common/plot/markers.hpp"

namespace tcf::plot {

SvgDocument convergence_plot(const ConvergencePlotInput& input) {
  if (input.series.empty()) throw InputError("convergence plot: no progress series");
  Bounds bounds;
  double t_max = 0.0;
  for (const ProgressSeries& s : input.series) {
    if (s.time_s.empty() || s.time_s.size() != s.objective.size()) {
      throw InputError("convergence plot: series '" + s.label + "' has no points");
    }
    for (std::size_t i = 0; i < s.time_s.size(); ++i) bounds.add(s.time_s[i], s.objective[i]);
    t_max = std::max(t_max, s.time_s.back());
  }
  bounds.add(0.0, bounds.y().min);
  const Rect area{90.0, 60.0, 640.0, 420.0};
  SvgDocument svg(1130.0, 560.0, input.title);
  svg.text({area.x, 30.0}, input.title, TextStyle{16.0, "#111", Anchor::kStart, true},
           {{"class", "title"}});
  const AxesOptions options{.x_label = "computation time",
                            .x_unit = "s",
                            .y_label = input.y_label,
                            .y_unit = "m",
                            .padding = 0.04};
  const Axes axes(area, bounds.x(), bounds.y(), options);
  axes.draw(svg);
  // Runs that share a label (same algorithm, other seeds) are told apart as "(run k)".
  std::map<std::string, int> label_count;
  for (const ProgressSeries& s : input.series) ++label_count[s.label];
  std::map<std::string, int> label_seen;
  std::vector<LegendEntry> legend;
  svg.begin_group({{"class", "series-group"}});
  for (std::size_t k = 0; k < input.series.size(); ++k) {
    const ProgressSeries& s = input.series[k];
    const std::string& colour = robot_colour(static_cast<int>(k));
    // Best-so-far is a step function: hold each value until the next improvement, and the
    // last one until the longest run ends.
    std::vector<Px> points;
    for (std::size_t i = 0; i < s.time_s.size(); ++i) {
      if (i > 0) points.push_back(axes.to_px(s.time_s[i], s.objective[i - 1]));
      points.push_back(axes.to_px(s.time_s[i], s.objective[i]));
    }
    points.push_back(axes.to_px(t_max, s.objective.back()));
    std::string label = s.label;
    if (label_count[s.label] > 1) label += fmt::format(" (run {})", ++label_seen[s.label]);
    svg.path(points, Style{colour, "none", 2.0}, {{"class", "series"}, {"data-label", label}});
    legend.emplace_back(
        fmt::format("{}: F = {:.2f} m at {:.2f} s", label, s.objective.back(), s.time_s.back()),
        Style{colour, "none", 2.0});
  }
  svg.end_group();
  draw_legend(svg, {area.x + area.width + 20.0, area.y}, 360.0, legend, "Runs (best so far)");
  return svg;
}

}  // namespace tcf::plot

#include "common/plot/bar_chart.hpp"

#include <algorithm>

namespace tcf::plot {

void draw_bar_chart(SvgDocument& svg, const BarChartInput& input) {
  const int groups = static_cast<int>(input.categories.size());
  double top = 0.0;
  for (const BarSeries& s : input.series) {
    for (const double v : s.values) top = std::max(top, v);
  }
  AxesOptions options;
  options.x_label = "";
  options.x_unit = "";
  options.y_label = input.y_label;
  options.y_unit = input.y_unit;
  options.y_from_zero = true;
  options.padding = 0.0;
  options.x_tick_labels = false;
  options.grid = true;
  const Axes axes(input.area, {0.0, static_cast<double>(std::max(groups, 1))},
                  {0.0, top > 0.0 ? top * 1.12 : 1.0}, options);
  axes.draw(svg);
  const int per_group = std::max<int>(1, input.series.size());
  const double group_px = axes.x_scale();
  const double bar_px = 0.8 * group_px / per_group;
  svg.begin_group({{"class", "bars"}});
  for (int g = 0; g < groups; ++g) {
    const double left = axes.to_px(g, 0.0).x + 0.1 * group_px;
    for (int s = 0; s < per_group && s < static_cast<int>(input.series.size()); ++s) {
      const BarSeries& series = input.series[s];
      if (g >= static_cast<int>(series.values.size())) continue;
      const double v = std::max(0.0, series.values[g]);
      const std::string& colour =
          series.colours.empty()
              ? std::string("#555")
              : series.colours[std::min<std::size_t>(g, series.colours.size() - 1)];
      const Px top_px = axes.to_px(0.0, v);
      const double x = left + s * bar_px;
      const double base = axes.to_px(0.0, 0.0).y;
      svg.rect({x, top_px.y}, bar_px * 0.92, base - top_px.y, Style{colour, colour, 1.0, "", 1.0},
               {{"class", input.bar_class},
                {"data-category", input.categories[g]},
                {"data-series", series.label},
                {"fill-opacity", format_number(series.opacity, 2)}});
      if (input.value_labels) {
        svg.text({x + bar_px * 0.46, top_px.y - 3.0}, format_number(v, 2),
                 TextStyle{9.0, "#333", Anchor::kMiddle});
      }
    }
    svg.text({left + 0.4 * group_px, input.area.y + input.area.height + 16.0}, input.categories[g],
             TextStyle{11.0, "#222", Anchor::kMiddle}, {{"class", "category-label"}});
  }
  svg.end_group();
}

}  // namespace tcf::plot

#include "common/plot/legend.hpp"

namespace tcf::plot {

double draw_legend(SvgDocument& svg, Px top_left, double width_px,
                   const std::vector<LegendEntry>& entries, const std::string& title) {
  const int rows = static_cast<int>(entries.size()) + (title.empty() ? 0 : 1);
  const double height = rows * kLegendRowPx + 8.0;
  svg.begin_group({{"class", "legend"}});
  svg.rect(top_left, width_px, height, Style{"#999", "#ffffff", 1.0, "", 0.92});
  double y = top_left.y + 4.0 + 0.5 * kLegendRowPx;
  if (!title.empty()) {
    svg.text({top_left.x + 8.0, y + 4.0}, title, TextStyle{11.0, "#222", Anchor::kStart, true});
    y += kLegendRowPx;
  }
  for (const LegendEntry& entry : entries) {
    const double x0 = top_left.x + 8.0;
    const double x1 = x0 + 22.0;
    switch (entry.symbol) {
      case LegendSymbol::kLine:
        svg.line({x0, y}, {x1, y}, entry.style);
        break;
      case LegendSymbol::kBox:
        svg.rect({x0 + 4.0, y - 6.0}, 14.0, 12.0, entry.style);
        break;
      case LegendSymbol::kMarker:
        draw_marker(svg, {0.5 * (x0 + x1), y}, entry.shape, 11.0, entry.style);
        break;
      case LegendSymbol::kArrow:
        svg.arrow({x0, y}, {x1, y}, entry.style.stroke, entry.style.stroke_width_px, 7.0);
        break;
    }
    svg.text({x1 + 8.0, y + 4.0}, entry.label, TextStyle{11.0, "#222"},
             {{"class", "legend-label"}});
    y += kLegendRowPx;
  }
  svg.end_group();
  return height;
}

}  // namespace tcf::plot

#pragma once
// A plot legend: a framed list of (symbol, label) rows.
#include <string>
#include <utility>
#include <vector>

#include "common/plot/markers.hpp"
#include "common/plot/svg.hpp"

namespace tcf::plot {

enum class LegendSymbol { kLine, kBox, kMarker, kArrow };

struct LegendEntry {
  LegendEntry(std::string text, Style presentation, LegendSymbol kind = LegendSymbol::kLine,
              MarkerShape marker = MarkerShape::kCircle)
      : label(std::move(text)), style(std::move(presentation)), symbol(kind), shape(marker) {}
  std::string label;
  Style style;          ///< line / box / marker presentation
  LegendSymbol symbol;  ///< what is drawn left of the label
  MarkerShape shape;    ///< for kMarker
};

/// Row height of draw_legend, pixels.
inline constexpr double kLegendRowPx = 18.0;

/// Draws the legend with its top-left corner at `top_left`, `width_px` wide (class
/// "legend"); returns its height in pixels. A non-empty title heads the list.
double draw_legend(SvgDocument& svg, Px top_left, double width_px,
                   const std::vector<LegendEntry>& entries, const std::string& title = "");

}  // namespace tcf::plot

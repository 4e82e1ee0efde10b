#pragma once
// Cartesian axes inside an SVG: maps data coordinates (y up) to pixels (y down), and draws
// the frame, grid, ticks at "nice" steps (1, 2, 5 x 10^k), tick labels and axis labels with
// units, e.g. "x (m)".
#include <string>
#include <vector>

#include "common/plot/svg.hpp"

namespace tcf::plot {

/// A closed interval of data values.
struct Range {
  double min = 0.0;
  double max = 1.0;
  double span() const { return max - min; }
};

/// A rectangle in pixels.
struct Rect {
  double x = 0.0;       ///< left edge
  double y = 0.0;       ///< top edge
  double width = 0.0;   ///< > 0
  double height = 0.0;  ///< > 0
};

/// Smallest box holding every point given; starts empty.
class Bounds {
 public:
  void add(double x, double y);
  bool empty() const { return empty_; }
  /// The x / y ranges; a degenerate or empty range is widened to 1 unit around its centre.
  Range x() const;
  Range y() const;

 private:
  bool empty_ = true;
  Range x_{0.0, 0.0};
  Range y_{0.0, 0.0};
};

/// Tick values at a nice step (1, 2 or 5 x 10^k) covering [lo, hi] with about `target`
/// ticks, every tick inside [lo, hi]. lo < hi; target >= 2.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// The step nice_ticks uses.
double nice_step(double lo, double hi, int target = 6);

/// Decimals a tick label needs at this step (0 for steps >= 1).
int tick_decimals(double step);

struct AxesOptions {
  std::string x_label = "x";  ///< quantity on the horizontal axis
  std::string x_unit = "m";   ///< its unit, shown as "x (m)"; empty: no unit
  std::string y_label = "y";
  std::string y_unit = "m";
  bool equal_aspect = false;  ///< one data unit has the same length in x and y (maps)
  bool grid = true;           ///< light grid lines at the ticks
  double padding = 0.05;      ///< data range widened by this fraction on each side, >= 0
  bool y_from_zero = false;   ///< the y range starts at 0 (bar charts)
  int x_ticks = 7;            ///< about this many ticks, >= 2
  bool x_tick_labels = true;  ///< false for categories the caller labels itself
  int y_ticks = 6;
};

class Axes {
 public:
  /// Axes drawn in `area` (the plotting frame; labels go outside it) showing data ranges
  /// x and y, widened by the padding and, with equal_aspect, to the frame's aspect.
  Axes(Rect area, Range x, Range y, const AxesOptions& options);

  Px to_px(double x, double y) const;
  /// Pixels per data unit (the same on both axes with equal_aspect).
  double x_scale() const { return area_.width / x_.span(); }
  double y_scale() const { return area_.height / y_.span(); }
  const Rect& frame() const { return area_; }
  const Range& x_range() const { return x_; }
  const Range& y_range() const { return y_; }

  /// Grid, frame, ticks, tick labels and axis labels (class "axes").
  void draw(SvgDocument& svg) const;

 private:
  Rect area_;
  Range x_;
  Range y_;
  AxesOptions options_;
};

/// "label (unit)", or just the label when the unit is empty.
std::string axis_title(const std::string& label, const std::string& unit);

}  // namespace tcf::plot

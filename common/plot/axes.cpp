#include "common/plot/axes.hpp"

#include <algorithm>
#include <cmath>

namespace tcf::plot {

void Bounds::add(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  if (empty_) {
    x_ = {x, x};
    y_ = {y, y};
    empty_ = false;
    return;
  }
  x_.min = std::min(x_.min, x);
  x_.max = std::max(x_.max, x);
  y_.min = std::min(y_.min, y);
  y_.max = std::max(y_.max, y);
}

namespace {

Range widen_degenerate(Range r) {
  if (r.span() > 1e-12) return r;
  const double centre = 0.5 * (r.min + r.max);
  return {centre - 0.5, centre + 0.5};
}

}  // namespace

Range Bounds::x() const { return widen_degenerate(x_); }
Range Bounds::y() const { return widen_degenerate(y_); }

double nice_step(double lo, double hi, int target) {
  const double span = hi - lo;
  if (!(span > 0.0)) return 1.0;
  const double raw = span / std::max(1, target - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  double nice = 10.0;
  if (fraction <= 1.0) {
    nice = 1.0;
  } else if (fraction <= 2.0) {
    nice = 2.0;
  } else if (fraction <= 5.0) {
    nice = 5.0;
  }
  return nice * magnitude;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  const double step = nice_step(lo, hi, target);
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0; i < 1000; ++i) {
    double value = first + i * step;
    if (value > hi + step * 1e-9) break;
    if (std::abs(value) < step * 1e-9) value = 0.0;
    ticks.push_back(value);
  }
  return ticks;
}

int tick_decimals(double step) {
  if (!(step > 0.0)) return 0;
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

std::string axis_title(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " (" + unit + ")";
}

Axes::Axes(Rect area, Range x, Range y, const AxesOptions& options)
    : area_(area), options_(options) {
  x = widen_degenerate(x);
  y = widen_degenerate(y);
  const double px = options.padding * x.span();
  const double py = options.padding * y.span();
  x_ = {x.min - px, x.max + px};
  y_ = {options.y_from_zero ? std::min(0.0, y.min) : y.min - py, y.max + py};
  if (options.equal_aspect) {
    const double scale = std::min(area.width / x_.span(), area.height / y_.span());
    const double half_x = 0.5 * area.width / scale;
    const double half_y = 0.5 * area.height / scale;
    const double cx = 0.5 * (x_.min + x_.max);
    const double cy = 0.5 * (y_.min + y_.max);
    x_ = {cx - half_x, cx + half_x};
    y_ = {cy - half_y, cy + half_y};
  }
}

Px Axes::to_px(double x, double y) const {
  return {area_.x + (x - x_.min) * x_scale(), area_.y + area_.height - (y - y_.min) * y_scale()};
}

void Axes::draw(SvgDocument& svg) const {
  svg.begin_group({{"class", "axes"}});
  const Style grid{"#e3e3e3", "none", 1.0};
  const Style tick{"#444", "none", 1.0};
  const TextStyle label_style{11.0, "#333", Anchor::kMiddle};
  const double bottom = area_.y + area_.height;
  const double x_step = nice_step(x_.min, x_.max, options_.x_ticks);
  const double y_step = nice_step(y_.min, y_.max, options_.y_ticks);
  for (const double v : nice_ticks(x_.min, x_.max, options_.x_ticks)) {
    if (!options_.x_tick_labels) break;
    const double px = to_px(v, y_.min).x;
    if (options_.grid) svg.line({px, area_.y}, {px, bottom}, grid);
    svg.line({px, bottom}, {px, bottom + 5.0}, tick);
    svg.text({px, bottom + 17.0}, format_number(v, tick_decimals(x_step)), label_style,
             {{"class", "tick-label"}});
  }
  TextStyle y_label_style = label_style;
  y_label_style.anchor = Anchor::kEnd;
  for (const double v : nice_ticks(y_.min, y_.max, options_.y_ticks)) {
    const double py = to_px(x_.min, v).y;
    if (options_.grid) svg.line({area_.x, py}, {area_.x + area_.width, py}, grid);
    svg.line({area_.x - 5.0, py}, {area_.x, py}, tick);
    svg.text({area_.x - 8.0, py + 4.0}, format_number(v, tick_decimals(y_step)), y_label_style,
             {{"class", "tick-label"}});
  }
  svg.rect({area_.x, area_.y}, area_.width, area_.height, Style{"#444", "none", 1.0},
           {{"class", "frame"}});
  const TextStyle title_style{12.0, "#222", Anchor::kMiddle};
  svg.text({area_.x + 0.5 * area_.width, bottom + 36.0},
           axis_title(options_.x_label, options_.x_unit), title_style, {{"class", "axis-title"}});
  TextStyle y_title_style = title_style;
  y_title_style.rotate_deg = -90.0;
  svg.text({area_.x - 46.0, area_.y + 0.5 * area_.height},
           axis_title(options_.y_label, options_.y_unit), y_title_style, {{"class", "axis-title"}});
  svg.end_group();
}

}  // namespace tcf::plot

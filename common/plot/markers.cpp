#include "common/plot/markers.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace tcf::plot {

const std::string& robot_colour(int index) {
  // Tableau 10: distinct on white, readable in print.
  static const std::array<std::string, 10> kColours = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                       "#9467bd", "#8c564b", "#e377c2", "#17becf",
                                                       "#bcbd22", "#7f7f7f"};
  const int n = static_cast<int>(kColours.size());
  return kColours[((index % n) + n) % n];
}

MarkerShape task_marker(TaskType type) {
  switch (type) {
    case TaskType::kA1:
    case TaskType::kA2:
      return MarkerShape::kCircle;
    case TaskType::kB:
      return MarkerShape::kDiamond;
    case TaskType::kC:
      return MarkerShape::kSquare;
    case TaskType::kD:
      return MarkerShape::kTriangle;
    case TaskType::kE:
      return MarkerShape::kStar;
    case TaskType::kF:
      return MarkerShape::kPlus;
  }
  return MarkerShape::kCircle;
}

namespace {

std::vector<Px> regular(Px c, double radius, int corners, double phase_rad) {
  std::vector<Px> points;
  for (int i = 0; i < corners; ++i) {
    const double a = phase_rad + 2.0 * std::numbers::pi * i / corners;
    points.push_back({c.x + radius * std::cos(a), c.y - radius * std::sin(a)});
  }
  return points;
}

}  // namespace

void draw_marker(SvgDocument& svg, Px p, MarkerShape shape, double size_px, const Style& style,
                 const Attrs& attrs) {
  const double r = 0.5 * size_px;
  const double half_pi = 0.5 * std::numbers::pi;
  switch (shape) {
    case MarkerShape::kCircle:
      svg.circle(p, r, style, attrs);
      break;
    case MarkerShape::kSquare:
      svg.rect({p.x - r * 0.85, p.y - r * 0.85}, 1.7 * r, 1.7 * r, style, attrs);
      break;
    case MarkerShape::kTriangle:
      svg.polygon(regular(p, r, 3, half_pi), style, attrs);
      break;
    case MarkerShape::kDiamond:
      svg.polygon(regular(p, r, 4, half_pi), style, attrs);
      break;
    case MarkerShape::kStar: {
      std::vector<Px> points;
      for (int i = 0; i < 10; ++i) {
        const double a = half_pi + std::numbers::pi * i / 5.0;
        const double rr = i % 2 == 0 ? r : 0.45 * r;
        points.push_back({p.x + rr * std::cos(a), p.y - rr * std::sin(a)});
      }
      svg.polygon(points, style, attrs);
      break;
    }
    case MarkerShape::kCross:
    case MarkerShape::kPlus: {
      // Drawn in the fill colour (the marker's colour), the outline colour when unfilled.
      Style stroke_only = style;
      if (style.fill != "none") stroke_only.stroke = style.fill;
      stroke_only.fill = "none";
      stroke_only.stroke_width_px = std::max(style.stroke_width_px, 2.0);
      const double d = shape == MarkerShape::kCross ? r * 0.75 : r;
      svg.begin_group(attrs);
      if (shape == MarkerShape::kCross) {
        svg.line({p.x - d, p.y - d}, {p.x + d, p.y + d}, stroke_only);
        svg.line({p.x - d, p.y + d}, {p.x + d, p.y - d}, stroke_only);
      } else {
        svg.line({p.x - d, p.y}, {p.x + d, p.y}, stroke_only);
        svg.line({p.x, p.y - d}, {p.x, p.y + d}, stroke_only);
      }
      svg.end_group();
      break;
    }
  }
}

void draw_heading_triangle(SvgDocument& svg, Px p, double yaw_rad, double size_px,
                           const Style& style, const Attrs& attrs) {
  const double r = 0.5 * size_px;
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  // Nose at +r along the heading, the two rear corners at 0.6 r across, 0.6 r behind.
  auto at = [&](double forward, double left) {
    return Px{p.x + forward * c - left * s, p.y - (forward * s + left * c)};
  };
  svg.polygon({at(r, 0.0), at(-0.6 * r, 0.6 * r), at(-0.6 * r, -0.6 * r)}, style, attrs);
}

}  // namespace tcf::plot

#include "common/plot/environment_layer.hpp"

#include <array>

#include "common/environment/grid_polygons.hpp"

namespace tcf::plot {
namespace {

const char* const kMapColour = "#424242";

Style obstacle_style(Blocks blocks) {
  switch (blocks) {
    case Blocks::kAerial:  // a no-fly zone is no physical thing: an outline, not a roof
      return Style{"#d32f2f", "#ef9a9a", 1.5, "5 3", 0.55};
    case Blocks::kGround:
      return Style{"#2e7d32", "#a5d6a7", 1.0, "", 0.9};
    case Blocks::kAll:
      break;
  }
  return Style{"#616161", "#9e9e9e", 1.0, "", 0.9};
}

const char* obstacle_label(Blocks blocks) {
  switch (blocks) {
    case Blocks::kAerial:
      return "no-fly zone (aerial)";
    case Blocks::kGround:
      return "ground-only obstacle";
    case Blocks::kAll:
      break;
  }
  return "obstacle (wall, building)";
}

std::vector<Px> to_px(const Axes& axes, const geometry::Polygon& polygon) {
  std::vector<Px> px;
  px.reserve(polygon.size());
  for (const auto& v : polygon) px.push_back(axes.to_px(v.x(), v.y()));
  return px;
}

}  // namespace

void add_environment_bounds(Bounds& bounds, const Environment& environment) {
  for (const Obstacle& obstacle : environment.obstacles) {
    for (const auto& v : obstacle.vertices) bounds.add(v.x(), v.y());
  }
  if (environment.map) {
    for (const auto& cell : environment::grid_rectangles(*environment.map)) {
      for (const auto& v : cell) bounds.add(v.x(), v.y());
    }
  }
}

void draw_environment(SvgDocument& svg, const Axes& axes, const Environment& environment) {
  if (environment.empty()) return;
  svg.begin_group({{"class", "environment"}});
  if (environment.map) {
    const Style cell_style{"none", kMapColour, 0.0};
    for (const auto& cell : environment::grid_rectangles(*environment.map)) {
      svg.polygon(to_px(axes, cell), cell_style, {{"class", "map-cell"}});
    }
  }
  for (const Obstacle& obstacle : environment.obstacles) {
    Attrs attrs{{"class", "obstacle"}, {"data-blocks", to_string(obstacle.blocks)}};
    if (obstacle.height_m) attrs.emplace_back("data-height-m", format_number(*obstacle.height_m));
    svg.polygon(to_px(axes, obstacle.vertices), obstacle_style(obstacle.blocks), attrs);
  }
  svg.end_group();
}

std::vector<LegendEntry> environment_legend(const Environment& environment) {
  std::vector<LegendEntry> entries;
  if (environment.map) {
    entries.push_back({"occupied map cells", Style{"none", kMapColour, 0.0}, LegendSymbol::kBox});
  }
  for (const Blocks blocks : std::array{Blocks::kAll, Blocks::kAerial, Blocks::kGround}) {
    for (const Obstacle& obstacle : environment.obstacles) {
      if (obstacle.blocks != blocks) continue;
      entries.push_back({obstacle_label(blocks), obstacle_style(blocks), LegendSymbol::kBox});
      break;
    }
  }
  return entries;
}

}  // namespace tcf::plot

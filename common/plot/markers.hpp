#pragma once
// Point markers (task types, robots, POIs) and the colour palette shared by every plot and
// the dashboard's map: one colour per robot, one marker shape per task type.
#include <string>

#include "common/plot/svg.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::plot {

enum class MarkerShape { kCircle, kSquare, kTriangle, kDiamond, kCross, kStar, kPlus };

/// Colour of the robot at position `index` in the scenario (10 distinct colours, cycled).
const std::string& robot_colour(int index);

/// Marker of a task type: A1/A2 circle, B diamond, C square, D triangle, E star, F plus.
MarkerShape task_marker(TaskType type);

/// Draws a marker of `size_px` (outer diameter) centred at p. Cross and plus are lines in
/// the style's fill colour (its stroke colour when the fill is "none"); the others are
/// filled and outlined.
void draw_marker(SvgDocument& svg, Px p, MarkerShape shape, double size_px, const Style& style,
                 const Attrs& attrs = {});

/// A robot's start pose: an isosceles triangle pointing along yaw (data frame, y up).
void draw_heading_triangle(SvgDocument& svg, Px p, double yaw_rad, double size_px,
                           const Style& style, const Attrs& attrs = {});

}  // namespace tcf::plot

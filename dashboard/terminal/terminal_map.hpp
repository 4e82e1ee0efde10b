#pragma once
// The terminal's map: the scene from above in a character grid, beside the tables when the
// screen is wide enough. Characters, later ones drawn over earlier ones:
//   '#' walls and buildings (blocks: all) and occupied map cells, '~' ground-only obstacles
//   (water, flower beds), ':' no-fly zones (blocks: aerial); '.' a robot's global path
//   (fleet/path), 'o' a task location not done, '*' a done one; a robot as the last digit
//   of its id, 'X' when lost.
// Equal scale on both axes with a character cell twice as tall as it is wide; y grows
// upwards (the top row is the largest y).
#include <string>
#include <vector>

#include "dashboard/state/dashboard_state.hpp"
#include "dashboard/terminal/terminal_view.hpp"

namespace tcf::dash {

/// Beside the tables only from this many columns on (80 of tables, a blank, 40 of map).
inline constexpr int kMapMinScreenWidth = 121;
/// Columns the tables keep when the map is beside them.
inline constexpr int kTableColumns = 80;

/// The map as `height` lines of `width` characters: a header (bounds, legend), then the
/// grid. Nothing to place (no robot, task or obstacle): just the header.
std::vector<std::string> render_map(const DashboardState& state, int width, int height);

/// The screen: render_screen's tables, with the map to their right when the screen has at
/// least kMapMinScreenWidth columns and the state something to draw that the tables do not
/// show (an obstacle, a map, a global path).
std::vector<std::string> render_screen_with_map(const DashboardState& state, const Tables& tables,
                                                const ScreenSize& size, double steps_per_s = NAN);

}  // namespace tcf::dash

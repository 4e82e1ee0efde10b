#include "dashboard/terminal/terminal_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry/polygon.hpp"
#include "dashboard/state/environment_json.hpp"

namespace tcf::dash {
namespace {

/// World to character cells: column = (x - x0) / scale, row from the top = (y1 - y) / (2 scale).
struct Grid {
  int width = 0, height = 0;
  double x0 = 0.0, y1 = 0.0, scale_m = 1.0;  // metres per column; a row is 2 x scale_m
  std::vector<std::string> rows;

  int column(double x) const { return static_cast<int>(std::floor((x - x0) / scale_m)); }
  int row(double y) const { return static_cast<int>(std::floor((y1 - y) / (2.0 * scale_m))); }
  Eigen::Vector2d centre(int c, int r) const {
    return {x0 + (c + 0.5) * scale_m, y1 - (r + 0.5) * 2.0 * scale_m};
  }
  void put(double x, double y, char ch) {
    const int c = column(x), r = row(y);
    if (c >= 0 && c < width && r >= 0 && r < height) rows[r][c] = ch;
  }
  /// Every cell a segment passes through (sampled at a quarter column).
  void segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, char ch) {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * scale_m))));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
      put(p.x(), p.y(), ch);
    }
  }
};

struct Bounds {
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  double xmax = -std::numeric_limits<double>::infinity(), ymax = xmax;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
  bool empty() const { return !(xmin <= xmax); }
};

Bounds scene_bounds(const DashboardState& state, const std::vector<CellBox>& cells) {
  Bounds b;
  for (const Obstacle& o : state.environment().obstacles) {
    for (const auto& v : o.vertices) b.add(v.x(), v.y());
  }
  for (const CellBox& c : cells) b.add(c[0], c[1]), b.add(c[2], c[3]);
  for (const auto& [id, r] : state.robots()) {
    if (r.pose) b.add(r.pose->x, r.pose->y);
    for (const Point2& p : r.path) b.add(p[0], p[1]);
  }
  for (const auto& [id, t] : state.tasks()) {
    if (!t.type.empty()) b.add(t.x, t.y);
  }
  return b;
}

char obstacle_char(Blocks blocks) {
  switch (blocks) {
    case Blocks::kAerial:
      return ':';
    case Blocks::kGround:
      return '~';
    case Blocks::kAll:
      break;
  }
  return '#';
}

void draw_environment(Grid& g, const Environment& env, const std::vector<CellBox>& cells) {
  // Map cells: every character cell a box overlaps (a shelf thinner than a column stays).
  for (const CellBox& c : cells) {
    for (int r = std::max(0, g.row(c[3])); r <= std::min(g.height - 1, g.row(c[1])); ++r) {
      for (int col = std::max(0, g.column(c[0])); col <= std::min(g.width - 1, g.column(c[2]));
           ++col) {
        g.rows[r][col] = '#';
      }
    }
  }
  // Obstacles: the cells whose centre is inside, then the outline (thin ones stay visible).
  for (const Obstacle& o : env.obstacles) {
    const char ch = obstacle_char(o.blocks);
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) {
        if (geometry::contains(o.vertices, g.centre(c, r))) g.rows[r][c] = ch;
      }
    }
    for (std::size_t i = 0; i < o.vertices.size(); ++i) {
      g.segment(o.vertices[i], o.vertices[(i + 1) % o.vertices.size()], ch);
    }
  }
}

void draw_fleet(Grid& g, const DashboardState& state) {
  for (const auto& [id, r] : state.robots()) {
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      g.segment({r.path[i - 1][0], r.path[i - 1][1]}, {r.path[i][0], r.path[i][1]}, '.');
    }
  }
  for (const auto& [id, t] : state.tasks()) {
    if (!t.type.empty()) g.put(t.x, t.y, t.state == TaskState::kDone ? '*' : 'o');
  }
  for (const auto& [id, r] : state.robots()) {
    if (r.pose) g.put(r.pose->x, r.pose->y, r.lost ? 'X' : static_cast<char>('0' + id % 10));
  }
}

}  // namespace

std::vector<std::string> render_map(const DashboardState& state, int width, int height) {
  width = std::max(width, 10);
  height = std::max(height, 2);
  const Environment& env = state.environment();
  const std::vector<CellBox> cells = env.map ? map_cell_boxes(*env.map) : std::vector<CellBox>{};
  const Bounds b = scene_bounds(state, cells);
  std::vector<std::string> lines;
  if (b.empty()) {
    lines.push_back(std::string("MAP (nothing to place yet)").substr(0, width));
    return lines;
  }
  Grid g;
  g.width = width;
  g.height = height - 1;
  // Half a metre of margin; a row is two columns tall.
  const double span_x = b.xmax - b.xmin + 1.0, span_y = b.ymax - b.ymin + 1.0;
  g.scale_m = std::max(span_x / g.width, span_y / (2.0 * g.height));
  g.x0 = (b.xmin + b.xmax) / 2.0 - g.scale_m * g.width / 2.0;
  g.y1 = (b.ymin + b.ymax) / 2.0 + g.scale_m * g.height;
  g.rows.assign(static_cast<std::size_t>(g.height),
                std::string(static_cast<std::size_t>(width), ' '));
  draw_environment(g, env, cells);
  draw_fleet(g, state);
  std::string header = fmt::format("MAP {:.2f} m/col  # wall ~ ground : no-fly . path", g.scale_m);
  lines.push_back(header.substr(0, static_cast<std::size_t>(width)));
  for (auto& row : g.rows) lines.push_back(std::move(row));
  return lines;
}

std::vector<std::string> render_screen_with_map(const DashboardState& state, const Tables& tables,
                                                const ScreenSize& size, double steps_per_s) {
  const bool something = !state.environment().empty() ||
                         std::any_of(state.robots().begin(), state.robots().end(),
                                     [](const auto& kv) { return !kv.second.path.empty(); });
  if (size.width < kMapMinScreenWidth || !something) {
    return render_screen(tables, size, steps_per_s);
  }
  std::vector<std::string> left =
      render_screen(tables, ScreenSize{kTableColumns, size.height}, steps_per_s);
  const std::vector<std::string> right =
      render_map(state, size.width - kTableColumns - 1, std::max(size.height, 8));
  left.resize(std::max(left.size(), std::min<std::size_t>(right.size(), size.height)));
  for (std::size_t i = 0; i < left.size(); ++i) {
    left[i].resize(static_cast<std::size_t>(kTableColumns), ' ');
    if (i < right.size()) left[i] += " " + right[i];
  }
  return left;
}

}  // namespace tcf::dash

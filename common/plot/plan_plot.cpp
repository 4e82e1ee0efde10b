#include "common/plot/plan_plot.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "common/core/error.hpp"
#include "common/plot/axes.hpp"
#include "common/plot/environment_layer.hpp"
#include "common/plot/legend.hpp"
#include "common/plot/markers.hpp"

namespace tcf::plot {
namespace {

constexpr double kPlanWidthPx = 980.0;
constexpr double kPlanHeightPx = 680.0;
constexpr Rect kPlanMapArea{80.0, 70.0, 620.0, 540.0};
constexpr double kLegendX = 730.0;
constexpr double kLegendWidth = 230.0;

void check_input(const PlanPlotInput& input) {
  if (input.scenario == nullptr) throw InputError("plan plot: no scenario");
  const Scenario& s = *input.scenario;
  if (input.sequences.size() != s.robots.size()) {
    throw InputError(fmt::format("plan plot: {} sequences for {} robots", input.sequences.size(),
                                 s.robots.size()));
  }
  for (std::size_t r = 0; r < input.sequences.size(); ++r) {
    for (const int id : input.sequences[r]) {
      if (s.task_index(id) < 0) {
        throw InputError(
            fmt::format("plan plot: robot {} has unknown task id {}", s.robots[r].id, id));
      }
    }
  }
}

Bounds map_bounds(const PlanPlotInput& input) {
  Bounds b;
  for (const Robot& r : input.scenario->robots) b.add(r.start.x(), r.start.y());
  for (const Task& t : input.scenario->tasks) b.add(t.location.x(), t.location.y());
  for (const auto& [id, points] : input.task_paths) {
    for (const auto& p : points) b.add(p.x(), p.y());
  }
  add_environment_bounds(b, input.scenario->environment);
  return b;
}

}  // namespace

SvgDocument plan_plot(const PlanPlotInput& input) {
  check_input(input);
  const Scenario& scenario = *input.scenario;
  SvgDocument svg(kPlanWidthPx, kPlanHeightPx,
                  input.title.empty() ? "Task allocation" : input.title);
  svg.text({kPlanMapArea.x, 28.0}, input.title, TextStyle{16.0, "#111", Anchor::kStart, true},
           {{"class", "title"}});
  svg.text({kPlanMapArea.x, 48.0}, input.subtitle, TextStyle{12.0, "#444"},
           {{"class", "subtitle"}});

  const Bounds bounds = map_bounds(input);
  AxesOptions options;
  options.equal_aspect = true;
  options.padding = 0.08;
  const Axes axes(kPlanMapArea, bounds.x(), bounds.y(), options);
  axes.draw(svg);
  // Obstacles and map cells under the paths.
  draw_environment(svg, axes, scenario.environment);

  // Which robot performs each task, and where in its sequence.
  std::map<int, std::pair<int, int>> owner;  // task id -> (robot index, position from 1)
  for (std::size_t r = 0; r < input.sequences.size(); ++r) {
    for (std::size_t k = 0; k < input.sequences[r].size(); ++k) {
      owner[input.sequences[r][k]] = {static_cast<int>(r), static_cast<int>(k) + 1};
    }
  }

  // Task paths (raster, patrol) under everything else.
  svg.begin_group({{"class", "task-paths"}});
  for (const auto& [task_id, points] : input.task_paths) {
    const auto it = owner.find(task_id);
    const std::string colour = it == owner.end() ? "#999" : robot_colour(it->second.first);
    std::vector<Px> px;
    for (const auto& p : points) px.push_back(axes.to_px(p.x(), p.y()));
    svg.polyline(px, Style{colour, "none", 1.0, "3 2", 0.8},
                 {{"class", "task-path"}, {"data-task", std::to_string(task_id)}});
  }
  svg.end_group();

  // One route per robot: start -> task locations in order (-> start when routes return).
  svg.begin_group({{"class", "routes"}});
  for (std::size_t r = 0; r < scenario.robots.size(); ++r) {
    const Robot& robot = scenario.robots[r];
    const std::string& colour = robot_colour(static_cast<int>(r));
    std::vector<Px> points{axes.to_px(robot.start.x(), robot.start.y())};
    for (const int id : input.sequences[r]) {
      const Task& t = scenario.tasks[scenario.task_index(id)];
      points.push_back(axes.to_px(t.location.x(), t.location.y()));
    }
    if (scenario.return_to_start && points.size() > 1) points.push_back(points.front());
    svg.path(points, Style{colour, "none", 2.0},
             {{"class", "route"}, {"data-robot", std::to_string(robot.id)}});
    for (std::size_t k = 1; k < points.size(); ++k) {
      const Px a = points[k - 1];
      const Px b = points[k];
      const Px mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
      // A short arrow centred on the leg's midpoint shows the direction of travel.
      const double dx = b.x - a.x;
      const double dy = b.y - a.y;
      const double len = std::hypot(dx, dy);
      if (len < 14.0) continue;
      const double ux = dx / len;
      const double uy = dy / len;
      svg.arrow({mid.x - 6.0 * ux, mid.y - 6.0 * uy}, {mid.x + 6.0 * ux, mid.y + 6.0 * uy}, colour,
                2.0, 10.0, {{"class", "seq-arrow"}, {"data-robot", std::to_string(robot.id)}});
    }
  }
  svg.end_group();

  // Tasks: marker by type, robot colour (grey when unallocated), id and sequence position.
  svg.begin_group({{"class", "tasks"}});
  std::set<TaskType> types_present;
  for (const Task& task : scenario.tasks) {
    types_present.insert(task.type);
    const auto it = owner.find(task.id);
    const bool allocated = it != owner.end();
    const std::string colour = allocated ? robot_colour(it->second.first) : "#888";
    const Px p = axes.to_px(task.location.x(), task.location.y());
    draw_marker(svg, p, task_marker(task.type), 12.0, Style{"#222", colour, 0.8},
                {{"class", "task"}, {"data-task", std::to_string(task.id)}});
    std::string label = fmt::format("T{} {}", task.id, to_string(task.type));
    if (allocated) label += fmt::format(" #{}", it->second.second);
    svg.text({p.x + 8.0, p.y - 7.0}, label, TextStyle{10.0, allocated ? "#222" : "#888"},
             {{"class", "task-label"}});
  }
  svg.end_group();

  // Robots: heading triangle at the start pose.
  svg.begin_group({{"class", "robots"}});
  for (std::size_t r = 0; r < scenario.robots.size(); ++r) {
    const Robot& robot = scenario.robots[r];
    const Px p = axes.to_px(robot.start.x(), robot.start.y());
    draw_heading_triangle(svg, p, robot.start_yaw_rad, 18.0,
                          Style{"#111", robot_colour(static_cast<int>(r)), 1.0},
                          {{"class", "robot-start"}, {"data-robot", std::to_string(robot.id)}});
    svg.text({p.x - 10.0, p.y + 20.0}, fmt::format("r{}", robot.id),
             TextStyle{11.0, "#111", Anchor::kStart, true});
  }
  svg.end_group();

  // Legend: robots (with usage), then task types.
  std::vector<LegendEntry> robots;
  for (std::size_t r = 0; r < scenario.robots.size(); ++r) {
    const Robot& robot = scenario.robots[r];
    std::string label = fmt::format("r{} {} ({} tasks)", robot.id, to_string(robot.type),
                                    input.sequences[r].size());
    if (r < input.usage_m.size()) label += fmt::format(" u={:.2f} m", input.usage_m[r]);
    robots.push_back(
        {label, Style{robot_colour(static_cast<int>(r)), "none", 2.0}, LegendSymbol::kLine});
  }
  double y = kPlanMapArea.y;
  y += draw_legend(svg, {kLegendX, y}, kLegendWidth, robots, "Robots (start: triangle)") + 10.0;
  std::vector<LegendEntry> tasks;
  for (const TaskType type : types_present) {
    tasks.push_back({fmt::format("task type {}", to_string(type)), Style{"#222", "#bbb", 0.8},
                     LegendSymbol::kMarker, task_marker(type)});
  }
  if (!input.task_paths.empty()) {
    tasks.push_back({"path while performing", Style{"#555", "none", 1.0, "3 2"}});
  }
  for (LegendEntry& e : environment_legend(scenario.environment)) tasks.push_back(e);
  tasks.push_back(
      {"unallocated", Style{"#222", "#888", 0.8}, LegendSymbol::kMarker, MarkerShape::kCircle});
  draw_legend(svg, {kLegendX, y}, kLegendWidth, tasks, "Tasks (#: order in sequence)");
  return svg;
}

}  // namespace tcf::plot

#include "common/plot/mission_plot.hpp"

#include <fmt/format.h>

#include <functional>
#include <set>

#include "common/core/error.hpp"
#include "common/plot/axes.hpp"
#include "common/plot/bar_chart.hpp"
#include "common/plot/legend.hpp"
#include "common/plot/markers.hpp"

namespace tcf::plot {
namespace {

constexpr double kWidthPx = 1280.0;
constexpr double kHeightPx = 720.0;
constexpr Rect kMapArea{80.0, 70.0, 620.0, 560.0};
constexpr Rect kUsageArea{820.0, 70.0, 420.0, 220.0};
constexpr Rect kPoiArea{820.0, 400.0, 420.0, 170.0};
const char* const kPoiColour = "#6a1b9a";
constexpr double kDetectionRadiusPx = 1.8;

const std::vector<Poi>& truth_pois(const MissionPlotInput& in) {
  static const std::vector<Poi> none;
  if (in.ground_truth != nullptr) return *in.ground_truth;
  return in.scenario != nullptr ? in.scenario->pois : none;
}

Bounds map_bounds(const MissionPlotInput& in) {
  Bounds b;
  for (const auto& [id, points] : in.trajectories) {
    for (const auto& p : points) b.add(p.x(), p.y());
  }
  if (in.scenario != nullptr) {
    for (const Robot& r : in.scenario->robots) b.add(r.start.x(), r.start.y());
    for (const Task& t : in.scenario->tasks) b.add(t.location.x(), t.location.y());
  }
  for (const Poi& p : truth_pois(in)) b.add(p.position.x(), p.position.y());
  for (const ReportPoi& p : in.report->pois) b.add(p.position.x(), p.position.y());
  for (const ReportDetection& d : in.report->poi_detections) b.add(d.position.x(), d.position.y());
  return b;
}

// Raw detections (small dots in the robot's colour) under the filtered estimates (circles)
// and the ground truth (crosses), like thesis Figures 6.3 and 6.4.
void draw_pois(SvgDocument& svg, const Axes& axes, const MissionPlotInput& in,
               const std::function<std::string(int)>& colour_of) {
  svg.begin_group({{"class", "pois"}});
  for (const ReportDetection& d : in.report->poi_detections) {
    const std::string colour = colour_of(d.robot);
    svg.circle(axes.to_px(d.position.x(), d.position.y()), kDetectionRadiusPx,
               Style{"none", colour, 0.0, "", 0.7},
               {{"class", "poi-detection"},
                {"data-robot", std::to_string(d.robot)},
                {"data-tag", std::to_string(d.tag_id)}});
  }
  std::map<int, Eigen::Vector3d> truth;
  for (const Poi& p : truth_pois(in)) {
    truth[p.tag_id] = p.position;
    draw_marker(svg, axes.to_px(p.position.x(), p.position.y()), MarkerShape::kCross, 12.0,
                Style{"#111", "#111", 2.0},
                {{"class", "poi-truth"}, {"data-tag", std::to_string(p.tag_id)}});
  }
  for (const ReportPoi& p : in.report->pois) {
    const Px at = axes.to_px(p.position.x(), p.position.y());
    const auto t = truth.find(p.tag_id);
    if (t != truth.end()) {
      svg.line(at, axes.to_px(t->second.x(), t->second.y()), Style{kPoiColour, "none", 1.0, "2 2"});
    }
    svg.circle(at, 6.0, Style{kPoiColour, "none", 2.0},
               {{"class", "poi-estimate"}, {"data-tag", std::to_string(p.tag_id)}});
    svg.text({at.x + 8.0, at.y + 12.0}, fmt::format("tag {}", p.tag_id),
             TextStyle{10.0, kPoiColour});
  }
  svg.end_group();
}

void draw_poi_errors(SvgDocument& svg, const MissionPlotInput& in) {
  if (truth_pois(in).empty() || in.report->pois.empty()) return;
  BarChartInput chart{.area = kPoiArea,
                      .categories = {},
                      .series = {},
                      .y_label = "planar error |estimate - truth|",
                      .y_unit = "m",
                      .bar_class = "poi-error"};
  BarSeries errors{"error", {}, {kPoiColour}, 0.8};
  for (const ReportPoi& p : in.report->pois) {
    for (const Poi& truth : truth_pois(in)) {
      if (truth.tag_id != p.tag_id) continue;
      chart.categories.push_back(fmt::format("tag {}", p.tag_id));
      errors.values.push_back((p.position.head<2>() - truth.position.head<2>()).norm());
    }
  }
  if (chart.categories.empty()) return;
  chart.series.push_back(errors);
  svg.text({kPoiArea.x, kPoiArea.y - 12.0}, "POI estimates vs ground truth",
           TextStyle{13.0, "#111", Anchor::kStart, true});
  draw_bar_chart(svg, chart);
}

}  // namespace

SvgDocument mission_plot(const MissionPlotInput& in) {
  if (in.report == nullptr) throw InputError("mission plot: no report");
  const MissionReport& report = *in.report;
  const std::string title = in.title.empty()
                                ? fmt::format("{}: {} mission", report.scenario, report.algorithm)
                                : in.title;
  SvgDocument svg(kWidthPx, kHeightPx, title);
  svg.text({kMapArea.x, 28.0}, title, TextStyle{16.0, "#111", Anchor::kStart, true},
           {{"class", "title"}});
  std::string lost;
  for (const int id : report.lost_robots) lost += fmt::format(" r{}", id);
  svg.text(
      {kMapArea.x, 48.0},
      fmt::format("{} | {} steps | makespan {:.1f} s | min separation {:.2f} m{}",
                  report.completed ? "completed" : "NOT completed", report.steps, report.makespan_s,
                  report.min_separation_m, lost.empty() ? "" : " | lost:" + lost),
      TextStyle{12.0, "#444"}, {{"class", "subtitle"}});

  std::map<int, int> colour_index;  // robot id -> position in the report
  for (std::size_t i = 0; i < report.robots.size(); ++i) colour_index[report.robots[i].id] = i;
  const auto colour_of = [&](int robot_id) {
    const auto it = colour_index.find(robot_id);
    return it == colour_index.end() ? std::string("#888") : robot_colour(it->second);
  };

  AxesOptions options;
  options.equal_aspect = true;
  options.padding = 0.06;
  const Axes axes(kMapArea, map_bounds(in).x(), map_bounds(in).y(), options);
  axes.draw(svg);

  // Tasks: filled in the robot's colour when done, outlined when not.
  std::set<TaskType> types;
  svg.begin_group({{"class", "tasks"}});
  if (in.scenario != nullptr) {
    std::map<int, const ReportTask*> by_id;
    for (const ReportTask& t : report.tasks) by_id[t.id] = &t;
    for (const Task& task : in.scenario->tasks) {
      types.insert(task.type);
      const auto it = by_id.find(task.id);
      const int robot = it == by_id.end() ? -1 : it->second->robot;
      const bool done = it != by_id.end() && it->second->state == "done";
      const std::string colour = colour_of(robot);
      const Px p = axes.to_px(task.location.x(), task.location.y());
      draw_marker(svg, p, task_marker(task.type), 11.0,
                  Style{done ? "#222" : colour, done ? colour : "#ffffff", 1.2},
                  {{"class", "task"}, {"data-task", std::to_string(task.id)}});
      svg.text({p.x + 7.0, p.y - 6.0}, fmt::format("T{}", task.id), TextStyle{9.0, "#333"});
    }
  }
  svg.end_group();

  // Trajectories with start (circle) and end (square) markers.
  svg.begin_group({{"class", "trajectories"}});
  for (const auto& [id, points] : in.trajectories) {
    std::vector<Px> px;
    for (const auto& p : points) px.push_back(axes.to_px(p.x(), p.y()));
    const std::string colour = colour_of(id);
    svg.path(px, Style{colour, "none", 1.8},
             {{"class", "trajectory"}, {"data-robot", std::to_string(id)}});
    if (px.empty()) continue;
    svg.circle(px.front(), 5.0, Style{"#111", colour, 1.0}, {{"class", "start"}});
    svg.rect({px.back().x - 4.0, px.back().y - 4.0}, 8.0, 8.0, Style{"#111", colour, 1.0},
             {{"class", "end"}});
    svg.text({px.front().x - 8.0, px.front().y + 18.0}, fmt::format("r{}", id),
             TextStyle{11.0, "#111", Anchor::kStart, true});
  }
  svg.end_group();
  draw_pois(svg, axes, in, colour_of);

  // Usage: planned (light) vs actual (solid) per robot.
  svg.text({kUsageArea.x, kUsageArea.y - 12.0}, "Usage u_i per robot: planned vs actual",
           TextStyle{13.0, "#111", Anchor::kStart, true});
  BarChartInput usage{.area = kUsageArea,
                      .categories = {},
                      .series = {},
                      .y_label = "usage u_i",
                      .y_unit = "m",
                      .bar_class = "usage-bar"};
  BarSeries planned{"planned", {}, {}, 0.35};
  BarSeries actual{"actual", {}, {}, 1.0};
  for (const ReportRobot& r : report.robots) {
    usage.categories.push_back(fmt::format("r{} {}", r.id, r.type));
    planned.values.push_back(r.planned_usage_m);
    actual.values.push_back(r.actual_usage_m);
    planned.colours.push_back(colour_of(r.id));
    actual.colours.push_back(colour_of(r.id));
  }
  usage.series = {planned, actual};
  draw_bar_chart(svg, usage);
  draw_poi_errors(svg, in);

  // Legend.
  std::vector<LegendEntry> entries;
  for (const ReportRobot& r : report.robots) {
    entries.emplace_back(fmt::format("r{} {}: {}/{} tasks{}", r.id, r.type, r.tasks_done,
                                     r.sequence.size(), r.lost ? " (lost)" : ""),
                         Style{colour_of(r.id), "none", 2.0});
  }
  entries.emplace_back("planned usage (light bar)", Style{"#555", "#555", 1.0, "", 0.35},
                       LegendSymbol::kBox);
  for (const TaskType t : types) {
    entries.emplace_back(fmt::format("task {} (filled: done)", to_string(t)),
                         Style{"#222", "#bbb", 1.0}, LegendSymbol::kMarker, task_marker(t));
  }
  // POI entries come right after the robots, so a long legend cuts task types first.
  std::vector<LegendEntry> poi_entries;
  if (!truth_pois(in).empty()) {
    poi_entries.emplace_back("POI ground truth", Style{"#111", "#111", 2.0}, LegendSymbol::kMarker,
                             MarkerShape::kCross);
  }
  if (!report.pois.empty()) {
    poi_entries.emplace_back("POI estimate (filtered)", Style{kPoiColour, "none", 2.0},
                             LegendSymbol::kMarker, MarkerShape::kCircle);
  }
  if (!report.poi_detections.empty()) {
    poi_entries.emplace_back(fmt::format("raw detections ({}, dots in the robot's colour)",
                                         report.poi_detections.size()),
                             Style{"none", "#777", 0.0}, LegendSymbol::kMarker,
                             MarkerShape::kCircle);
  }
  entries.insert(entries.begin() + static_cast<long>(report.robots.size()), poi_entries.begin(),
                 poi_entries.end());
  const bool poi_chart = !report.pois.empty() && !truth_pois(in).empty();
  const double legend_y = poi_chart ? 600.0 : 350.0;
  const double max_rows = (kHeightPx - legend_y - 10.0) / kLegendRowPx - 1.0;
  if (static_cast<double>(entries.size()) > max_rows) {
    entries.erase(entries.begin() + static_cast<long>(max_rows), entries.end());
  }
  draw_legend(svg, {kUsageArea.x, legend_y}, 420.0, entries);
  return svg;
}

}  // namespace tcf::plot

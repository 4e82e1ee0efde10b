#include "common/plot/mission_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <set>

#include "common/core/error.hpp"
#include "common/plot/axes.hpp"
#include "common/plot/bar_chart.hpp"
#include "common/plot/environment_layer.hpp"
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
    add_environment_bounds(b, in.scenario->environment);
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
  std::vector<int> tags;
  std::vector<double> errors_m;
  for (const ReportPoi& p : in.report->pois) {
    for (const Poi& truth : truth_pois(in)) {
      if (truth.tag_id != p.tag_id) continue;
      tags.push_back(p.tag_id);
      errors_m.push_back((p.position.head<2>() - truth.position.head<2>()).norm());
    }
  }
  if (tags.empty()) return;
  // Sub-centimetre errors read better in mm; many tags get bare ids and no value labels.
  const bool in_mm = *std::max_element(errors_m.begin(), errors_m.end()) < 0.01;
  const bool crowded = tags.size() > 12;
  BarChartInput chart{.area = kPoiArea,
                      .categories = {},
                      .series = {},
                      .y_label = crowded ? "planar error per tag id" : "planar error",
                      .y_unit = in_mm ? "mm" : "m",
                      .bar_class = "poi-error",
                      .value_labels = !crowded};
  BarSeries errors{"error", {}, {kPoiColour}, 0.8};
  for (std::size_t k = 0; k < tags.size(); ++k) {
    chart.categories.push_back(crowded ? std::to_string(tags[k]) : fmt::format("tag {}", tags[k]));
    errors.values.push_back(in_mm ? 1000.0 * errors_m[k] : errors_m[k]);
  }
  chart.series.push_back(errors);
  svg.text({kPoiArea.x, kPoiArea.y - 12.0}, "POI estimates vs ground truth",
           TextStyle{13.0, "#111", Anchor::kStart, true});
  draw_bar_chart(svg, chart);
}

// Legend rows of the POI layer: ground truth, filtered estimate, and the raw detections -
// one row per robot in its colour when they fit in `max_rows`, else one summary row.
std::vector<LegendEntry> poi_legend(const MissionPlotInput& in,
                                    const std::function<std::string(int)>& colour_of,
                                    std::size_t max_rows) {
  std::vector<LegendEntry> rows;
  if (!truth_pois(in).empty()) {
    rows.emplace_back("POI ground truth", Style{"#111", "#111", 2.0}, LegendSymbol::kMarker,
                      MarkerShape::kCross);
  }
  if (!in.report->pois.empty()) {
    rows.emplace_back("POI estimate (filtered)", Style{kPoiColour, "none", 2.0},
                      LegendSymbol::kMarker, MarkerShape::kCircle);
  }
  std::map<int, int> per_robot;
  for (const ReportDetection& d : in.report->poi_detections) ++per_robot[d.robot];
  if (rows.size() + per_robot.size() <= max_rows) {
    for (const auto& [robot, n] : per_robot) {
      rows.emplace_back(fmt::format("r{} raw detections ({})", robot, n),
                        Style{"none", colour_of(robot), 0.0}, LegendSymbol::kMarker,
                        MarkerShape::kCircle);
    }
  } else if (!per_robot.empty()) {
    rows.emplace_back(fmt::format("raw detections ({})", in.report->poi_detections.size()),
                      Style{"none", "#777", 0.0}, LegendSymbol::kMarker, MarkerShape::kCircle);
  }
  if (rows.size() > max_rows) rows.resize(max_rows, rows.front());
  return rows;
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
      fmt::format("{} | {} steps | makespan {:.1f} s | min separation {}{}",
                  report.completed ? "completed" : "NOT completed", report.steps, report.makespan_s,
                  // the sim reports 1e9 m when there is no pair of robots
                  report.min_separation_m < 1e8 ? fmt::format("{:.2f} m", report.min_separation_m)
                                                : std::string("- (one robot)"),
                  lost.empty() ? "" : " | lost:" + lost),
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
  // Obstacles and map cells under everything else.
  if (in.scenario != nullptr) draw_environment(svg, axes, in.scenario->environment);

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
  if (in.scenario != nullptr) {
    for (LegendEntry& e : environment_legend(in.scenario->environment)) entries.push_back(e);
  }
  const bool poi_chart = !report.pois.empty() && !truth_pois(in).empty();
  const double legend_y = poi_chart ? 600.0 : 350.0;
  const auto max_rows =
      static_cast<std::size_t>((kHeightPx - legend_y - 10.0) / kLegendRowPx - 1.0);
  const std::vector<LegendEntry> poi_entries = poi_legend(in, colour_of, max_rows);
  // With POIs: two columns, the robots, usage and task types left, the POIs right.
  const double width = poi_entries.empty() ? 420.0 : 205.0;
  if (entries.size() > max_rows) entries.resize(max_rows, entries.front());
  draw_legend(svg, {kUsageArea.x, legend_y}, width, entries);
  if (!poi_entries.empty()) {
    draw_legend(svg, {kUsageArea.x + 215.0, legend_y}, width, poi_entries);
  }
  return svg;
}

}  // namespace tcf::plot

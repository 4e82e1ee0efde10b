#include "common/plot/mission_data.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/core/error.hpp"

namespace tcf::plot {
namespace {

using nlohmann::json;

const json& need(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) {
    throw InputError(fmt::format("{}: {}: missing", where, key));
  }
  return j.at(key);
}

template <class T>
T get(const json& j, const char* key, const std::string& where) {
  const json& v = need(j, key, where);
  try {
    return v.get<T>();
  } catch (const json::exception&) {
    throw InputError(fmt::format("{}: {}: wrong type ({})", where, key, v.type_name()));
  }
}

double number_or(const json& j, const char* key, double fallback) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : fallback;
}

json parse_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot open");
  try {
    return json::parse(file);
  } catch (const json::parse_error& e) {
    throw InputError(fmt::format("{}: not JSON ({})", path, e.what()));
  }
}

// Calls fn(object, "path:line") for each non-blank line of a JSON-lines file.
template <class F>
void for_each_json_line(const std::string& path, F&& fn) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot open");
  std::string text;
  int line = 0;
  while (std::getline(file, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = fmt::format("{}:{}", path, line);
    json j;
    try {
      j = json::parse(text);
    } catch (const json::parse_error& e) {
      throw InputError(fmt::format("{}: not JSON ({})", where, e.what()));
    }
    fn(j, where);
  }
}

}  // namespace

MissionReport read_mission_report(const std::string& path) {
  const json j = parse_file(path);
  MissionReport r;
  r.scenario = get<std::string>(j, "scenario", path);
  r.algorithm = j.value("algorithm", "");
  r.completed = get<bool>(j, "completed", path);
  r.steps = get<long long>(j, "steps", path);
  r.makespan_s = get<double>(j, "makespan_s", path);
  r.min_separation_m = number_or(j, "min_separation_m", 0.0);
  r.lost_robots = j.value("lost_robots", std::vector<int>{});
  if (j.contains("scenario_file") && j["scenario_file"].is_string()) {
    std::filesystem::path file = j["scenario_file"].get<std::string>();
    if (file.is_relative()) file = std::filesystem::path(path).parent_path() / file;
    r.scenario_file = file.string();
  }
  const json& robots = need(j, "robots", path);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string where = fmt::format("{}: robots[{}]", path, i);
    const json& e = robots[i];
    ReportRobot robot;
    robot.id = get<int>(e, "id", where);
    robot.type = get<std::string>(e, "type", where);
    robot.sequence = get<std::vector<int>>(e, "sequence", where);
    robot.planned_usage_m = get<double>(e, "planned_usage", where);
    robot.actual_usage_m = get<double>(e, "actual_usage", where);
    robot.tasks_done = get<int>(e, "tasks_done", where);
    robot.lost = e.value("lost", false);
    r.robots.push_back(robot);
  }
  const json& tasks = need(j, "tasks", path);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string where = fmt::format("{}: tasks[{}]", path, i);
    const json& e = tasks[i];
    r.tasks.push_back({get<int>(e, "id", where), get<int>(e, "robot", where),
                       get<std::string>(e, "state", where), get<long long>(e, "start_step", where),
                       get<long long>(e, "finish_step", where)});
  }
  if (j.contains("pois")) {
    const json& pois = j.at("pois");
    for (std::size_t i = 0; i < pois.size(); ++i) {
      const std::string where = fmt::format("{}: pois[{}]", path, i);
      const auto p = get<std::vector<double>>(pois[i], "position", where);
      if (p.size() < 2) throw InputError(where + ": position: needs [x, y(, z)]");
      r.pois.push_back({get<int>(pois[i], "tag_id", where),
                        Eigen::Vector3d(p[0], p[1], p.size() > 2 ? p[2] : 0.0),
                        pois[i].value("observations", 0)});
    }
  }
  if (j.contains("poi_detections")) {
    const json& detections = j.at("poi_detections");
    if (!detections.is_array()) throw InputError(path + ": poi_detections: not a list");
    for (std::size_t i = 0; i < detections.size(); ++i) {
      const std::string where = fmt::format("{}: poi_detections[{}]", path, i);
      const auto p = get<std::vector<double>>(detections[i], "position", where);
      if (p.size() < 2) throw InputError(where + ": position: needs [x, y(, z)]");
      r.poi_detections.push_back({get<int>(detections[i], "robot", where),
                                  get<long long>(detections[i], "step", where),
                                  get<int>(detections[i], "tag_id", where),
                                  Eigen::Vector3d(p[0], p[1], p.size() > 2 ? p[2] : 0.0)});
    }
  }
  return r;
}

std::map<int, std::vector<Eigen::Vector2d>> read_trajectory(const std::string& path,
                                                            double min_spacing_m) {
  std::map<int, std::vector<Eigen::Vector2d>> out;
  std::map<int, Eigen::Vector2d> newest;
  for_each_json_line(path, [&](const json& j, const std::string& where) {
    for (const json& r : need(j, "robots", where)) {
      const int id = get<int>(r, "id", where);
      const Eigen::Vector2d p(get<double>(r, "x", where), get<double>(r, "y", where));
      auto& points = out[id];
      newest[id] = p;
      if (points.empty() || (p - points.back()).norm() >= min_spacing_m) points.push_back(p);
    }
  });
  for (auto& [id, points] : out) {
    if ((points.back() - newest[id]).norm() > 0.0) points.push_back(newest[id]);
  }
  return out;
}

ProgressSeries read_progress(const std::string& path) {
  ProgressSeries series;
  series.label = std::filesystem::path(path).stem().string();
  bool labelled = false;
  for_each_json_line(path, [&](const json& j, const std::string& where) {
    if (!labelled && j.contains("algorithm") && j["algorithm"].is_string()) {
      series.label = j["algorithm"].get<std::string>();
      labelled = true;
    }
    series.time_s.push_back(get<double>(j, "time_s", where));
    series.objective.push_back(get<double>(j, "objective", where));
  });
  if (series.time_s.empty()) throw InputError(path + ": no progress lines");
  return series;
}

std::string progress_line(const std::string& algorithm, double time_s, double objective,
                          int allocated) {
  nlohmann::json line{{"algorithm", algorithm}, {"time_s", time_s}, {"objective", objective}};
  if (allocated >= 0) line["allocated"] = allocated;
  return line.dump();
}

}  // namespace tcf::plot

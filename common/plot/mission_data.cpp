#include "common/plot/mission_data.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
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
T convert(const json& v, const std::string& what);

template <class T>
std::vector<T> convert_list(const json& v, const std::string& what) {
  if (!v.is_array()) throw InputError(fmt::format("{}: wrong type ({})", what, v.type_name()));
  std::vector<T> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(convert<T>(v[i], what));
  return out;
}

// Strict: json's own get<int>() of 1e300 is an out-of-range cast (undefined behaviour).
template <class T>
T convert(const json& v, const std::string& what) {
  const auto wrong = [&] {
    return InputError(fmt::format("{}: wrong type ({})", what, v.type_name()));
  };
  if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) throw wrong();
    return v.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    if (!v.is_number_integer()) throw wrong();
    const bool fits = v.is_number_unsigned()
                          ? v.get<std::uint64_t>() <= std::uint64_t(std::numeric_limits<T>::max())
                          : v.get<std::int64_t>() >= std::numeric_limits<T>::min() &&
                                v.get<std::int64_t>() <= std::numeric_limits<T>::max();
    if (!fits) throw InputError(fmt::format("{}: {} out of range", what, v.dump()));
    return v.is_number_unsigned() ? T(v.get<std::uint64_t>()) : T(v.get<std::int64_t>());
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.is_number()) throw wrong();
    return v.get<T>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!v.is_string()) throw wrong();
    return v.get<std::string>();
  } else {
    return convert_list<typename T::value_type>(v, what);
  }
}

template <class T>
T get(const json& j, const char* key, const std::string& where) {
  return convert<T>(need(j, key, where), fmt::format("{}: {}", where, key));
}

/// `key` if present (and not null), else `fallback`.
template <class T>
T get_or(const json& j, const char* key, const std::string& where, T fallback) {
  if (!j.is_object() || !j.contains(key) || j.at(key).is_null()) return fallback;
  return get<T>(j, key, where);
}

const json& need_list(const json& j, const char* key, const std::string& where) {
  const json& v = need(j, key, where);
  if (!v.is_array()) throw InputError(fmt::format("{}: {}: not a list", where, key));
  return v;
}

double number_or(const json& j, const char* key, double fallback) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : fallback;
}

json parse_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot open");
  try {
    return json::parse(file);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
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
    } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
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
  r.algorithm = get_or<std::string>(j, "algorithm", path, "");
  r.completed = get<bool>(j, "completed", path);
  r.steps = get<long long>(j, "steps", path);
  r.makespan_s = get<double>(j, "makespan_s", path);
  r.min_separation_m = number_or(j, "min_separation_m", 0.0);
  r.lost_robots = get_or<std::vector<int>>(j, "lost_robots", path, {});
  if (j.contains("scenario_file") && j["scenario_file"].is_string()) {
    std::filesystem::path file = j["scenario_file"].get<std::string>();
    if (file.is_relative()) file = std::filesystem::path(path).parent_path() / file;
    r.scenario_file = file.string();
  }
  const json& robots = need_list(j, "robots", path);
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
    robot.lost = get_or<bool>(e, "lost", where, false);
    r.robots.push_back(robot);
  }
  const json& tasks = need_list(j, "tasks", path);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string where = fmt::format("{}: tasks[{}]", path, i);
    const json& e = tasks[i];
    r.tasks.push_back({get<int>(e, "id", where), get<int>(e, "robot", where),
                       get<std::string>(e, "state", where), get<long long>(e, "start_step", where),
                       get<long long>(e, "finish_step", where)});
  }
  if (j.contains("pois")) {
    const json& pois = need_list(j, "pois", path);
    for (std::size_t i = 0; i < pois.size(); ++i) {
      const std::string where = fmt::format("{}: pois[{}]", path, i);
      const auto p = get<std::vector<double>>(pois[i], "position", where);
      if (p.size() < 2) throw InputError(where + ": position: needs [x, y(, z)]");
      r.pois.push_back({get<int>(pois[i], "tag_id", where),
                        Eigen::Vector3d(p[0], p[1], p.size() > 2 ? p[2] : 0.0),
                        get_or<int>(pois[i], "observations", where, 0)});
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
    for (const json& r : need_list(j, "robots", where)) {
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

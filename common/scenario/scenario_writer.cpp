// to_yaml: writes a scenario in the format load_scenario reads. Shortest round-trip number
// formatting, so reading it back gives the same model. Suitability and robot types are
// left to the defaults of the folder the file is read from.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>

#include "common/scenario/environment_yaml.hpp"
#include "common/scenario/scenario_io.hpp"
#include "common/scenario/sensing_yaml.hpp"
#include "common/scenario/task_yaml.hpp"

namespace tcf {
namespace {

/// A string as YAML: plain when that reads back as the same string, else double-quoted
/// with escapes (a name may hold ':', '#', quotes or control bytes, e.g. from TSPLIB NAME).
std::string yaml_string(const std::string& text) {
  const bool plain = !text.empty() && std::isalnum(static_cast<unsigned char>(text[0])) &&
                     std::all_of(text.begin(), text.end(),
                                 [](char c) {
                                   return std::isalnum(static_cast<unsigned char>(c)) ||
                                          (c != 0 && std::strchr("_.+-", c));
                                 }) &&
                     text != "null" && text != "Null" && text != "NULL";
  if (plain) return text;
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      out += fmt::format("\\x{:02x}", byte);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void write_events(std::ostringstream& out, const std::vector<ScenarioEvent>& events) {
  if (events.empty()) return;
  out << "events:\n";
  for (const ScenarioEvent& e : events) {
    switch (e.kind) {
      case ScenarioEvent::Kind::kAdd:
        out << fmt::format("  - {{step: {}, add: {}}}\n", e.step, task_to_yaml(e.task));
        break;
      case ScenarioEvent::Kind::kCancel:
        out << fmt::format("  - {{step: {}, cancel: {}}}\n", e.step, e.task_id);
        break;
      case ScenarioEvent::Kind::kFail:
        out << fmt::format("  - {{step: {}, fail: {}}}\n", e.step, e.robot_id);
        break;
    }
  }
}

}  // namespace

std::string to_yaml(const Scenario& scenario) {
  std::ostringstream out;
  out << fmt::format("name: {}\n", yaml_string(scenario.name));
  out << fmt::format("min_suitability: {}\n", scenario.min_suitability);
  if (scenario.return_to_start) out << "return_to_start: true\n";
  if (scenario.time_limit_s)
    out << fmt::format("mission: {{time_limit_s: {}}}\n", *scenario.time_limit_s);
  out << "robots:\n";
  for (const Robot& r : scenario.robots) {
    out << fmt::format("  - {{id: {}, type: {}, start: {}", r.id, to_string(r.type),
                       point_to_yaml(r.start));
    if (r.start_yaw_rad != 0.0) out << fmt::format(", yaw_rad: {}", r.start_yaw_rad);
    if (std::isfinite(r.capacity)) out << fmt::format(", capacity: {}", r.capacity);
    out << "}\n";
  }
  out << (scenario.tasks.empty() ? "tasks: []\n" : "tasks:\n");
  for (const Task& t : scenario.tasks) out << "  - " << task_to_yaml(t) << "\n";
  if (!scenario.pois.empty()) {
    out << "pois:\n";
    for (const Poi& p : scenario.pois) {
      out << fmt::format(
          "  - {{id: {}, tag_id: {}, position: [{}, {}, {}], size_m: {}, "
          "yaw_rad: {}}}\n",
          p.id, p.tag_id, p.position.x(), p.position.y(), p.position.z(), p.size_m, p.yaw_rad);
    }
  }
  write_events(out, scenario.events);
  out << sensing_to_yaml(scenario.sensing);
  if (const auto& rule = scenario.poi_tasks) {
    out << fmt::format(
        "poi_tasks: {{type: {}, min_observations: {}, cost: {}, relocate_m: {}, "
        "first_task_id: {}{}}}\n",
        to_string(rule->type), rule->min_observations, rule->cost, rule->relocate_m,
        rule->first_task_id, geometry_to_yaml(rule->geometry));
  }
  out << environment_to_yaml(scenario.environment);
  return out.str();
}

}  // namespace tcf

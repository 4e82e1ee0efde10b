#include "common/scenario/scenario_io.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "common/core/error.hpp"
#include "common/scenario/config_tables.hpp"
#include "common/scenario/environment_yaml.hpp"
#include "common/scenario/scenario_requests.hpp"
#include "common/scenario/scenario_validate.hpp"
#include "common/scenario/sensing_yaml.hpp"
#include "common/scenario/task_yaml.hpp"
#include "common/scenario/yaml_reader.hpp"

namespace tcf {
namespace {

namespace fs = std::filesystem;

/// The table file `key` of the scenario names (relative to the scenario), else the default
/// one; a named file that cannot be read fails naming the scenario's line.
std::string table_file(const YamlField& root, const char* key, const fs::path& origin) {
  if (!root.has(key)) return (default_config_dir() / (std::string(key) + ".yaml")).string();
  const YamlField field = root.child(key);
  const fs::path named(field.as_string());
  const fs::path path = named.is_absolute() ? named : origin.parent_path() / named;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    field.fail(fmt::format("cannot read '{}': no such file", named.string()));
  }
  return path.string();
}

Robot read_robot(const YamlField& field) {
  field.expect_map({"id", "type", "start"}, {"capacity", "yaw_rad"});
  Robot robot;
  robot.id = field.child("id").as_int();
  const YamlField type = field.child("type");
  const auto parsed = robot_type_from_string(type.as_string());
  if (!parsed) type.fail(fmt::format("unknown robot type '{}'", type.as_string()));
  robot.type = *parsed;
  robot.start = field.child("start").as_point();
  if (field.has("yaw_rad")) robot.start_yaw_rad = field.child("yaw_rad").as_number();
  if (field.has("capacity")) robot.capacity = field.child("capacity").as_capacity();
  return robot;
}

Poi read_poi(const YamlField& field) {
  field.expect_map({"id", "tag_id", "position"}, {"size_m", "yaw_rad"});
  Poi poi;
  poi.id = field.child("id").as_int();
  poi.tag_id = field.child("tag_id").as_int();
  poi.position = field.child("position").as_point();
  if (field.has("size_m")) poi.size_m = field.child("size_m").as_number_in(1e-3, 100.0);
  if (field.has("yaw_rad")) poi.yaw_rad = field.child("yaw_rad").as_number();
  return poi;
}

template <typename Item, typename Reader>
std::vector<Item> read_list(const YamlField& root, const char* key, Reader reader,
                            std::vector<int>& lines) {
  std::vector<Item> items;
  if (!root.has(key)) return items;
  const YamlField list = root.child(key);
  list.expect_sequence();
  for (std::size_t i = 0; i < list.node.size(); ++i) {
    const YamlField entry = list.element(i);
    lines.push_back(entry.line());
    items.push_back(reader(entry));
  }
  return items;
}

}  // namespace

fs::path default_config_dir() {
  if (const char* dir = std::getenv("TCF_CONFIG_DIR"); dir && *dir) return dir;
  return fs::path(TCF_SOURCE_DIR) / "configs";
}

Scenario parse_scenario(const std::string& yaml_text, const fs::path& origin) {
  const std::string file = origin.string();
  const YamlField root{parse_yaml_text(yaml_text, file), file, ""};
  root.expect_map({"name", "robots"}, {"min_suitability", "suitability", "robot_types", "tasks",
                                       "pois", "return_to_start", "events", "poi_tasks", "sensing",
                                       "obstacles", "map", "mission"});
  // A file without tasks: is more likely cut short than meant to be empty.
  if (!root.has("tasks")) {
    root.child("tasks").fail("missing key (an empty mission is written 'tasks: []')");
  }
  Scenario scenario;
  scenario.source_path = file;
  scenario.name = root.child("name").as_string();
  if (root.has("min_suitability")) {
    scenario.min_suitability = root.child("min_suitability").as_number_in(0.0, 1.0);
  }
  if (root.has("return_to_start"))
    scenario.return_to_start = root.child("return_to_start").as_bool();
  if (root.has("mission")) {
    const YamlField mission = root.child("mission");
    mission.expect_map({"time_limit_s"}, {});
    const YamlField limit = mission.child("time_limit_s");
    scenario.time_limit_s = limit.as_number();
    if (!(*scenario.time_limit_s > 0.0)) limit.fail("must be > 0 (s of simulated time)");
  }
  scenario.suitability = load_suitability(table_file(root, "suitability", origin));
  scenario.robot_types = load_robot_types(table_file(root, "robot_types", origin));
  scenario.sensing = read_sensing(root);
  apply_sensing(scenario, &root);

  SourceLines lines;
  lines.file = file;
  lines.robots_line = root.child("robots").line();
  scenario.robots = read_list<Robot>(root, "robots", read_robot, lines.robot_lines);
  scenario.tasks = read_list<Task>(root, "tasks", read_task, lines.task_lines);
  scenario.pois = read_list<Poi>(root, "pois", read_poi, lines.poi_lines);
  validate_scenario(scenario, lines);
  scenario.robot_lines = lines.robot_lines;
  scenario.task_lines = lines.task_lines;
  scenario.environment = read_environment(root, origin);
  read_scenario_requests(root, scenario);
  return scenario;
}

Scenario load_scenario(const fs::path& path) {
  return parse_scenario(read_text_file(path.string()), path);
}

}  // namespace tcf

// Reader of the thesis's CSV task lists (columns of Table A.3) and robot lists (Table A.4).
//   tasks.csv:  index,x,y,type,cost,prerequisites      e.g. 5,3.109,5.388,E,0,"[16]"
//   robots.csv: id,type,x,y,capacity                   e.g. r_0,β,5,-8,Infinity
// Types may be written as names (beta) or Greek letters (β); ids as 3 or r_3; capacity as
// a number, inf or Infinity; prerequisites as [1,18], [1;18] or "1 18".
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "common/core/error.hpp"
#include "common/scenario/config_tables.hpp"
#include "common/scenario/scenario_io.hpp"
#include "common/scenario/sensing_yaml.hpp"
#include "common/scenario/scenario_validate.hpp"
#include "common/scenario/yaml_reader.hpp"

namespace tcf {
namespace {

struct CsvRow {
  int line = 0;
  std::vector<std::string> cells;
};

// Through unsigned char: ::isdigit of a negative char (a UTF-8 byte) is undefined.
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

/// Data rows of a CSV file with `columns` cells each; the first non-empty line is a header.
std::vector<CsvRow> read_csv(const std::string& path, std::size_t columns) {
  std::istringstream in(read_text_file(path));
  std::vector<CsvRow> rows;
  std::string line;
  bool header_seen = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    CsvRow row{number, split_csv_line(line)};
    if (row.cells.size() != columns) {
      throw InputError(fmt::format("{}:{}: expected {} columns, got {}", path, number, columns,
                                   row.cells.size()));
    }
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

[[noreturn]] void fail(const std::string& path, const CsvRow& row, const char* column,
                       const std::string& reason) {
  throw InputError(fmt::format("{}:{}: {}: {}", path, row.line, column, reason));
}

double number(const std::string& path, const CsvRow& row, std::size_t col, const char* name) {
  const std::string& text = row.cells[col];
  if (text == "inf" || text == "Infinity" || text == "infinity") {
    return std::numeric_limits<double>::infinity();
  }
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty())
    fail(path, row, name, "expected a number, got '" + text + "'");
  if (std::isnan(value)) fail(path, row, name, "must not be NaN");
  return value;
}

int integer(const std::string& path, const CsvRow& row, std::size_t col, const char* name) {
  std::string text = row.cells[col];
  if (text.rfind("r_", 0) == 0) text = text.substr(2);
  if (!text.empty() && text[0] == 'r') text = text.substr(1);
  if (text.empty() || !std::all_of(text.begin(), text.end(), is_digit)) {
    fail(path, row, name, "expected a non-negative integer, got '" + row.cells[col] + "'");
  }
  if (text.size() > 9) fail(path, row, name, "must be < 1e9, got '" + row.cells[col] + "'");
  return std::stoi(text);
}

RobotType robot_type(const std::string& path, const CsvRow& row, std::size_t col) {
  static const std::map<std::string, std::string> greek = {
      {"α", "alpha"}, {"δ", "delta"}, {"ρ", "rho"}, {"β", "beta"}, {"ε", "epsilon"}, {"τ", "tau"}};
  std::string name = row.cells[col];
  if (auto it = greek.find(name); it != greek.end()) name = it->second;
  const auto type = robot_type_from_string(name);
  if (!type) fail(path, row, "type", "unknown robot type '" + row.cells[col] + "'");
  return *type;
}

std::vector<int> prerequisites(const std::string& path, const CsvRow& row, std::size_t col) {
  std::string text = row.cells[col];
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '[' || c == ']' || c == ';' || c == ','; },
      ' ');
  std::istringstream in(text);
  std::vector<int> ids;
  std::string token;
  while (in >> token) {
    // At most 9 digits: ids are < 1e9 (std::stoi would throw on more).
    if (!std::all_of(token.begin(), token.end(), is_digit) || token.size() > 9) {
      fail(path, row, "prerequisites", "expected task ids, got '" + row.cells[col] + "'");
    }
    ids.push_back(std::stoi(token));
  }
  return ids;
}

}  // namespace

Scenario load_thesis_csv(const std::filesystem::path& tasks_csv,
                         const std::filesystem::path& robots_csv) {
  const std::string tasks_path = tasks_csv.string();
  const std::string robots_path = robots_csv.string();
  Scenario scenario;
  scenario.name = tasks_csv.stem().string();
  scenario.source_path = tasks_path;
  scenario.suitability = load_suitability((default_config_dir() / "suitability.yaml").string());
  scenario.robot_types = load_robot_types((default_config_dir() / "robot_types.yaml").string());
  apply_sensing(scenario, nullptr);
  SourceLines lines;
  lines.file = tasks_path;
  for (const CsvRow& row : read_csv(tasks_path, 6)) {
    Task task;
    task.id = integer(tasks_path, row, 0, "index");
    task.location = {number(tasks_path, row, 1, "x"), number(tasks_path, row, 2, "y"), 0.0};
    const auto type = task_type_from_string(row.cells[3]);
    if (!type) fail(tasks_path, row, "type", "unknown task type '" + row.cells[3] + "'");
    task.type = *type;
    task.cost = number(tasks_path, row, 4, "cost");
    if (!(task.cost >= 0.0) || std::isinf(task.cost))
      fail(tasks_path, row, "cost", "must be finite and >= 0");
    task.prerequisites = prerequisites(tasks_path, row, 5);
    scenario.tasks.push_back(task);
    lines.task_lines.push_back(row.line);
  }
  for (const CsvRow& row : read_csv(robots_path, 5)) {
    Robot robot;
    robot.id = integer(robots_path, row, 0, "id");
    robot.type = robot_type(robots_path, row, 1);
    robot.start = {number(robots_path, row, 2, "x"), number(robots_path, row, 3, "y"), 0.0};
    robot.capacity = number(robots_path, row, 4, "capacity");
    if (!(robot.capacity >= 0.0)) fail(robots_path, row, "capacity", "must be >= 0");
    scenario.robots.push_back(robot);
    lines.robot_lines.push_back(row.line);
  }
  if (scenario.robots.empty())
    throw InputError(fmt::format("{}:1: robots: no robots", robots_path));
  validate_scenario(scenario, lines);
  return scenario;
}

}  // namespace tcf

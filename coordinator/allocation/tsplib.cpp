#include "coordinator/allocation/tsplib.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/core/error.hpp"

namespace tcf::alloc {
namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

constexpr int kMaxTsplibDimension = 1000000;

[[noreturn]] void fail(const std::string& origin, int line, const std::string& reason) {
  throw InputError(origin + ":" + std::to_string(line) + ": " + reason);
}

}  // namespace

TsplibInstance parse_tsplib(const std::string& text, const std::string& origin) {
  TsplibInstance instance;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  int dimension = -1;
  bool euc_2d = false;
  bool in_coords = false;
  std::vector<char> seen;
  int coords = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = trim(raw);
    if (s.empty()) continue;
    if (s == "EOF") break;
    if (in_coords) {
      std::istringstream fields(s);
      long node = 0;
      double x = 0.0, y = 0.0;
      std::string extra;
      if (!(fields >> node >> x >> y) || (fields >> extra)) {
        fail(origin, line, "NODE_COORD_SECTION: expected 'node x y', got '" + s + "'");
      }
      if (node < 1 || node > dimension) {
        fail(origin, line,
             "node " + std::to_string(node) + " outside 1.." + std::to_string(dimension) +
                 " (DIMENSION)");
      }
      if (!std::isfinite(x) || !std::isfinite(y)) fail(origin, line, "non-finite coordinate");
      if (seen[node - 1]) fail(origin, line, "node " + std::to_string(node) + " given twice");
      seen[node - 1] = 1;
      instance.cities[node - 1] = Eigen::Vector2d(x, y);
      ++coords;
      continue;
    }
    if (s == "NODE_COORD_SECTION") {
      if (dimension < 0) fail(origin, line, "NODE_COORD_SECTION before DIMENSION");
      if (!euc_2d) fail(origin, line, "NODE_COORD_SECTION needs EDGE_WEIGHT_TYPE: EUC_2D first");
      in_coords = true;
      instance.cities.assign(dimension, Eigen::Vector2d::Zero());
      seen.assign(dimension, 0);
      continue;
    }
    const auto colon = s.find(':');
    if (colon == std::string::npos) {
      fail(origin, line, "'" + s + "': only NODE_COORD_SECTION is supported");
    }
    const std::string key = trim(s.substr(0, colon));
    const std::string value = trim(s.substr(colon + 1));
    if (key == "NAME") {
      instance.name = value;
    } else if (key == "COMMENT") {
      instance.comment += (instance.comment.empty() ? "" : " ") + value;
    } else if (key == "TYPE") {
      if (value != "TSP") fail(origin, line, "TYPE: '" + value + "' is not TSP");
    } else if (key == "DIMENSION") {
      std::istringstream v(value);
      if (!(v >> dimension) || dimension < 2) {
        fail(origin, line, "DIMENSION: '" + value + "' is not an integer >= 2");
      }
      // Beyond TSPLIB's largest instances (85900 cities); a bigger value is a typo or an
      // attack on memory (the cities are allocated up front).
      if (dimension > kMaxTsplibDimension) {
        fail(origin, line, "DIMENSION: " + value + " above " + std::to_string(kMaxTsplibDimension));
      }
    } else if (key == "EDGE_WEIGHT_TYPE") {
      if (value != "EUC_2D") {
        fail(origin, line, "EDGE_WEIGHT_TYPE: '" + value + "' unsupported (only EUC_2D)");
      }
      euc_2d = true;
    } else if (key == "DISPLAY_DATA_TYPE") {
      // informational only
    } else {
      fail(origin, line, key + ": unsupported TSPLIB keyword");
    }
  }
  if (!in_coords) fail(origin, line, "no NODE_COORD_SECTION");
  if (coords != dimension) {
    fail(origin, line,
         "NODE_COORD_SECTION has " + std::to_string(coords) + " of " + std::to_string(dimension) +
             " nodes");
  }
  return instance;
}

TsplibInstance read_tsplib(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path.string() + ": cannot open");
  std::stringstream text;
  text << file.rdbuf();
  TsplibInstance instance = parse_tsplib(text.str(), path.string());
  if (instance.name.empty()) instance.name = path.stem().string();
  return instance;
}

Scenario tsplib_scenario(const TsplibInstance& instance, int robots, TsplibEncoding encoding) {
  if (robots < 1) throw InputError("--robots: must be >= 1");
  const int n = static_cast<int>(instance.cities.size());
  Scenario s;
  s.name = instance.name + "-m" + std::to_string(robots);
  s.source_path = instance.name + ".tsp";
  s.suitability[static_cast<int>(RobotType::kBeta)][static_cast<int>(TaskType::kA1)] = 1.0;
  s.return_to_start = encoding == TsplibEncoding::kMtsp;
  const Eigen::Vector3d depot(instance.cities[0].x(), instance.cities[0].y(), 0.0);
  for (int i = 0; i < robots; ++i) {
    Robot robot;
    robot.id = i;
    robot.type = RobotType::kBeta;
    robot.start = depot;
    s.robots.push_back(robot);
  }
  std::vector<int> city_tasks;
  for (int c = 1; c < n; ++c) {  // one go-to-goal task per city but city 1
    Task task;
    task.id = c - 1;
    task.type = TaskType::kA1;
    task.location = Eigen::Vector3d(instance.cities[c].x(), instance.cities[c].y(), 0.0);
    task.cost = 0.0;
    city_tasks.push_back(task.id);
    s.tasks.push_back(task);
  }
  if (encoding == TsplibEncoding::kThesis) {
    for (int i = 0; i < robots; ++i) {  // return-to-depot task of robot i, after every city
      Task task;
      task.id = n - 1 + i;
      task.type = TaskType::kA1;
      task.location = depot;
      task.cost = 0.0;
      task.prerequisites = city_tasks;
      task.only_robots = {i};
      s.tasks.push_back(task);
    }
  }
  return s;
}

}  // namespace tcf::alloc

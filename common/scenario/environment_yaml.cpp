#include "common/scenario/environment_yaml.hpp"

#include <fmt/format.h>

#include "common/geometry/polygon.hpp"
#include "common/scenario/occupancy_map.hpp"

namespace tcf {

const char* to_string(Blocks blocks) {
  switch (blocks) {
    case Blocks::kAll:
      return "all";
    case Blocks::kAerial:
      return "aerial";
    case Blocks::kGround:
      return "ground";
  }
  return "all";
}

std::optional<Blocks> blocks_from_string(const std::string& name) {
  if (name == "all") return Blocks::kAll;
  if (name == "aerial") return Blocks::kAerial;
  if (name == "ground") return Blocks::kGround;
  return std::nullopt;
}

namespace {

namespace fs = std::filesystem;

Blocks read_blocks(const YamlField& field) {
  const auto blocks = blocks_from_string(field.as_string());
  if (!blocks) {
    field.fail(fmt::format("unknown value '{}' (all, aerial or ground)", field.as_string()));
  }
  return *blocks;
}

Obstacle read_obstacle(const YamlField& field) {
  field.expect_map({"vertices"}, {"height_m", "blocks"});
  Obstacle obstacle;
  obstacle.line = field.line();
  const YamlField vertices = field.child("vertices");
  vertices.expect_sequence();
  for (std::size_t i = 0; i < vertices.node.size(); ++i) {
    const auto xy = vertices.element(i).as_numbers(2);
    obstacle.vertices.emplace_back(xy[0], xy[1]);
  }
  if (const auto problem = geometry::polygon_problem(obstacle.vertices)) {
    vertices.fail("not a simple polygon: " + *problem);
  }
  obstacle.vertices = geometry::counter_clockwise(std::move(obstacle.vertices));
  if (field.has("height_m")) {
    obstacle.height_m = field.child("height_m").as_non_negative();
    if (*obstacle.height_m <= 0.0) field.child("height_m").fail("must be > 0");
  }
  if (field.has("blocks")) obstacle.blocks = read_blocks(field.child("blocks"));
  return obstacle;
}

OccupancyGrid read_map(const YamlField& field, const fs::path& origin) {
  // `map: file.yaml` or `map: {file: file.yaml, blocks: ...}`. (No YamlField assignment:
  // assigning a YAML::Node overwrites the node it refers to.)
  const bool long_form = field.node.IsMap();
  if (long_form) field.expect_map({"file"}, {"blocks"});
  const YamlField file = long_form ? field.child("file") : field;
  Blocks blocks = Blocks::kGround;
  if (long_form && field.has("blocks")) {
    const YamlField key = field.child("blocks");
    blocks = read_blocks(key);
    if (blocks == Blocks::kAerial) key.fail("a map blocks ground or all");
  }
  const fs::path named(file.as_string());
  const fs::path path = fs::absolute(named.is_absolute() ? named : origin.parent_path() / named);
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    file.fail(fmt::format("cannot read '{}': no such file", named.string()));
  }
  OccupancyGrid grid = load_occupancy_map(path);
  grid.blocks = blocks;
  grid.line = field.line();
  return grid;
}

}  // namespace

Environment read_environment(const YamlField& root, const fs::path& origin) {
  Environment environment;
  if (root.has("obstacles")) {
    const YamlField list = root.child("obstacles");
    list.expect_sequence();
    for (std::size_t i = 0; i < list.node.size(); ++i) {
      environment.obstacles.push_back(read_obstacle(list.element(i)));
    }
  }
  if (root.has("map")) environment.map = read_map(root.child("map"), origin);
  return environment;
}

std::string environment_to_yaml(const Environment& environment) {
  std::string out;
  if (!environment.obstacles.empty()) out += "obstacles:\n";
  for (const Obstacle& o : environment.obstacles) {
    std::vector<std::string> vertices;
    for (const auto& v : o.vertices) vertices.push_back(fmt::format("[{}, {}]", v.x(), v.y()));
    out += fmt::format("  - {{vertices: [{}]", fmt::join(vertices, ", "));
    if (o.height_m) out += fmt::format(", height_m: {}", *o.height_m);
    out += fmt::format(", blocks: {}}}\n", to_string(o.blocks));
  }
  if (const auto& map = environment.map) {
    // JSON-style escapes are valid in a YAML double-quoted scalar.
    std::string quoted;
    for (const char c : map->source_path) {
      if (c == '"' || c == '\\') quoted += '\\';
      quoted += c;
    }
    out += fmt::format("map: {{file: \"{}\", blocks: {}}}\n", quoted, to_string(map->blocks));
  }
  return out;
}

}  // namespace tcf

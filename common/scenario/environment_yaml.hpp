#pragma once
// The scenario's `obstacles:` and `map:` keys. Polygons must be simple; they
// are stored counter-clockwise. `map:` names a map_server YAML relative to the scenario, as
// `map: site.yaml` or `map: {file: site.yaml, blocks: ground|all}`.
#include <filesystem>
#include <string>

#include "common/scenario/environment.hpp"
#include "common/scenario/yaml_reader.hpp"

namespace tcf {

/// Reads `obstacles:` and `map:` of a scenario's root; throws InputError on bad input.
Environment read_environment(const YamlField& root, const std::filesystem::path& origin);

/// The two keys as YAML (nothing for an empty environment); the map by its absolute path.
std::string environment_to_yaml(const Environment& environment);

}  // namespace tcf

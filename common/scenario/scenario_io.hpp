#pragma once
// Reading and writing scenarios. Every reader validates and throws tcf::InputError with
// "file:line: key: reason" on bad input.
#include <filesystem>
#include <string>

#include "common/scenario/scenario.hpp"

namespace tcf {

/// Default config folder: $TCF_CONFIG_DIR, else <source tree>/configs.
std::filesystem::path default_config_dir();

/// Reads and validates a scenario YAML. Suitability and robot types come from the files
/// the scenario names, else from the default config folder.
Scenario load_scenario(const std::filesystem::path& path);

/// Same, from YAML text; `origin` names it in messages and anchors relative paths.
Scenario parse_scenario(const std::string& yaml_text, const std::filesystem::path& origin);

/// Reads the thesis's CSV task list (Table A.3 columns) and a robots CSV (Table A.4).
Scenario load_thesis_csv(const std::filesystem::path& tasks_csv,
                         const std::filesystem::path& robots_csv);

/// Writes a scenario as YAML that load_scenario reads back to the same model.
std::string to_yaml(const Scenario& scenario);

}  // namespace tcf

// Scenario YAML (parse_scenario, as `tcf validate`): every input is either rejected with
// InputError or read; what is read, written back with to_yaml, reads to the same model.
#include "common/scenario/scenario_io.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Relative references (suitability: ../suitability.yaml) resolve as for a shipped scenario.
  static const std::filesystem::path origin =
      std::filesystem::path(TCF_SOURCE_DIR) / "configs/scenarios/fuzz-input.yaml";
  tcf::Scenario scenario;
  try {
    scenario = tcf::parse_scenario(tcf::fuzz::text_of(data, size), origin);
  } catch (const tcf::InputError&) {
    return 0;
  }
  tcf::Scenario again;
  try {
    again = tcf::parse_scenario(tcf::to_yaml(scenario), origin);
  } catch (const tcf::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    tcf::fuzz::require(false, "to_yaml of a valid scenario reads back");
  }
  tcf::fuzz::require(again.name == scenario.name, "name round-trips");
  tcf::fuzz::require(again.tasks == scenario.tasks, "tasks round-trip");
  tcf::fuzz::require(again.robots.size() == scenario.robots.size(), "robots round-trip");
  tcf::fuzz::require(again.events.size() == scenario.events.size(), "events round-trip");
  tcf::fuzz::require(again.sensing == scenario.sensing, "sensing round-trips");
  tcf::fuzz::require(again.environment == scenario.environment, "obstacles and map round-trip");
  return 0;
}

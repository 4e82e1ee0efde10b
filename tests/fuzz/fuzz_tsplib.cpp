// TSPLIB text (parse_tsplib, as `tcf import-tsplib`); an instance read becomes a scenario
// whose YAML (what import-tsplib prints) reads back.
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/tsplib.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tcf::alloc::TsplibInstance instance;
  try {
    instance = tcf::alloc::parse_tsplib(tcf::fuzz::text_of(data, size), "fuzz.tsp");
  } catch (const tcf::InputError&) {
    return 0;
  }
  static const std::filesystem::path origin =
      std::filesystem::path(TCF_SOURCE_DIR) / "configs/scenarios/fuzz-input.yaml";
  for (const auto encoding :
       {tcf::alloc::TsplibEncoding::kThesis, tcf::alloc::TsplibEncoding::kMtsp}) {
    const tcf::Scenario scenario = tcf::alloc::tsplib_scenario(instance, 2, encoding);
    try {
      const tcf::Scenario again = tcf::parse_scenario(tcf::to_yaml(scenario), origin);
      tcf::fuzz::require(again.tasks.size() == scenario.tasks.size(), "tasks round-trip");
    } catch (const tcf::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      tcf::fuzz::require(false, "the scenario of a valid TSPLIB instance reads back");
    }
  }
  return 0;
}

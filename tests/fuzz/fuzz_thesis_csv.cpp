// The thesis CSV pair (load_thesis_csv, as `tcf convert`): the input is the tasks CSV, a
// NUL byte, then the robots CSV (without one, the robots of 6T-2R).
#include <algorithm>

#include "common/scenario/scenario_io.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = tcf::fuzz::text_of(data, size);
  const auto nul = input.find('\0');
  const std::string tasks = tcf::fuzz::temp_file(input.substr(0, nul), "tasks.csv");
  const std::string robots = nul == std::string::npos
                                 ? std::string(TCF_SOURCE_DIR) + "/tests/data/csv/6T-2R_robots.csv"
                                 : tcf::fuzz::temp_file(input.substr(nul + 1), "robots.csv");
  try {
    const tcf::Scenario scenario = tcf::load_thesis_csv(tasks, robots);
    tcf::fuzz::require(!scenario.robots.empty(), "a read scenario has robots");
  } catch (const tcf::InputError&) {
  }
  return 0;
}

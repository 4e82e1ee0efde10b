// The JSON-lines files `tcf plot` reads: the sim's trajectory log (read_trajectory) and an
// allocation progress log (read_progress), each given the same input.
#include "common/plot/mission_data.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcf::fuzz::temp_file(tcf::fuzz::text_of(data, size), "log.jsonl");
  try {
    tcf::plot::read_trajectory(path);
  } catch (const tcf::InputError&) {
  }
  try {
    tcf::plot::read_progress(path);
  } catch (const tcf::InputError&) {
  }
  return 0;
}

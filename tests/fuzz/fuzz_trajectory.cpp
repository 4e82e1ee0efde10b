// Compact trajectory logs (trajectory.tcft): every input is read to its end or refused with
// InputError; a step read prints a JSON line that ends in a newline.
#include "common/core/error.hpp"
#include "common/trajectory/compact_trajectory_file.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcf::fuzz::temp_file(tcf::fuzz::text_of(data, size), "t.tcft");
  try {
    tcf::trajectory::CompactTrajectoryReader reader(path);
    tcf::trajectory::StepRecord step;
    while (reader.next(step)) {
      std::string line;
      tcf::trajectory::append_json_line(line, step);
      tcf::fuzz::require(!line.empty() && line.back() == '\n', "a line per step");
    }
  } catch (const tcf::InputError&) {
  }
  return 0;
}

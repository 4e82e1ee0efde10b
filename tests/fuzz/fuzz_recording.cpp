// The dashboard's recordings (read_recording, as `dashboard --replay`).
#include "dashboard/state/recording.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tcf::dash::read_recording(tcf::fuzz::temp_file(tcf::fuzz::text_of(data, size), "rec.jsonl"));
  } catch (const tcf::InputError&) {
  }
  return 0;
}

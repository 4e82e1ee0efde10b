// The dashboard's recordings as `dashboard --replay` reads them: the MCAP reader (framing,
// footer, summary, chunk indexes, zstd, CRCs) and the decoding of every raw CDR sample back
// into a dashboard message (Cyclone's normaliser, then the live sample checks). A bad file
// must end in tcf::InputError; what is accepted comes in non-decreasing time.
#include "dashboard/dds/recording_reader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto messages = tcf::dash::read_recording_bytes(tcf::fuzz::text_of(data, size), "f.mcap");
    for (std::size_t i = 1; i < messages.size(); ++i) {
      if (messages[i].time_s < messages[i - 1].time_s) std::abort();
    }
  } catch (const tcf::InputError&) {
  }
  return 0;
}

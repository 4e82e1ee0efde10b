// Agent journals (robot_agent --journal, read at --resume): every input is read whole, or
// refused with InputError naming the file; a payload alone decodes or fails with a reason,
// and what decodes encodes back to the same bytes (the replay sees what was written).
#include <stdexcept>

#include "robot_agent/agent/agent_journal.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {
// Three distinct neighbours a fuzzed record's places may name.
std::vector<tcf::agent::Neighbour> fixed_table() {
  std::vector<tcf::agent::Neighbour> table(3);
  for (int i = 0; i < 3; ++i) {
    table[i].id = i;
    table[i].position_m.x() = 0.5 * i;
  }
  return table;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = tcf::fuzz::text_of(data, size);
  static const std::vector<tcf::agent::Neighbour> table = fixed_table();
  try {
    tcf::ByteWriter again;
    if (tcf::agent::payload_kind(bytes) == tcf::agent::JournalPayload::kTable) {
      tcf::agent::encode_table(again, tcf::agent::decode_table(bytes));
    } else {
      const tcf::agent::JournalRecord r = tcf::agent::decode_record(bytes, table);
      tcf::agent::NeighbourTable places;
      for (const auto& n : table) places.ref(n);
      tcf::agent::encode_record(again, places, r.robot_id, r.observation,
                                r.adopted ? &*r.adopted : nullptr, r.frame_processed, r.seen,
                                r.poi_revision);
    }
    tcf::fuzz::require(again.bytes() == bytes, "a decoded payload encodes to its bytes");
  } catch (const std::runtime_error&) {
  }
  const std::string path = tcf::fuzz::temp_file(bytes, "agent.journal");
  try {
    tcf::agent::AgentJournal journal(path, {0, 1}, true);
    // A resume keeps the whole records and drops only a torn tail (an empty file: a fresh
    // journal, its header written).
    if (size > 0) tcf::fuzz::require(journal.size_bytes() <= size, "a resume only drops bytes");
  } catch (const tcf::InputError&) {
  }
  return 0;
}

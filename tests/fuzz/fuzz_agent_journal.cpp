// Agent journals (robot_agent --journal, read at --resume): every input is read whole, or
// refused with InputError naming the file; a frame's payload alone decodes or fails with a
// reason, and what decodes encodes to bytes that decode to the same records (encoding
// them again gives the same bytes: the replay sees what was written).
#include <stdexcept>

#include "robot_agent/agent/agent_journal.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {
const std::vector<int> kRobots = {0, 1};

// The bytes of `records` as one frame of a fresh codec.
std::string encoded(const std::vector<tcf::agent::JournalRecord>& records) {
  std::vector<tcf::agent::JournalEntry> entries;
  for (const auto& r : records) {
    entries.push_back({r.robot_id, &r.observation, r.adopted ? &*r.adopted : nullptr,
                       r.frame_processed, &r.seen, r.poi_revision});
  }
  tcf::ByteWriter out;
  tcf::agent::JournalCodec(kRobots).encode(out, entries);
  return out.bytes();
}

std::vector<tcf::agent::JournalRecord> decoded(const std::string& bytes) {
  std::vector<tcf::agent::JournalRecord> records;
  tcf::agent::JournalCodec(kRobots).decode(bytes, &records);
  return records;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = tcf::fuzz::text_of(data, size);
  try {
    const std::string again = encoded(decoded(bytes));
    tcf::fuzz::require(encoded(decoded(again)) == again,
                       "a decoded frame encodes to bytes that decode to the same records");
  } catch (const std::runtime_error&) {
  }
  const std::string path = tcf::fuzz::temp_file(bytes, "agent.journal");
  try {
    tcf::agent::AgentJournal journal(path, kRobots, true);
    // A resume keeps the whole frames and drops only a torn tail (an empty file: a fresh
    // journal, its header written).
    if (size > 0) tcf::fuzz::require(journal.size_bytes() <= size, "a resume only drops bytes");
  } catch (const tcf::InputError&) {
  }
  return 0;
}

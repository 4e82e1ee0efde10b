// Identical missions give identical recordings: 6T-2R through scripts/launch.sh, then reruns
// (DDS domain 209), each channel of the mission.mcap files compared message by message
// (count, log times, bytes; a difference names the channel), and the whole files byte by
// byte (the same sha256). trajectory.jsonl is byte-identical for every rerun.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/record/mcap_reader.hpp"
#include "tests/dds_domains.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::test {
namespace {

using Channel = std::vector<std::pair<std::uint64_t, std::string>>;  // (log time, bytes)

std::map<std::string, Channel> channels(const std::string& path) {
  std::map<std::string, Channel> out;
  const record::McapReader reader(path);
  reader.for_each_message([&](const record::McapMessage& m) {
    out[m.channel->topic].emplace_back(m.log_time_ns, std::string(m.data));
  });
  return out;
}

// The channels where two recordings differ first ("" when none), for the log.
std::string differences(const std::map<std::string, Channel>& a,
                        const std::map<std::string, Channel>& b) {
  std::string out;
  for (const auto& [topic, messages] : a) {
    const auto other = b.find(topic);
    if (other == b.end()) {
      out += topic + " only in the first run; ";
      continue;
    }
    std::size_t first = 0;
    while (first < std::min(messages.size(), other->second.size()) &&
           messages[first] == other->second[first]) {
      ++first;
    }
    if (first < messages.size() || messages.size() != other->second.size()) {
      out += topic + ": message " + std::to_string(first) + " differs; ";
    }
  }
  if (a.size() != b.size()) out += "channel counts differ; ";
  return out;
}

// The recording dashboard matches every writer before the first step (launch.sh's start
// gate): before it, about one rerun in four on a loaded machine filed robot 1's step-0
// state as lost and its first task status late.
TEST(RecordIdentical, ARerunOf6T2RGivesTheSameMissionMcap) {
  std::vector<std::string> outs;
  for (const char* run : {"a", "b"}) {
    const std::string out = fresh_dir(std::string("record_identical_") + run);
    ASSERT_EQ(run_launcher(scenario_path("6T-2R"), out, domain::kRecordIdentical), 0)
        << read_text(out + ".launch.log");
    outs.push_back(out);
  }
  EXPECT_EQ(read_text(outs[0] + "/trajectory.jsonl"), read_text(outs[1] + "/trajectory.jsonl"));
  const auto a = channels(outs[0] + "/mission.mcap");
  // Every channel of a mission: raw samples of each fleet topic, the Foxglove views.
  for (const char* topic :
       {"sim/truth", "fleet/announce", "fleet/state", "mission/status", "mission/task_status",
        "r0/task_sequence", "r1/task_sequence", "/tf", "/scene", "/log"}) {
    EXPECT_TRUE(a.contains(topic)) << topic;
  }
  EXPECT_EQ(differences(a, channels(outs[1] + "/mission.mcap")), "");
  EXPECT_TRUE(read_text(outs[0] + "/mission.mcap") == read_text(outs[1] + "/mission.mcap"))
      << "the files differ though every channel is the same (channel or schema order)";
}

}  // namespace
}  // namespace tcf::test

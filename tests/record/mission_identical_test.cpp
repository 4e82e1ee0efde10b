// Identical missions give identical recordings: 6T-2R through scripts/launch.sh twice (DDS
// domain 209), then each channel of the two mission.mcap files message by message (count,
// log times, bytes; a failure names the channel), and the whole files byte by byte (the
// same sha256). trajectory.jsonl is byte-identical too, as for every rerun.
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

TEST(RecordIdentical, TwoRunsOf6T2RGiveTheSameMissionMcap) {
  std::vector<std::string> outs;
  for (const char* run : {"a", "b"}) {
    const std::string out = fresh_dir(std::string("record_identical_") + run);
    ASSERT_EQ(run_launcher(scenario_path("6T-2R"), out, domain::kRecordIdentical), 0)
        << read_text(out + ".launch.log");
    outs.push_back(out);
  }
  EXPECT_EQ(read_text(outs[0] + "/trajectory.jsonl"), read_text(outs[1] + "/trajectory.jsonl"));
  const auto a = channels(outs[0] + "/mission.mcap");
  const auto b = channels(outs[1] + "/mission.mcap");
  // Every channel of a mission: raw samples of each fleet topic, the Foxglove views.
  for (const char* topic : {"sim/truth", "fleet/announce", "fleet/state", "mission/status",
                            "mission/task_status", "r0/task_sequence", "r1/task_sequence", "/tf",
                            "/scene", "/log"}) {
    EXPECT_TRUE(a.contains(topic)) << topic;
  }
  for (const auto& [topic, messages] : a) {
    ASSERT_TRUE(b.contains(topic)) << topic << " only in the first run";
    const Channel& other = b.at(topic);
    EXPECT_EQ(messages.size(), other.size()) << topic;
    std::size_t first_difference = 0;
    while (first_difference < std::min(messages.size(), other.size()) &&
           messages[first_difference] == other[first_difference]) {
      ++first_difference;
    }
    EXPECT_EQ(first_difference, messages.size())
        << topic << ": message " << first_difference << " differs (log time "
        << (first_difference < messages.size() ? messages[first_difference].first : 0) << " ns)";
  }
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(read_text(outs[0] + "/mission.mcap") == read_text(outs[1] + "/mission.mcap"))
      << "the files differ though every channel is the same (channel or schema order)";
}

}  // namespace
}  // namespace tcf::test

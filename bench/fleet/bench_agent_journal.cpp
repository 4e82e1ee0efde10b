// bench_agent_journal: what an agent process's journal costs per step apart from DDS and the
// agents' own work (docs/benchmarks/restart.md): reads a journal robot_agent wrote (a copy of
// it; --resume's read and decode, timed), then journals its steps again into a fresh file
// through the same AgentJournal::add/flush the agents call, one frame per step as written.
// Best of the rounds (a shared machine only ever slows a round down): wall time encoding
// and in write(), write()'s CPU time, bytes per frame and per robot step. Prints JSON.
//
//   bench_agent_journal JOURNAL IDS [ROUNDS]   (IDS as robot_agent --ids: 0-99; ROUNDS 5)
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/core/clock.hpp"
#include "common/core/error.hpp"
#include "robot_agent/agent/agent_host.hpp"
#include "robot_agent/agent/agent_journal.hpp"

namespace {
using namespace tcf;

int usage(int code) {
  (code == 0 ? std::cout : std::cerr)
      << "usage: bench_agent_journal JOURNAL IDS [ROUNDS]\n"
         "  JOURNAL  a journal robot_agent --journal wrote (only a copy is read)\n"
         "  IDS      its process's robot ids, as robot_agent --ids (0-99) or --id (3)\n"
         "  ROUNDS   rounds of journaling its steps again, the best reported (default 5)\n";
  return code;
}

struct Round {
  double encode_us = 1e18;
  double write_us = 1e18;
  double write_cpu_us = 1e18;
  std::uint64_t bytes = 0;
};
}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    return usage(0);
  }
  if (argc < 3 || argc > 4) return usage(2);
  try {
    const std::vector<int> ids = agent::parse_robot_ids(argv[2], "IDS");
    int rounds = 5;
    if (argc == 4) {
      rounds = std::atoi(argv[3]);
      if (rounds < 1) throw InputError(std::string("ROUNDS: '") + argv[3] + "' is not >= 1");
    }
    const std::filesystem::path source(argv[1]);
    if (!std::filesystem::is_regular_file(source)) {
      throw InputError(source.string() + ": no such journal");
    }
    const auto dir = std::filesystem::temp_directory_path() /
                     ("tcf_bench_agent_journal_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(source, dir / "read.journal");
    agent::AgentJournal read(dir / "read.journal", ids, true);
    const std::vector<agent::JournalRecord> records = read.records();
    // The frames as written: a process journals all its robots of one step together.
    std::vector<std::pair<std::size_t, std::size_t>> frames;
    for (std::size_t i = 0; i < records.size(); ++i) {
      if (frames.empty() ||
          records[i].observation.step != records[frames.back().first].observation.step) {
        frames.emplace_back(i, i);
      }
      frames.back().second = i + 1;
    }
    Round best;
    for (int round = 0; round < rounds; ++round) {
      std::filesystem::remove(dir / "write.journal");
      agent::AgentJournal write(dir / "write.journal", ids, false);
      const std::uint64_t header = write.size_bytes();
      for (const auto& [begin, end] : frames) {
        for (std::size_t i = begin; i < end; ++i) {
          const agent::JournalRecord& r = records[i];
          write.add(r.robot_id, r.observation, r.adopted ? &*r.adopted : nullptr, r.frame_processed,
                    r.seen, r.poi_revision);
        }
        write.flush();
      }
      const auto& c = write.cost();
      const double n = static_cast<double>(std::max(1L, c.writes));
      best.encode_us = std::min(best.encode_us, 1e6 * c.encode_s / n);
      best.write_us = std::min(best.write_us, 1e6 * c.write_s / n);
      best.write_cpu_us = std::min(best.write_cpu_us, 1e6 * c.write_cpu_s / n);
      best.bytes = write.size_bytes() - header;
    }
    nlohmann::json out = {{"journal", source.string()},
                          {"robots", ids.size()},
                          {"records", records.size()},
                          {"frames", frames.size()},
                          {"read_and_decode_s", read.read_s()},
                          {"rounds", rounds},
                          {"bytes", best.bytes},
                          {"bytes_per_frame", static_cast<double>(best.bytes) /
                                                  std::max<std::size_t>(1, frames.size())},
                          {"bytes_per_robot_step", static_cast<double>(best.bytes) /
                                                       std::max<std::size_t>(1, records.size())},
                          {"encode_us_per_frame", best.encode_us},
                          {"write_us_per_frame", best.write_us},
                          {"write_cpu_us_per_frame", best.write_cpu_us}};
    std::filesystem::remove_all(dir);
    std::cout << out.dump(2) << "\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "bench_agent_journal: " << e.what() << "\n";
    return 2;
  }
}

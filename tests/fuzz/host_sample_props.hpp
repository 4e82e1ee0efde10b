#pragma once
// Properties the sim and an agent host rely on when the checks of common/dds/host_check
// accept a batched lockstep sample (fuzz_dds_samples.cpp drives them): hello ids ascending
// scenario robots starting at the host id; truth and command entries ascending, each a
// robot of the host. The entries themselves are checked like their own topics' samples.
#include <algorithm>
#include <filesystem>
#include <span>
#include <vector>

#include "common/dds/host_check.hpp"
#include "common/dds/sequence.hpp"
#include "tests/fuzz/dds_sample_kinds.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace tcf::fuzz {

// Ids ascend strictly and each is one of `allowed` (sorted).
template <class Ids>
void require_ascending_members(const Ids& ids, std::span<const int> allowed, const char* what) {
  long long previous = -1;
  for (const auto id : ids) {
    require(id > previous, what);
    require(std::binary_search(allowed.begin(), allowed.end(), id), what);
    previous = id;
  }
}

inline void host_hello(const tcf_msg_AgentHostHello& m, std::span<const int> scenario_ids) {
  if (dds::check_host_hello(m, scenario_ids)) return;
  const auto ids = dds::view(m.robot_ids);
  require(!ids.empty() && ids.front() == m.host_id, "accepted hello starts at its host id");
  require_ascending_members(ids, scenario_ids, "accepted hello names ascending scenario robots");
}

inline void host_truth(const tcf_msg_HostTruth& m, int host_id, std::span<const int> hosted) {
  if (dds::check_host_truth(m, host_id, hosted)) return;
  require(m.host_id == host_id, "accepted batch is for this host");
  std::vector<long long> ids;
  for (const tcf_msg_LocalTruth& t : dds::view(m.robots)) ids.push_back(t.robot_id);
  require_ascending_members(ids, hosted, "accepted batch entries ascend, hosted robots");
}

inline void host_commands(const tcf_msg_HostCommands& m, std::span<const int> hosted) {
  if (dds::check_host_commands(m, hosted)) return;
  std::vector<long long> ids;
  for (const tcf_msg_VelocityCommand& c : dds::view(m.commands)) ids.push_back(c.robot_id);
  require_ascending_members(ids, hosted, "accepted commands ascend, hosted robots");
}

/// Seeds: a hello of robots `hosted`, a batch of two entries, two commands.
inline void write_host_seeds(const std::filesystem::path& dir, std::vector<int32_t> hosted) {
  tcf_msg_AgentHostHello hello{};
  hello.host_id = hosted.front();
  dds::borrow(hello.robot_ids, hosted);
  write_seed(dir, kHostHello, hello, tcf_msg_AgentHostHello_desc);
  std::vector<tcf_msg_LocalTruth> entries(2);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    entries[i].robot_id = entries[i].self.robot_id = hosted[i];
    entries[i].self.radius_m = 0.3;
    entries[i].step = 4;
    entries[i].dt_s = 0.1;
    entries[i].time_s = 0.4;
    entries[i].plan_id = 1;
  }
  tcf_msg_HostTruth truth{};
  truth.host_id = hosted.front();
  dds::borrow(truth.robots, entries);
  write_seed(dir, kHostTruth, truth, tcf_msg_HostTruth_desc);
  std::vector<tcf_msg_VelocityCommand> commands(2);
  for (std::size_t i = 0; i < commands.size(); ++i) {
    commands[i].robot_id = hosted[i];
    commands[i].step = 4;
    commands[i].plan_id = 1;
    commands[i].task_id = -1;
  }
  tcf_msg_HostCommands answers{};
  answers.host_id = hosted.front();
  dds::borrow(answers.commands, commands);
  write_seed(dir, kHostCommands, answers, tcf_msg_HostCommands_desc);
}

}  // namespace tcf::fuzz
